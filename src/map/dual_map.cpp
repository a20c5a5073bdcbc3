#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/map/dual_map.hpp>
#include <fvp/map/map_bounds.hpp>
#include <type_traits>
#include <utility>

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

namespace {

/// The model as the OctoMap trees hold it (floats of logodds()).
OccupancyModel occupancyModel(const MapConfig& config) {
  OccupancyModel m;
  m.hit = octomap::logodds(config.prob_hit);
  m.miss = octomap::logodds(config.prob_miss);
  m.clamp_min = octomap::logodds(config.clamp_min);
  m.clamp_max = octomap::logodds(config.clamp_max);
  m.roi_hit = octomap::logodds(config.roi_prob_hit);
  m.roi_miss = octomap::logodds(config.roi_prob_miss);
  return m;
}

/// The resolution of the ROI octree: the fine map, or the single tree.
double roiResolution(const MapConfig& config) {
  return config.mode == MapMode::SingleCoarse ? config.coarse_resolution : config.fine_resolution;
}

/// Calls f(key) for every leaf-resolution key under a (possibly pruned) leaf.
template <class Iterator, class F>
void forEachLeafKey(const Iterator& it, unsigned tree_depth, F&& f) {
  detail::forEachKeyInCube(it.getIndexKey(), 1u << (tree_depth - it.getDepth()), f);
}

}  // namespace

DualMap::DualMap(const AttentionRegion& attention, const MapConfig& config)
    : attention_(attention),
      config_(config),
      fine_grid_(roiResolution(config)),
      coarse_grid_(config.coarse_resolution) {
  checkConfig(config_, attention_);
  model_ = occupancyModel(config_);
  if (!dual()) {
    fine_ = std::make_unique<RoiOcTree>(roiResolution(config_));
    applySensorModel(*fine_, config_);
    fine_->setRoiProbHit(config_.roi_prob_hit);
    fine_->setRoiProbMiss(config_.roi_prob_miss);
    return;
  }
  // The fine box: every fine voxel whose cube touches the sphere, and one
  // voxel of margin for walks that end a rounding error past it.
  const Eigen::Vector3d lo = attention_.center.array() - attention_.radius;
  const Eigen::Vector3d hi = attention_.center.array() + attention_.radius;
  octomap::OcTreeKey key_lo, key_hi;
  if (!fine_grid_.coordToKeyChecked(lo.x(), lo.y(), lo.z(), key_lo) ||
      !fine_grid_.coordToKeyChecked(hi.x(), hi.y(), hi.z(), key_hi)) {
    throw Error("map: the Attention Region lies outside the map bounds");
  }
  for (int i = 0; i < 3; ++i) {
    if (key_lo[i] > 0) --key_lo[i];
    if (key_hi[i] < 0xFFFF) ++key_hi[i];
  }
  fine_dense_ = DenseBox(fine_grid_, key_lo, key_hi,
                         [&](const Eigen::Vector3d& c) { return fineStaticBits(c); });
  trees_current_ = false;
}

DualMap::~DualMap() = default;
DualMap::DualMap(DualMap&&) noexcept = default;
DualMap& DualMap::operator=(DualMap&&) noexcept = default;

std::uint8_t DualMap::fineStaticBits(const Eigen::Vector3d& c) const {
  std::uint8_t bits = attentionBits(c);
  if (detail::cubeTouchesBall(c, 0.5 * fine_grid_.getResolution(), attention_.center,
                              attention_.radius)) {
    bits |= voxel_bits::kOwned;
  }
  return bits;
}

std::uint8_t DualMap::coarseStaticBits(const Eigen::Vector3d& c) const {
  std::uint8_t bits = attentionBits(c);
  if (detail::cubeLeavesBall(c, 0.5 * coarse_grid_.getResolution(), attention_.center,
                             attention_.radius)) {
    bits |= voxel_bits::kOwned;
  }
  return bits;
}

void DualMap::setTrees(std::unique_ptr<octomap::OcTree> coarse, std::unique_ptr<RoiOcTree> fine) {
  if (!fine || dual() != static_cast<bool>(coarse)) {
    throw Error(std::string("map: the trees do not match map mode ") + mapModeName(config_.mode));
  }
  if (std::abs(fine->getResolution() - roiResolution(config_)) > 1e-9 ||
      (dual() && std::abs(coarse->getResolution() - config_.coarse_resolution) > 1e-9)) {
    throw Error("map: tree resolutions do not match the map config");
  }
  if (!dual()) {
    fine_ = std::move(fine);
    return;
  }
  DualMap empty(attention_, config_);
  fine_dense_ = std::move(empty.fine_dense_);
  coarse_dense_ = VoxelBlocks();
  const unsigned depth = fine->getTreeDepth();
  for (auto it = fine->begin_leafs(), end = fine->end_leafs(); it != end; ++it) {
    forEachLeafKey(it, depth, [&](const octomap::OcTreeKey& key) {
      const std::ptrdiff_t i = fine_dense_.index(key);
      if (i != DenseBox::kOutside) {
        fine_dense_.set(static_cast<std::size_t>(i), it->getLogOdds(), it->getRoiLogOdds());
      }
    });
  }
  VoxelBlocks::Cursor cursor;
  const auto static_bits = [&](const Eigen::Vector3d& c) { return coarseStaticBits(c); };
  for (auto it = coarse->begin_leafs(), end = coarse->end_leafs(); it != end; ++it) {
    forEachLeafKey(it, coarse->getTreeDepth(), [&](const octomap::OcTreeKey& key) {
      coarse_dense_.set(coarse_dense_.touch(key, cursor, coarse_grid_, static_bits),
                        it->getLogOdds(), 0.0f);
    });
  }
  invalidateTrees();
}

void DualMap::buildTrees() const {
  if (trees_current_) return;
  auto coarse = std::make_unique<octomap::OcTree>(config_.coarse_resolution);
  applySensorModel(*coarse, config_);
  coarse_dense_.forEachKey([&](const octomap::OcTreeKey& key, std::size_t i) {
    if (coarse_dense_.observed(i)) coarse->setNodeValue(key, coarse_dense_.logOdds(i), true);
  });
  coarse->updateInnerOccupancy();
  coarse->prune();
  auto fine = std::make_unique<RoiOcTree>(config_.fine_resolution);
  applySensorModel(*fine, config_);
  fine->setRoiProbHit(config_.roi_prob_hit);
  fine->setRoiProbMiss(config_.roi_prob_miss);
  fine_dense_.forEachKey([&](const octomap::OcTreeKey& key, std::size_t i) {
    if (!fine_dense_.observed(i)) return;
    fine->setNodeValue(key, fine_dense_.logOdds(i), true)->setRoiLogOdds(fine_dense_.roiLogOdds(i));
  });
  fine->updateInnerOccupancy();
  fine->prune();
  coarse_ = std::move(coarse);
  fine_ = std::move(fine);
  trees_current_ = true;
}

const octomap::OcTree* DualMap::coarseTree() const {
  if (!dual()) return nullptr;
  buildTrees();
  return coarse_.get();
}

const RoiOcTree& DualMap::roiTree() const {
  buildTrees();
  return *fine_;
}

bool DualMap::fineAnswers(const Eigen::Vector3d& point) const {
  return !dual() || attention_.contains(point);
}

VoxelState DualMap::state(const Eigen::Vector3d& p) const {
  octomap::OcTreeKey key;
  if (!dual()) {
    if (!fine_->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return VoxelState::Unknown;
    return stateAt(*fine_, key);
  }
  if (fineAnswers(p)) {
    if (!fine_grid_.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return VoxelState::Unknown;
    return roiMapState(key);
  }
  if (!coarse_grid_.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return VoxelState::Unknown;
  VoxelBlocks::Cursor cursor;
  const std::ptrdiff_t i = coarse_dense_.find(key, cursor);
  return i == VoxelBlocks::kAbsent
             ? VoxelState::Unknown
             : voxel_bits::state(coarse_dense_.bits(static_cast<std::size_t>(i)));
}

VoxelState DualMap::roiMapState(const octomap::OcTreeKey& key) const {
  if (!dual()) return stateAt(*fine_, key);
  const std::ptrdiff_t i = fine_dense_.index(key);
  return i == DenseBox::kOutside ? VoxelState::Unknown
                                 : voxel_bits::state(fine_dense_.bits(static_cast<std::size_t>(i)));
}

bool DualMap::isRoi(const Eigen::Vector3d& p) const {
  octomap::OcTreeKey key;
  if (!fineAnswers(p) || !fine_grid_.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return false;
  if (!dual()) return fine_->isRoi(key);
  const std::ptrdiff_t i = fine_dense_.index(key);
  return i != DenseBox::kOutside &&
         (fine_dense_.bits(static_cast<std::size_t>(i)) & voxel_bits::kRoi) != 0;
}

double DualMap::resolutionAt(const Eigen::Vector3d& p) const {
  return fineAnswers(p) ? fine_grid_.getResolution() : coarse_grid_.getResolution();
}

void DualMap::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double max_length, const std::function<bool(const RayVoxel&)>& visit) const {
  walkRay(origin, direction, max_length, [&](const RayStep& step) {
    const detail::KeyGrid& grid = step.fine ? fine_grid_ : coarse_grid_;
    RayVoxel voxel;
    voxel.center = grid.keyCenter(step.key);
    voxel.size = grid.getResolution();
    voxel.t_enter = step.t_enter;
    voxel.state = step.state();
    voxel.in_attention = step.inAttention();
    voxel.roi = step.roi();
    voxel.fine = step.fine;
    return visit(voxel);
  });
}

double DualMap::unknownVolumeInAttention() const {
  const double res = fine_grid_.getResolution();
  std::size_t unknown = 0;
  if (dual()) {
    fine_dense_.forEachKey([&](const octomap::OcTreeKey&, std::size_t i) {
      const std::uint8_t b = fine_dense_.bits(i);
      unknown += (b & voxel_bits::kInAttention) != 0 && (b & voxel_bits::kObserved) == 0;
    });
    return static_cast<double>(unknown) * res * res * res;
  }
  const RoiOcTree& tree = *fine_;
  const Eigen::Vector3d lo = attention_.center.array() - attention_.radius;
  const Eigen::Vector3d hi = attention_.center.array() + attention_.radius;
  octomap::OcTreeKey key_lo, key_hi;
  if (!tree.coordToKeyChecked(lo.x(), lo.y(), lo.z(), key_lo) ||
      !tree.coordToKeyChecked(hi.x(), hi.y(), hi.z(), key_hi)) {
    throw Error("map: the Attention Region lies outside the map bounds");
  }
  octomap::OcTreeKey key;
  for (unsigned x = key_lo[0]; x <= key_hi[0]; ++x) {
    for (unsigned y = key_lo[1]; y <= key_hi[1]; ++y) {
      for (unsigned z = key_lo[2]; z <= key_hi[2]; ++z) {
        key = octomap::OcTreeKey(x, y, z);
        if (attention_.contains(fine_grid_.keyCenter(key)) && tree.search(key) == nullptr) {
          ++unknown;
        }
      }
    }
  }
  return static_cast<double>(unknown) * res * res * res;
}

}  // namespace fvp
