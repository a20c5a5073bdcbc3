// The dual map (dense voxel blocks) against plain OctoMap trees given the same
// rays: inside the Attention Region it must hold exactly what a plain fine
// OcTree holds (and the ROI values of an ROI octree updated through OctoMap's
// own computeUpdate), outside exactly what a plain coarse OcTree holds; and
// every candidate's information gain must be the one those trees give.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/information_gain.hpp>
#include <fvp/map/key_walk.hpp>
#include <fvp/map/sphere_interval.hpp>
#include <map>
#include <memory>
#include <vector>

#include "test_scenes.hpp"

namespace fvp {
namespace {

VoxelState plainState(const octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  const octomap::OcTreeNode* node = tree.search(key);
  return node ? classifyLogOdds(node->getLogOdds()) : VoxelState::Unknown;
}

template <class Tree>
Eigen::Vector3d keyCenter(const Tree& tree, const octomap::OcTreeKey& k) {
  return {tree.keyToCoord(k[0]), tree.keyToCoord(k[1]), tree.keyToCoord(k[2])};
}

// Independent region tests (brute force over the 8 corners / the clamp).
bool cubeTouchesSphere(const Eigen::Vector3d& c, double half, const AttentionRegion& r) {
  const Eigen::Vector3d lo = c.array() - half, hi = c.array() + half;
  const Eigen::Vector3d nearest = r.center.cwiseMax(lo).cwiseMin(hi);
  return (nearest - r.center).norm() <= r.radius;
}
bool cubeLeavesSphere(const Eigen::Vector3d& c, double half, const AttentionRegion& r) {
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p =
        c + half * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    if (!r.contains(p)) return true;
  }
  return false;
}

struct Scene {
  AttentionRegion region;
  std::vector<LabeledCloud> scans;
};

Scene makeScene(std::uint64_t seed, int points_per_scan = 900) {
  Scene scene;
  // Off the voxel grids, so that no voxel corner lies exactly on the sphere.
  scene.region.center = Eigen::Vector3d(0.41137, -0.22713, 1.17371);
  scene.region.radius = 0.05931;
  Rng rng(seed);
  const std::vector<Eigen::Vector3d> origins = {
      scene.region.center + Eigen::Vector3d(0.31, 0.02, 0.05),
      scene.region.center + Eigen::Vector3d(-0.12, 0.27, -0.08),
      scene.region.center + Eigen::Vector3d(0.01, 0.02, 0.03),  // inside the sphere
      scene.region.center + Eigen::Vector3d(0.05, -0.22, 0.21)};
  for (const Eigen::Vector3d& origin : origins) {
    scene.scans.push_back(test::randomScan(scene.region, origin, points_per_scan, rng, 0.7));
  }
  return scene;
}

/// Plain OctoMap tree given every scan whole, OctoMap's own insertPointCloud.
std::unique_ptr<octomap::OcTree> plainTree(const Scene& scene, double resolution,
                                           double max_range) {
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  for (const LabeledCloud& scan : scene.scans) {
    tree->insertPointCloud(test::toOctomap(scan), test::toOctomap(scan.origin), max_range);
  }
  return tree;
}

/// The ROI octree of today given every scan whole: OctoMap's computeUpdate
/// for the keys, free updates, then each endpoint key's ROI update (+hit when
/// any point of the scan in it is ROI).
std::unique_ptr<RoiOcTree> plainRoiTree(const Scene& scene, double resolution, double max_range) {
  auto tree = std::make_unique<RoiOcTree>(resolution);
  for (const LabeledCloud& scan : scene.scans) {
    octomap::KeySet free, occupied;
    tree->computeUpdate(test::toOctomap(scan), test::toOctomap(scan.origin), free, occupied,
                        max_range);
    octomap::KeySet roi;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      if (scan.roi[i] != 0) roi.insert(tree->coordToKey(test::toOctomap(scan.points[i])));
    }
    for (const octomap::OcTreeKey& key : free) tree->updateNode(key, false);
    for (const octomap::OcTreeKey& key : occupied) tree->integrateEndpoint(key, roi.count(key) > 0);
  }
  return tree;
}

template <class Tree, class F>
void forEachKeyInBox(const Tree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                     F&& f) {
  const octomap::OcTreeKey a = tree.coordToKey(lo.x(), lo.y(), lo.z());
  const octomap::OcTreeKey b = tree.coordToKey(hi.x(), hi.y(), hi.z());
  for (unsigned x = a[0]; x <= b[0]; ++x)
    for (unsigned y = a[1]; y <= b[1]; ++y)
      for (unsigned z = a[2]; z <= b[2]; ++z) f(octomap::OcTreeKey(x, y, z));
}

void sceneBox(const Scene& scene, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = hi = scene.region.center;
  for (const LabeledCloud& scan : scene.scans) {
    lo = lo.cwiseMin(scan.origin);
    hi = hi.cwiseMax(scan.origin);
    for (const Eigen::Vector3d& p : scan.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
}

/// One scene, integrated once per max range into the dual map and into the
/// plain reference trees, shared by the tests of the suite.
struct Integrated {
  Scene scene;
  std::unique_ptr<DualMap> map;
  std::unique_ptr<octomap::OcTree> fine, coarse;
  std::unique_ptr<RoiOcTree> fine_roi;
};

const Integrated& integrated(double max_range) {
  static std::map<double, Integrated> cache;
  auto it = cache.find(max_range);
  if (it != cache.end()) return it->second;
  Integrated& out = cache[max_range];
  out.scene = makeScene(7);
  out.map =
      std::make_unique<DualMap>(out.scene.region, MapConfig{MapMode::Dual, 0.01, 0.003, max_range});
  for (const LabeledCloud& scan : out.scene.scans) out.map->insert(scan);
  out.fine = plainTree(out.scene, 0.003, max_range);
  out.coarse = plainTree(out.scene, 0.01, max_range);
  out.fine_roi = plainRoiTree(out.scene, 0.003, max_range);
  return out;
}

class DualMapEquivalence : public ::testing::TestWithParam<double> {};

void checkFineTree(double max_range) {
  const Integrated& data = integrated(max_range);
  const Scene& scene = data.scene;
  const DualMap& map = *data.map;
  const auto& plain = data.fine;

  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(scene.region.radius + 0.006);
  std::size_t compared = 0, known = 0, roi = 0;
  forEachKeyInBox(*plain, scene.region.center - margin, scene.region.center + margin,
                  [&](const octomap::OcTreeKey& key) {
                    const Eigen::Vector3d c = keyCenter(*plain, key);
                    const RoiOcTreeNode* dual = map.roiTree().search(key);
                    if (!cubeTouchesSphere(c, 0.0015, scene.region)) {
                      ASSERT_EQ(dual, nullptr)
                          << "fine node outside its region at " << c.transpose();
                      return;
                    }
                    const octomap::OcTreeNode* ref = plain->search(key);
                    ASSERT_EQ(dual == nullptr, ref == nullptr) << c.transpose();
                    ++compared;
                    if (ref == nullptr) return;
                    ++known;
                    ASSERT_EQ(dual->getLogOdds(), ref->getLogOdds()) << c.transpose();
                    const RoiOcTreeNode* ref_roi = data.fine_roi->search(key);
                    ASSERT_NE(ref_roi, nullptr);
                    ASSERT_EQ(dual->getLogOdds(), ref_roi->getLogOdds()) << c.transpose();
                    ASSERT_EQ(dual->getRoiLogOdds(), ref_roi->getRoiLogOdds()) << c.transpose();
                    roi += ref_roi->isRoi();
                    // The dense map's own answers, without the built tree.
                    ASSERT_EQ(map.roiMapState(key), classifyLogOdds(ref->getLogOdds()));
                    if (scene.region.contains(c)) {
                      ASSERT_EQ(map.isRoi(c), ref_roi->isRoi());
                    }
                  });
  EXPECT_GT(roi, 100u);  // ROI evidence was exercised
  EXPECT_GT(compared, 30000u);
  EXPECT_GT(known, 3000u);  // the scans really reached into the sphere
}

void checkCoarseTree(double max_range) {
  const Integrated& data = integrated(max_range);
  const Scene& scene = data.scene;
  const DualMap& map = *data.map;
  const auto& plain = data.coarse;

  Eigen::Vector3d lo, hi;
  sceneBox(scene, lo, hi);
  std::size_t known = 0, straddling = 0;
  forEachKeyInBox(*plain, lo, hi, [&](const octomap::OcTreeKey& key) {
    const Eigen::Vector3d c = keyCenter(*plain, key);
    const octomap::OcTreeNode* dual = map.coarseTree()->search(key);
    if (!cubeLeavesSphere(c, 0.005, scene.region)) {
      ASSERT_EQ(dual, nullptr) << "coarse node inside the sphere at " << c.transpose();
      return;
    }
    const octomap::OcTreeNode* ref = plain->search(key);
    ASSERT_EQ(dual == nullptr, ref == nullptr) << c.transpose();
    if (ref == nullptr) return;
    ++known;
    if (scene.region.contains(c)) ++straddling;
    ASSERT_EQ(dual->getLogOdds(), ref->getLogOdds()) << c.transpose();
  });
  EXPECT_GT(known, 3000u);
  EXPECT_GT(straddling, 10u);  // boundary voxels were exercised
}

void checkQueries(double max_range) {
  const Integrated& data = integrated(max_range);
  const Scene& scene = data.scene;
  const DualMap& map = *data.map;
  const auto& fine = data.fine;
  const auto& coarse = data.coarse;

  Rng rng(99);
  int inside = 0, known = 0;
  for (int i = 0; i < 8000; ++i) {
    const Eigen::Vector3d p = scene.region.center + rng.unitVector() * rng.uniform(0.0, 0.2);
    const bool in = scene.region.contains(p);
    const octomap::OcTree& ref = in ? *fine : *coarse;
    const VoxelState expected = plainState(ref, ref.coordToKey(p.x(), p.y(), p.z()));
    ASSERT_EQ(map.state(p), expected) << p.transpose();
    EXPECT_DOUBLE_EQ(map.resolutionAt(p), in ? 0.003 : 0.01);
    inside += in;
    known += expected != VoxelState::Unknown;
  }
  EXPECT_GT(inside, 200);
  EXPECT_GT(known, 2000);
}

/// OctoMap's tree of each voxel visited by one ray, as the dual map's walk
/// was over trees: the coarse tree outside the sphere, the fine inside.
struct TreeCounts {
  std::size_t voxels = 0, unknown = 0, attention = 0, unknown_attention = 0;
};

template <class Tree>
bool countTreeVoxels(const Tree& tree, const AttentionRegion& region, const detail::WalkRay& ray,
                     double ta, double tb, TreeCounts& counts) {
  return detail::walkKeys(
      tree, ray, detail::WalkEnd::Interval, ta, tb, [&](const octomap::OcTreeKey& key, double) {
        const auto* node = tree.search(key);
        const VoxelState state =
            node == nullptr ? VoxelState::Unknown : classifyLogOdds(node->getLogOdds());
        const bool in = region.contains(keyCenter(tree, key));
        const bool unknown = state == VoxelState::Unknown;
        ++counts.voxels;
        counts.unknown += unknown;
        counts.attention += in;
        counts.unknown_attention += unknown && in;
        return state != VoxelState::Occupied;
      });
}

TreeCounts treeRay(const Integrated& data, const Eigen::Vector3d& origin,
                   const Eigen::Vector3d& direction, double length) {
  const AttentionRegion& region = data.scene.region;
  const detail::WalkRay ray = detail::makeRay(origin, direction.normalized(), length);
  TreeCounts counts;
  const auto inside = detail::lineSphereInterval(ray.originVector(), ray.directionVector(),
                                                 region.center, region.radius);
  if (!inside || inside->second <= 0 || inside->first >= length) {
    countTreeVoxels(*data.coarse, region, ray, 0.0, length, counts);
    return counts;
  }
  const double t0 = std::max(0.0, inside->first), t1 = std::min(length, inside->second);
  if (t0 > 0 && !countTreeVoxels(*data.coarse, region, ray, 0.0, t0, counts)) return counts;
  if (!countTreeVoxels(*data.fine_roi, region, ray, t0, t1, counts)) return counts;
  if (t1 < length) countTreeVoxels(*data.coarse, region, ray, t1, length, counts);
  return counts;
}

/// The gain of a pose by its definition over the reference trees.
ViewpointGain treeGain(const Integrated& data, const std::vector<Eigen::Vector3d>& rays,
                       const Pose& pose, double max_range) {
  ViewpointGain gain;
  double attention_sum = 0, unknown_sum = 0;
  for (const Eigen::Vector3d& r : rays) {
    const TreeCounts c = treeRay(data, pose.translation(), pose.linear() * r, max_range);
    if (c.attention > 0) attention_sum += static_cast<double>(c.unknown_attention) / c.attention;
    if (c.voxels > 0) unknown_sum += static_cast<double>(c.unknown) / c.voxels;
    gain.voxels += c.voxels;
    gain.attention_voxels += c.attention;
  }
  gain.rays = rays.size();
  gain.attention = attention_sum / static_cast<double>(rays.size());
  gain.unknown = unknown_sum / static_cast<double>(rays.size());
  return gain;
}

void checkGains(double max_range) {
  const Integrated& data = integrated(max_range);
  const AttentionRegion& region = data.scene.region;
  const StereoCamera camera = StereoCamera::fieldDefault();
  const GainConfig config{16, 12, 0.6};
  const std::vector<Eigen::Vector3d> rays = cameraRayGrid(camera, config);
  // Candidates on two rings around the sphere and one inside it.
  std::vector<Pose> candidates;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    for (const double distance : {0.18, 0.32}) {
      const Eigen::Vector3d eye =
          region.center + distance * Eigen::Vector3d(std::cos(a), std::sin(a), 0.3 * (i % 3 - 1));
      candidates.push_back(lookAt(eye, region.center));
    }
  }
  candidates.push_back(lookAt(region.center + Eigen::Vector3d(0.01, 0.005, 0.0),
                              region.center + Eigen::Vector3d(0.2, 0, 0)));
  double attention_sum = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    SCOPED_TRACE(i);
    const ViewpointGain expected = treeGain(data, rays, candidates[i], config.max_range);
    const ViewpointGain got = evaluateViewpoint(*data.map, camera, candidates[i], config);
    EXPECT_EQ(got.voxels, expected.voxels);
    EXPECT_EQ(got.attention_voxels, expected.attention_voxels);
    EXPECT_NEAR(got.attention, expected.attention, 1e-12);
    EXPECT_NEAR(got.unknown, expected.unknown, 1e-12);
    attention_sum += expected.attention;
  }
  EXPECT_GT(attention_sum, 0.5);  // the candidates do see the sphere
}

// One test per max range (each test runs in its own process: the scene is
// integrated once for all the checks).
TEST_P(DualMapEquivalence, MatchesPlainTrees) {
  {
    SCOPED_TRACE("fine tree inside the sphere = plain fine OcTree");
    checkFineTree(GetParam());
  }
  {
    SCOPED_TRACE("coarse tree outside the sphere = plain coarse OcTree");
    checkCoarseTree(GetParam());
  }
  {
    SCOPED_TRACE("queries: fine inside, coarse outside");
    checkQueries(GetParam());
  }
  {
    SCOPED_TRACE("every candidate's IG = the IG over the OctoMap trees");
    checkGains(GetParam());
  }
}

INSTANTIATE_TEST_SUITE_P(MaxRange, DualMapEquivalence, ::testing::Values(0.6, -1.0));

TEST(SingleMapModes, EqualPlainOcTreesEverywhere) {
  const Scene scene = makeScene(17, 300);
  for (const auto& [mode, resolution] :
       {std::pair{MapMode::SingleCoarse, 0.01}, std::pair{MapMode::SingleFine, 0.003}}) {
    DualMap map(scene.region, MapConfig{mode, 0.01, 0.003, 0.6});
    ASSERT_EQ(map.coarseTree(), nullptr);
    for (const LabeledCloud& scan : scene.scans) map.insert(scan);
    const auto plain = plainTree(scene, resolution, 0.6);
    EXPECT_EQ(map.roiTree().getNumLeafNodes() > 0, true);
    std::size_t plain_leaves = 0;
    for (auto it = plain->begin_leafs(); it != plain->end_leafs(); ++it) {
      ++plain_leaves;
      const RoiOcTreeNode* node = map.roiTree().search(it.getKey());
      ASSERT_NE(node, nullptr);
      ASSERT_FLOAT_EQ(node->getLogOdds(), it->getLogOdds());
    }
    std::size_t map_leaves = 0;
    for (auto it = map.roiTree().begin_leafs(); it != map.roiTree().end_leafs(); ++it) {
      ++map_leaves;
      const octomap::OcTreeNode* node = plain->search(it.getKey());
      ASSERT_NE(node, nullptr);
      ASSERT_FLOAT_EQ(node->getLogOdds(), it->getLogOdds());
    }
    EXPECT_GT(plain_leaves, 500u);
    EXPECT_GT(map_leaves, 500u);
  }
}

// ROI log-odds against a hand count: per scan, an endpoint voxel gets +hit if
// any of its points is ROI, else +miss; clamped to the occupancy bounds.
TEST(DualMapRoi, EndpointRoiLogOddsFollowTheScans) {
  AttentionRegion region;
  region.center = Eigen::Vector3d(0, 0, 1);
  region.radius = 0.05;
  DualMap map(region);
  const Eigen::Vector3d origin(0, 0, 0.7);
  const octomap::point3d v = map.roiTree().keyToCoord(map.roiTree().coordToKey(0.0, 0.0, 1.0));
  const Eigen::Vector3d voxel(v.x(), v.y(), v.z());
  const auto scan = [&](std::vector<std::uint8_t> labels) {
    LabeledCloud cloud;
    cloud.origin = origin;
    for (std::size_t i = 0; i < labels.size(); ++i) {  // all in the same 3 mm voxel
      cloud.points.push_back(Eigen::Vector3d(voxel.x() + 0.0003 * i, voxel.y(), voxel.z()));
    }
    cloud.roi = std::move(labels);
    map.insert(cloud);
  };
  const float hit = std::log(0.7 / 0.3), miss = std::log(0.4 / 0.6);
  const auto roiLogOdds = [&] {
    return map.roiTree()
        .search(map.roiTree().coordToKey(voxel.x(), voxel.y(), voxel.z()))
        ->getRoiLogOdds();
  };
  scan({0, 1, 0});  // any ROI point in the voxel: one ROI hit
  EXPECT_NEAR(roiLogOdds(), hit, 1e-6);
  EXPECT_TRUE(map.isRoi(voxel));
  scan({0, 0});
  EXPECT_NEAR(roiLogOdds(), hit + miss, 1e-6);
  scan({0});
  scan({0});
  EXPECT_NEAR(roiLogOdds(), hit + 3 * miss, 1e-6);
  EXPECT_FALSE(map.isRoi(voxel));
  for (int i = 0; i < 20; ++i) scan({1});
  EXPECT_NEAR(roiLogOdds(), std::log(0.971 / (1 - 0.971)), 1e-5);  // clamped at clamp_max
  EXPECT_EQ(map.state(voxel), VoxelState::Occupied);
  // Free space on the way there carries no ROI evidence.
  const Eigen::Vector3d mid(voxel.x(), voxel.y(), 0.97);
  EXPECT_EQ(map.state(mid), VoxelState::Free);
  EXPECT_FALSE(map.isRoi(mid));
}

TEST(DualMapInsert, RejectsMismatchedLabels) {
  AttentionRegion region;
  DualMap map(region);
  LabeledCloud cloud;
  cloud.points.resize(3, Eigen::Vector3d(0.1, 0, 0));
  cloud.roi.resize(2, 0);
  EXPECT_THROW(map.insert(cloud), Error);
}

}  // namespace
}  // namespace fvp
