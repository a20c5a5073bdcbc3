#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/map_bounds.hpp>
#include <type_traits>
#include <utility>

#include "key_walk.hpp"
#include "sphere_interval.hpp"

namespace fvp {

const char* mapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::SingleCoarse:
      return "single_coarse";
    case MapMode::SingleFine:
      return "single_fine";
    case MapMode::Dual:
      break;
  }
  return "dual";
}

MapMode parseMapMode(const std::string& name) {
  for (MapMode mode : {MapMode::Dual, MapMode::SingleCoarse, MapMode::SingleFine}) {
    if (name == mapModeName(mode)) return mode;
  }
  throw Error("unknown map mode '" + name + "' (expected dual, single_coarse or single_fine)");
}

namespace {

void checkProbability(double p, const char* what) {
  if (!(p > 0.0 && p < 1.0)) throw Error(std::string("map config: ") + what + " must be in (0, 1)");
}

void checkConfig(const MapConfig& config, const AttentionRegion& attention) {
  if (!mapResolutionRange().contains(config.coarse_resolution) ||
      !mapResolutionRange().contains(config.fine_resolution)) {
    throw Error("map config: resolutions must be " + mapResolutionRange().describe() + " m");
  }
  checkAttentionFits(attention, config.mode == MapMode::SingleCoarse ? config.coarse_resolution
                                                                     : config.fine_resolution);
  checkProbability(config.prob_hit, "prob_hit");
  checkProbability(config.prob_miss, "prob_miss");
  checkProbability(config.clamp_min, "clamp_min");
  checkProbability(config.clamp_max, "clamp_max");
  checkProbability(config.roi_prob_hit, "roi_prob_hit");
  checkProbability(config.roi_prob_miss, "roi_prob_miss");
}

template <class Tree>
void applySensorModel(Tree& tree, const MapConfig& config) {
  tree.setProbHit(config.prob_hit);
  tree.setProbMiss(config.prob_miss);
  tree.setClampingThresMin(config.clamp_min);
  tree.setClampingThresMax(config.clamp_max);
}

template <class Tree>
VoxelState stateAt(const Tree& tree, const octomap::OcTreeKey& key) {
  const auto* node = tree.search(key);
  return node == nullptr ? VoxelState::Unknown : classifyLogOdds(node->getLogOdds());
}

}  // namespace

DualMap::DualMap(const AttentionRegion& attention, const MapConfig& config)
    : attention_(attention), config_(config) {
  checkConfig(config_, attention_);
  const double single_resolution =
      config_.mode == MapMode::SingleCoarse ? config_.coarse_resolution : config_.fine_resolution;
  fine_ = std::make_unique<RoiOcTree>(single_resolution);
  applySensorModel(*fine_, config_);
  fine_->setRoiProbHit(config_.roi_prob_hit);
  fine_->setRoiProbMiss(config_.roi_prob_miss);
  if (config_.mode == MapMode::Dual) {
    coarse_ = std::make_unique<octomap::OcTree>(config_.coarse_resolution);
    applySensorModel(*coarse_, config_);
  }
}

DualMap::~DualMap() = default;
DualMap::DualMap(DualMap&&) noexcept = default;
DualMap& DualMap::operator=(DualMap&&) noexcept = default;

void DualMap::setTrees(std::unique_ptr<octomap::OcTree> coarse, std::unique_ptr<RoiOcTree> fine) {
  const bool dual = config_.mode == MapMode::Dual;
  if (!fine || dual != static_cast<bool>(coarse)) {
    throw Error(std::string("map: the trees do not match map mode ") + mapModeName(config_.mode));
  }
  const double fine_resolution =
      config_.mode == MapMode::SingleCoarse ? config_.coarse_resolution : config_.fine_resolution;
  if (std::abs(fine->getResolution() - fine_resolution) > 1e-9 ||
      (dual && std::abs(coarse->getResolution() - config_.coarse_resolution) > 1e-9)) {
    throw Error("map: tree resolutions do not match the map config");
  }
  coarse_ = std::move(coarse);
  fine_ = std::move(fine);
}

bool DualMap::fineAnswers(const Eigen::Vector3d& point) const {
  return !coarse_ || attention_.contains(point);
}

VoxelState DualMap::state(const Eigen::Vector3d& p) const {
  octomap::OcTreeKey key;
  if (fineAnswers(p)) {
    if (!fine_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return VoxelState::Unknown;
    return stateAt(*fine_, key);
  }
  if (!coarse_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return VoxelState::Unknown;
  return stateAt(*coarse_, key);
}

bool DualMap::isRoi(const Eigen::Vector3d& p) const {
  octomap::OcTreeKey key;
  if (!fineAnswers(p) || !fine_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return false;
  return fine_->isRoi(key);
}

double DualMap::resolutionAt(const Eigen::Vector3d& p) const {
  return fineAnswers(p) ? fine_->getResolution() : coarse_->getResolution();
}

void DualMap::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double max_length, const std::function<bool(const RayVoxel&)>& visit) const {
  const double norm = direction.norm();
  if (!(norm > 0) || !(max_length > 0) || !origin.allFinite()) return;
  const detail::WalkRay ray = detail::makeRay(origin, direction / norm, max_length);

  const auto walk = [&](const auto& tree, bool fine, double ta, double tb) {
    const double size = tree.getResolution();
    return detail::walkKeys(
        tree, ray, detail::WalkEnd::Interval, ta, tb,
        [&](const octomap::OcTreeKey& key, double t_enter) {
          RayVoxel voxel;
          voxel.center = Eigen::Vector3d(tree.keyToCoord(key[0]), tree.keyToCoord(key[1]),
                                         tree.keyToCoord(key[2]));
          voxel.size = size;
          voxel.t_enter = t_enter;
          voxel.fine = fine;
          voxel.in_attention = attention_.contains(voxel.center);
          const auto* node = tree.search(key);
          if (node != nullptr) {
            voxel.state = classifyLogOdds(node->getLogOdds());
            if constexpr (std::is_same_v<std::decay_t<decltype(tree)>, RoiOcTree>) {
              voxel.roi = node->isRoi();
            }
          }
          return visit(voxel);
        });
  };

  if (!coarse_) {
    walk(*fine_, true, 0.0, max_length);
    return;
  }
  const auto inside = detail::lineSphereInterval(ray.originVector(), ray.directionVector(),
                                                 attention_.center, attention_.radius);
  if (!inside || inside->second <= 0 || inside->first >= max_length) {
    walk(*coarse_, false, 0.0, max_length);
    return;
  }
  const double t0 = std::max(0.0, inside->first);
  const double t1 = std::min(max_length, inside->second);
  if (t0 > 0 && !walk(*coarse_, false, 0.0, t0)) return;
  if (!walk(*fine_, true, t0, t1)) return;
  if (t1 < max_length) walk(*coarse_, false, t1, max_length);
}

double DualMap::unknownVolumeInAttention() const {
  const RoiOcTree& tree = *fine_;
  const Eigen::Vector3d lo = attention_.center.array() - attention_.radius;
  const Eigen::Vector3d hi = attention_.center.array() + attention_.radius;
  octomap::OcTreeKey key_lo, key_hi;
  if (!tree.coordToKeyChecked(lo.x(), lo.y(), lo.z(), key_lo) ||
      !tree.coordToKeyChecked(hi.x(), hi.y(), hi.z(), key_hi)) {
    throw Error("map: the Attention Region lies outside the map bounds");
  }
  std::size_t unknown = 0;
  octomap::OcTreeKey key;
  for (unsigned x = key_lo[0]; x <= key_hi[0]; ++x) {
    for (unsigned y = key_lo[1]; y <= key_hi[1]; ++y) {
      for (unsigned z = key_lo[2]; z <= key_hi[2]; ++z) {
        key = octomap::OcTreeKey(x, y, z);
        const Eigen::Vector3d center(tree.keyToCoord(key[0]), tree.keyToCoord(key[1]),
                                     tree.keyToCoord(key[2]));
        if (attention_.contains(center) && tree.search(key) == nullptr) ++unknown;
      }
    }
  }
  const double res = tree.getResolution();
  return static_cast<double>(unknown) * res * res * res;
}

}  // namespace fvp
