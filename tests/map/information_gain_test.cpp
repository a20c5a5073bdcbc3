// Information gain against a brute-force ray march on a hand-built map: every
// voxel a ray crosses is found by slab-testing all voxels near the ray, not by
// stepping, and the counts follow docs/design.md#information-gain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/map/information_gain.hpp>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

namespace fvp {
namespace {

using Key = std::tuple<int, int, int>;
using Truth = std::map<Key, VoxelState>;

StereoCamera testCamera() { return StereoCamera(1740, 1740, 719.5, 539.5, 1440, 1080, 0.06); }

AttentionRegion testRegion() {
  AttentionRegion region;
  region.center = Eigen::Vector3d(0.5013, 0.1027, 0.8041);
  region.radius = 0.0517;
  return region;
}

float logOddsOf(VoxelState state, Rng& rng) {
  switch (state) {
    case VoxelState::Free:
      return static_cast<float>(std::log(0.2 / 0.8));
    case VoxelState::Occupied:
      return static_cast<float>(std::log(0.9 / 0.1));
    case VoxelState::Unknown:
      break;
  }
  const double p = rng.uniform(0.42, 0.58);  // a node, but unknown by its probability
  return static_cast<float>(std::log(p / (1 - p)));
}

/// Fills `tree` around `center` at random, recording every voxel's state.
template <class Tree>
Truth fillAtRandom(Tree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double p_free,
                   double p_occupied, double p_unknown_node, Rng& rng) {
  Truth truth;
  const octomap::OcTreeKey a = tree.coordToKey(lo.x(), lo.y(), lo.z());
  const octomap::OcTreeKey b = tree.coordToKey(hi.x(), hi.y(), hi.z());
  for (int x = a[0]; x <= b[0]; ++x) {
    for (int y = a[1]; y <= b[1]; ++y) {
      for (int z = a[2]; z <= b[2]; ++z) {
        const double u = rng.uniform();
        VoxelState state;
        if (u < p_free) {
          state = VoxelState::Free;
        } else if (u < p_free + p_occupied) {
          state = VoxelState::Occupied;
        } else if (u < p_free + p_occupied + p_unknown_node) {
          state = VoxelState::Unknown;
        } else {
          continue;  // no node
        }
        const octomap::OcTreeKey key(x, y, z);
        tree.setNodeValue(key, logOddsOf(state, rng), true);
        truth[{x, y, z}] = state;
      }
    }
  }
  tree.updateInnerOccupancy();
  return truth;
}

struct HandBuiltMap {
  DualMap map;
  Truth coarse, fine;
};

HandBuiltMap handBuiltMap(MapMode mode) {
  const AttentionRegion region = testRegion();
  HandBuiltMap out{DualMap(region, MapConfig{mode}), {}, {}};
  Rng rng(5);
  const Eigen::Vector3d far = Eigen::Vector3d::Constant(0.4);
  const Eigen::Vector3d near = Eigen::Vector3d::Constant(region.radius + 0.01);
  auto fine = std::make_unique<RoiOcTree>(out.map.resolutionAt(region.center));
  std::unique_ptr<octomap::OcTree> coarse;
  if (mode == MapMode::Dual) {
    coarse = std::make_unique<octomap::OcTree>(out.map.config().coarse_resolution);
    out.coarse =
        fillAtRandom(*coarse, region.center - far, region.center + far, 0.35, 0.012, 0.08, rng);
    out.fine =
        fillAtRandom(*fine, region.center - near, region.center + near, 0.45, 0.01, 0.1, rng);
  } else {
    const double occupied = mode == MapMode::SingleFine ? 0.002 : 0.012;
    const Eigen::Vector3d box = mode == MapMode::SingleFine ? Eigen::Vector3d::Constant(0.1) : far;
    out.fine =
        fillAtRandom(*fine, region.center - box, region.center + box, 0.4, occupied, 0.08, rng);
  }
  out.map.setTrees(std::move(coarse), std::move(fine));
  return out;
}

/// One voxel crossing found by brute force.
struct Crossing {
  double entry;
  Key key;
  bool fine;
};

/// Every voxel of a grid of `resolution` (OctoMap's: centres at (k + 0.5) * res
/// around the origin) that the segment t in [ta, tb] of the ray crosses, by a
/// slab test against each voxel of the segment's bounding box.
void crossings(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double ta, double tb,
               double resolution, bool fine, std::vector<Crossing>& out) {
  if (!(ta < tb)) return;
  const Eigen::Vector3d p = o + ta * d, q = o + tb * d;
  const Eigen::Vector3d lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  const auto index = [&](double c) { return static_cast<int>(std::floor(c / resolution)); };
  for (int x = index(lo.x()) - 1; x <= index(hi.x()) + 1; ++x) {
    for (int y = index(lo.y()) - 1; y <= index(hi.y()) + 1; ++y) {
      for (int z = index(lo.z()) - 1; z <= index(hi.z()) + 1; ++z) {
        const int cell[3] = {x, y, z};
        double enter = -std::numeric_limits<double>::infinity();
        double exit = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i) {
          const double a = cell[i] * resolution, b = (cell[i] + 1) * resolution;
          if (d[i] == 0) {
            if (o[i] < a || o[i] >= b) enter = exit + 1;
            continue;
          }
          const double t1 = (a - o[i]) / d[i], t2 = (b - o[i]) / d[i];
          enter = std::max(enter, std::min(t1, t2));
          exit = std::min(exit, std::max(t1, t2));
        }
        if (enter < exit && exit > ta && enter <= tb) {
          // OctoMap keys are the cell index offset by 2^15.
          out.push_back({std::max(enter, ta), {x + 32768, y + 32768, z + 32768}, fine});
        }
      }
    }
  }
}

ViewpointGain bruteForceGain(const HandBuiltMap& hand, const Pose& pose,
                             const std::vector<Eigen::Vector3d>& camera_rays, double max_range) {
  const AttentionRegion& region = hand.map.attention();
  const bool dual = hand.map.mode() == MapMode::Dual;
  const double fine_res = hand.map.roiTree().getResolution();
  const double coarse_res = dual ? hand.map.coarseTree()->getResolution() : 0;
  ViewpointGain gain;
  double attention_sum = 0, unknown_sum = 0;
  for (const Eigen::Vector3d& camera_ray : camera_rays) {
    const Eigen::Vector3d o = pose.translation();
    const Eigen::Vector3d d = (pose.linear() * camera_ray).normalized();
    // Segments: coarse outside the sphere, fine inside (dual); the single tree.
    std::vector<Crossing> path;
    if (!dual) {
      crossings(o, d, 0, max_range, fine_res, true, path);
    } else {
      const Eigen::Vector3d oc = o - region.center;
      const double b = oc.dot(d), c = oc.squaredNorm() - region.radius * region.radius;
      const double disc = b * b - c;
      double t0 = max_range, t1 = max_range;
      if (disc >= 0) {
        t0 = std::clamp(-b - std::sqrt(disc), 0.0, max_range);
        t1 = std::clamp(-b + std::sqrt(disc), 0.0, max_range);
      }
      std::vector<Crossing> first, middle, last;
      crossings(o, d, 0, t0, coarse_res, false, first);
      crossings(o, d, t0, t1, fine_res, true, middle);
      crossings(o, d, t1, max_range, coarse_res, false, last);
      for (auto* part : {&first, &middle, &last}) {
        std::sort(part->begin(), part->end(),
                  [](const Crossing& a, const Crossing& b) { return a.entry < b.entry; });
        path.insert(path.end(), part->begin(), part->end());
      }
    }
    if (!dual) {
      std::sort(path.begin(), path.end(),
                [](const Crossing& a, const Crossing& b) { return a.entry < b.entry; });
    }
    std::size_t n = 0, n_unknown = 0, n_att = 0, n_att_unknown = 0;
    for (const Crossing& cr : path) {
      const Truth& truth = cr.fine ? hand.fine : hand.coarse;
      const auto it = truth.find(cr.key);
      const VoxelState state = it == truth.end() ? VoxelState::Unknown : it->second;
      const double res = cr.fine ? fine_res : coarse_res;
      const Eigen::Vector3d center((std::get<0>(cr.key) - 32768 + 0.5) * res,
                                   (std::get<1>(cr.key) - 32768 + 0.5) * res,
                                   (std::get<2>(cr.key) - 32768 + 0.5) * res);
      const bool in_attention = (center - region.center).norm() <= region.radius;
      ++n;
      n_unknown += state == VoxelState::Unknown;
      n_att += in_attention;
      n_att_unknown += in_attention && state == VoxelState::Unknown;
      if (state == VoxelState::Occupied) break;
    }
    if (n_att > 0) attention_sum += static_cast<double>(n_att_unknown) / n_att;
    if (n > 0) unknown_sum += static_cast<double>(n_unknown) / n;
    gain.voxels += n;
    gain.unknown_voxels += n_unknown;
    gain.attention_voxels += n_att;
    gain.unknown_attention_voxels += n_att_unknown;
  }
  gain.rays = camera_rays.size();
  gain.attention = attention_sum / gain.rays;
  gain.unknown = unknown_sum / gain.rays;
  return gain;
}

std::vector<Pose> testPoses(const AttentionRegion& region) {
  std::vector<Pose> poses;
  const std::vector<Eigen::Vector3d> offsets = {{0.25, 0.1, 0.08},
                                                {-0.18, 0.2, 0.05},
                                                {0.05, -0.28, -0.1},
                                                {0.01, 0.02, 0.3},
                                                {0.02, 0.01, 0.015}};  // inside the sphere
  for (const Eigen::Vector3d& offset : offsets) {
    poses.push_back(lookAt(region.center + offset, region.center + Eigen::Vector3d(0.01, 0, 0)));
  }
  return poses;
}

void expectSameGain(const ViewpointGain& a, const ViewpointGain& b) {
  EXPECT_EQ(a.rays, b.rays);
  EXPECT_EQ(a.voxels, b.voxels);
  EXPECT_EQ(a.unknown_voxels, b.unknown_voxels);
  EXPECT_EQ(a.attention_voxels, b.attention_voxels);
  EXPECT_EQ(a.unknown_attention_voxels, b.unknown_attention_voxels);
  EXPECT_NEAR(a.attention, b.attention, 1e-12);
  EXPECT_NEAR(a.unknown, b.unknown, 1e-12);
}

TEST(CameraRayGrid, PixelCentresOfAnEvenGrid) {
  const StereoCamera camera = testCamera();
  const auto rays = cameraRayGrid(camera, GainConfig{2, 2, 0.6});
  ASSERT_EQ(rays.size(), 4u);
  // u = (i + 0.5) * 1440 / 2 - 0.5, v = (j + 0.5) * 1080 / 2 - 0.5, row by row.
  const double us[2] = {359.5, 1079.5}, vs[2] = {269.5, 809.5};
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d expected =
          Eigen::Vector3d((us[i] - 719.5) / 1740, (vs[j] - 539.5) / 1740, 1).normalized();
      EXPECT_NEAR((rays[j * 2 + i] - expected).norm(), 0, 1e-12);
    }
  }
  EXPECT_THROW(cameraRayGrid(camera, GainConfig{0, 3, 0.6}), Error);
}

class GainAgainstBruteForce : public ::testing::TestWithParam<MapMode> {};

TEST_P(GainAgainstBruteForce, EveryPoseMatches) {
  const HandBuiltMap hand = handBuiltMap(GetParam());
  const StereoCamera camera = testCamera();
  const GainConfig config{9, 7, 0.33};
  const std::vector<Eigen::Vector3d> rays = cameraRayGrid(camera, config);
  const std::vector<Pose> poses = testPoses(hand.map.attention());
  const std::vector<ViewpointGain> parallel =
      evaluateViewpoints(hand.map, camera, poses, config, 3);
  ASSERT_EQ(parallel.size(), poses.size());
  double attention_total = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    SCOPED_TRACE(i);
    const ViewpointGain expected = bruteForceGain(hand, poses[i], rays, config.max_range);
    expectSameGain(evaluateViewpoint(hand.map, camera, poses[i], config), expected);
    expectSameGain(parallel[i], expected);
    attention_total += expected.attention;
    EXPECT_GT(expected.voxels, 2 * rays.size());
  }
  EXPECT_GT(attention_total, 0.1);  // the poses do see unknown space in the sphere
}

INSTANTIATE_TEST_SUITE_P(Modes, GainAgainstBruteForce,
                         ::testing::Values(MapMode::Dual, MapMode::SingleCoarse,
                                           MapMode::SingleFine),
                         [](const auto& info) { return std::string(mapModeName(info.param)); });

TEST(InformationGain, EmptyMapIsAllUnknownAndNoAttentionGivesZero) {
  const AttentionRegion region = testRegion();
  const DualMap map(region);
  const StereoCamera camera = testCamera();
  const GainConfig config{4, 3, 0.3};
  // Looking at the sphere: every ray in attention is wholly unknown.
  const ViewpointGain toward = evaluateViewpoint(
      map, camera, lookAt(region.center + Eigen::Vector3d(0.2, 0, 0), region.center), config);
  EXPECT_DOUBLE_EQ(toward.unknown, 1.0);
  EXPECT_EQ(toward.unknown_voxels, toward.voxels);
  EXPECT_EQ(toward.unknown_attention_voxels, toward.attention_voxels);
  EXPECT_GT(toward.attention, 0.0);
  // Looking away from it: no ray meets the sphere, so the attention IG is 0.
  const ViewpointGain away = evaluateViewpoint(map, camera,
                                               lookAt(region.center + Eigen::Vector3d(0.2, 0, 0),
                                                      region.center + Eigen::Vector3d(0.6, 0, 0)),
                                               config);
  EXPECT_EQ(away.attention_voxels, 0u);
  EXPECT_DOUBLE_EQ(away.attention, 0.0);
  EXPECT_DOUBLE_EQ(away.unknown, 1.0);
}

}  // namespace
}  // namespace fvp
