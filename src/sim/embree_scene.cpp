#include "embree_scene.hpp"

#include <cmath>
#include <fvp/core/error.hpp>

#include "leaf_shape.hpp"

namespace fvp::sim {
namespace {

void checkDevice(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw Error(std::string("Embree: ") + what + " failed (error " + std::to_string(error) + ")");
}

EllipsoidShape shapeOf(const Fruitlet& f) {
  const Eigen::Matrix3d R = f.axes();
  const Eigen::Vector3d inv = f.radii.cwiseInverse();
  EllipsoidShape e;
  e.center = f.center;
  e.to_unit = inv.asDiagonal() * R.transpose();
  e.normal = R * inv.cwiseProduct(inv).asDiagonal() * R.transpose();
  // Axis-aligned half extent of a rotated ellipsoid.
  for (int i = 0; i < 3; ++i)
    e.half_extent[i] = (R.row(i).transpose().cwiseProduct(f.radii)).norm();
  return e;
}

void ellipsoidBounds(const RTCBoundsFunctionArguments* args) {
  const auto& shapes = *static_cast<const std::vector<EllipsoidShape>*>(args->geometryUserPtr);
  const EllipsoidShape& e = shapes[args->primID];
  const Eigen::Vector3d lo = e.center - e.half_extent * 1.0001;
  const Eigen::Vector3d hi = e.center + e.half_extent * 1.0001;
  args->bounds_o->lower_x = static_cast<float>(lo.x());
  args->bounds_o->lower_y = static_cast<float>(lo.y());
  args->bounds_o->lower_z = static_cast<float>(lo.z());
  args->bounds_o->upper_x = static_cast<float>(hi.x());
  args->bounds_o->upper_y = static_cast<float>(hi.y());
  args->bounds_o->upper_z = static_cast<float>(hi.z());
}

// Exact ray-ellipsoid intersection in double precision: the nearest root of
// |o' + t d'|^2 = 1 inside (tnear, tfar), o', d' in unit-sphere space.
void ellipsoidIntersect(const RTCIntersectFunctionNArguments* args) {
  const auto& shapes = *static_cast<const std::vector<EllipsoidShape>*>(args->geometryUserPtr);
  const EllipsoidShape& e = shapes[args->primID];
  const unsigned N = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  for (unsigned i = 0; i < N; ++i) {
    if (args->valid[i] != -1) continue;
    const Eigen::Vector3d o(RTCRayN_org_x(ray, N, i), RTCRayN_org_y(ray, N, i),
                            RTCRayN_org_z(ray, N, i));
    const Eigen::Vector3d d(RTCRayN_dir_x(ray, N, i), RTCRayN_dir_y(ray, N, i),
                            RTCRayN_dir_z(ray, N, i));
    const Eigen::Vector3d ou = e.to_unit * (o - e.center);
    const Eigen::Vector3d du = e.to_unit * d;
    const double a = du.squaredNorm();
    const double b = ou.dot(du);
    const double c = ou.squaredNorm() - 1.0;
    const double disc = b * b - a * c;
    if (disc < 0) continue;
    const double root = std::sqrt(disc);
    // Numerically stable pair of roots.
    const double q = b >= 0 ? -(b + root) : -(b - root);
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    const double tnear = RTCRayN_tnear(ray, N, i), tfar = RTCRayN_tfar(ray, N, i);
    const double t = t0 > tnear ? t0 : t1;
    if (!(t > tnear && t < tfar)) continue;
    const Eigen::Vector3d n = e.normal * (o + t * d - e.center);
    RTCRayN_tfar(ray, N, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, N, i) = static_cast<float>(n.x());
    RTCHitN_Ng_y(hit, N, i) = static_cast<float>(n.y());
    RTCHitN_Ng_z(hit, N, i) = static_cast<float>(n.z());
    RTCHitN_u(hit, N, i) = 0;
    RTCHitN_v(hit, N, i) = 0;
    RTCHitN_primID(hit, N, i) = args->primID;
    RTCHitN_geomID(hit, N, i) = args->geomID;
    RTCHitN_instID(hit, N, i, 0) = args->context->instID[0];
  }
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene) : scene_(scene) {
  device_ = rtcNewDevice("verbose=0");
  if (!device_) throw Error("Embree: cannot create a device");
  top_ = rtcNewScene(device_);
  const int clusters = static_cast<int>(scene_.clusters.size());
  for (int group = kStatic; group < clusters; ++group) {
    std::vector<GeometryInfo> infos;
    RTCScene part = buildPart(group);
    parts_.push_back(part);
    RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, part);
    const unsigned id = rtcAttachGeometry(top_, instance);
    if (instance_group_.size() <= id) instance_group_.resize(id + 1, kStatic);
    instance_group_[id] = group;
    instances_.push_back(instance);
  }
  checkDevice(device_, "building the scene");
  setWind({});
}

EmbreeScene::~EmbreeScene() {
  for (RTCGeometry g : instances_) rtcReleaseGeometry(g);
  for (RTCScene s : parts_) rtcReleaseScene(s);
  if (top_) rtcReleaseScene(top_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::setWind(const std::vector<Eigen::Vector3d>& offsets) {
  const int clusters = static_cast<int>(scene_.clusters.size());
  if (!offsets.empty() && static_cast<int>(offsets.size()) != clusters)
    throw Error("wind: one offset per cluster expected");
  wind_.assign(clusters, Eigen::Vector3d::Zero());
  if (!offsets.empty()) wind_ = offsets;
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const int group = static_cast<int>(i) - 1;
    const Eigen::Vector3d t = group == kStatic ? Eigen::Vector3d::Zero() : wind_[group];
    // 3x4 column-major: identity rotation, then the translation column.
    const float transform[12] = {1,
                                 0,
                                 0,
                                 0,
                                 1,
                                 0,
                                 0,
                                 0,
                                 1,
                                 static_cast<float>(t.x()),
                                 static_cast<float>(t.y()),
                                 static_cast<float>(t.z())};
    rtcSetGeometryTransform(instances_[i], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, transform);
    rtcCommitGeometry(instances_[i]);
  }
  rtcCommitScene(top_);
  checkDevice(device_, "committing the wind");
}

void EmbreeScene::attach(RTCScene scene, RTCGeometry geometry, std::vector<GeometryInfo>& infos,
                         GeometryInfo info) {
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  if (infos.size() <= id) infos.resize(id + 1);
  infos[id] = std::move(info);
}

RTCScene EmbreeScene::buildPart(int group) {
  RTCScene scene = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  std::vector<GeometryInfo> infos;
  addCurves(scene, infos, group);
  addLeaves(scene, infos, group);
  addFruitlets(scene, infos, group);
  if (group == kStatic) addTag(scene, infos);
  rtcCommitScene(scene);
  infos_.push_back(std::move(infos));
  return scene;
}

void EmbreeScene::addCurves(RTCScene scene, std::vector<GeometryInfo>& infos, int group) {
  GeometryInfo info;
  info.kind = PartKind::Bark;
  for (std::size_t i = 0; i < scene_.segments.size(); ++i)
    if (scene_.segments[i].group == group) info.objects.push_back(static_cast<int>(i));
  if (info.objects.empty()) return;
  // Each segment a triangulated cone frustum with a cap at its far end
  // (Embree's round curves cost twice the render time of the whole rest).
  // Both ends reach half a radius past the segment so that consecutive
  // segments of a bent branch overlap instead of leaving a wedge gap; the
  // renderer shades with the true (smooth) cone normal.
  const std::size_t n = info.objects.size();
  const unsigned per_segment = 2 * kSegmentSides + 1;
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), per_segment * n));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                              kTrianglesPerSegment * n));
  for (std::size_t k = 0; k < n; ++k) {
    const Segment& s = scene_.segments[info.objects[k]];
    const Eigen::Vector3d axis = (s.b - s.a).normalized();
    const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
    const Eigen::Vector3d a = s.a - 0.5 * s.radius_a * axis, b = s.b + 0.5 * s.radius_b * axis;
    float* v = vertices + 3 * per_segment * k;
    auto put = [&](int index, const Eigen::Vector3d& p) {
      v[3 * index] = float(p.x()), v[3 * index + 1] = float(p.y()), v[3 * index + 2] = float(p.z());
    };
    for (int j = 0; j < kSegmentSides; ++j) {
      const double theta = 2 * M_PI * j / kSegmentSides;
      const Eigen::Vector3d radial = std::cos(theta) * u + std::sin(theta) * w;
      put(j, a + s.radius_a * radial);
      put(kSegmentSides + j, b + s.radius_b * radial);
    }
    put(2 * kSegmentSides, b);
    unsigned* t = indices + 3 * kTrianglesPerSegment * k;
    const auto base = static_cast<unsigned>(per_segment * k);
    for (unsigned j = 0; j < unsigned(kSegmentSides); ++j) {
      const unsigned j1 = (j + 1) % kSegmentSides;
      const unsigned a0 = base + j, a1 = base + j1, b0 = base + kSegmentSides + j,
                     b1 = base + kSegmentSides + j1;
      t[0] = a0, t[1] = a1, t[2] = b1, t[3] = a0, t[4] = b1, t[5] = b0;
      t += 6;
    }
    for (unsigned j = 0; j < unsigned(kSegmentSides); ++j) {  // cap fan, listed last
      t[0] = base + kSegmentSides + j;
      t[1] = base + kSegmentSides + (j + 1) % kSegmentSides;
      t[2] = base + 2 * kSegmentSides;
      t += 3;
    }
    info.pedicel.push_back(s.pedicel);
  }
  attach(scene, g, infos, std::move(info));
}

void EmbreeScene::addLeaves(RTCScene scene, std::vector<GeometryInfo>& infos, int group) {
  GeometryInfo info;
  info.kind = PartKind::Leaf;
  for (std::size_t i = 0; i < scene_.leaves.size(); ++i)
    if (scene_.leaves[i].group == group) info.objects.push_back(static_cast<int>(i));
  if (info.objects.empty()) return;
  // Per leaf a (kLeafSegments+1) x 3 vertex grid: left edge, midrib, right edge.
  const std::size_t n = info.objects.size();
  const std::size_t per_leaf = 3 * (kLeafSegments + 1);
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), per_leaf * n));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), kTrianglesPerLeaf * n));
  for (std::size_t k = 0; k < n; ++k) {
    const Leaf& leaf = scene_.leaves[info.objects[k]];
    const LeafFrame frame = leafFrame(leaf);
    float* v = vertices + 3 * per_leaf * k;
    for (int i = 0; i <= kLeafSegments; ++i)
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d p = leafPoint(leaf, frame, double(i) / kLeafSegments, j - 1.0);
        float* out = v + 3 * (3 * i + j);
        out[0] = float(p.x()), out[1] = float(p.y()), out[2] = float(p.z());
      }
    unsigned* t = indices + 3 * kTrianglesPerLeaf * k;
    const auto base = static_cast<unsigned>(per_leaf * k);
    for (int i = 0; i < kLeafSegments; ++i)
      for (int j = 0; j < 2; ++j) {
        const unsigned a = base + 3 * i + j, b = a + 1, c = a + 3, d = a + 4;
        t[0] = a, t[1] = b, t[2] = d, t[3] = a, t[4] = d, t[5] = c;
        t += 6;
      }
  }
  attach(scene, g, infos, std::move(info));
}

void EmbreeScene::addFruitlets(RTCScene scene, std::vector<GeometryInfo>& infos, int group) {
  GeometryInfo info;
  info.kind = PartKind::Fruitlet;
  auto shapes = std::make_shared<std::vector<EllipsoidShape>>();
  for (const Fruitlet& f : scene_.fruitlets)
    if (f.cluster == group) {
      info.objects.push_back(f.id);
      shapes->push_back(shapeOf(f));
    }
  if (info.objects.empty()) return;
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(shapes->size()));
  rtcSetGeometryUserData(g, shapes.get());
  rtcSetGeometryBoundsFunction(g, ellipsoidBounds, nullptr);
  rtcSetGeometryIntersectFunction(g, ellipsoidIntersect);
  info.ellipsoids = shapes;
  attach(scene, g, infos, std::move(info));
}

void EmbreeScene::addTag(RTCScene scene, std::vector<GeometryInfo>& infos) {
  GeometryInfo info;
  info.kind = PartKind::Tag;
  info.objects = {0, 0};
  const double half = 0.5 * 1.25 * scene_.tag.size_m;  // tag36h11: 10 cells, black square 8
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2));
  const double corners[4][2] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = scene_.tag.pose * Eigen::Vector3d(corners[i][0], corners[i][1], 0);
    vertices[3 * i] = float(p.x()), vertices[3 * i + 1] = float(p.y());
    vertices[3 * i + 2] = float(p.z());
  }
  const unsigned tris[6] = {0, 1, 2, 0, 2, 3};
  std::copy(tris, tris + 6, indices);
  attach(scene, g, infos, std::move(info));
}

}  // namespace fvp::sim
