#pragma once
// Dense voxel storage of the dual map, after UFOMap and Bonxai: the fine map
// as one dense box over the Attention Region's cube, the coarse map as 16^3
// blocks allocated on first touch. Both keep, per voxel, exactly what a leaf
// of an OctoMap tree keeps (float log-odds, ROI log-odds, whether a node
// exists) plus one byte of flags that a ray walk reads without touching the
// rest, so that an information-gain ray visits a voxel with one load.
// Structure of arrays: the fine flags of an 8 cm region at 3 mm (about
// 160 k voxels) fit in L2 cache.

#include <cstddef>
#include <cstdint>
#include <fvp/map/key_walk.hpp>
#include <fvp/map/voxel_state.hpp>
#include <unordered_map>
#include <vector>

namespace fvp {

/// The flags byte of a voxel.
namespace voxel_bits {
constexpr std::uint8_t kState = 0x03;        // VoxelState: Unknown 0, Free 1, Occupied 2
constexpr std::uint8_t kObserved = 0x04;     // OctoMap would hold a node here
constexpr std::uint8_t kRoi = 0x08;          // ROI log-odds > 0
constexpr std::uint8_t kInAttention = 0x10;  // centre inside the Attention Region
constexpr std::uint8_t kOwned = 0x20;        // this map of the dual map owns the voxel

inline VoxelState state(std::uint8_t bits) { return static_cast<VoxelState>(bits & kState); }
}  // namespace voxel_bits

/// OctoMap's sensor model in its own float arithmetic (OccupancyOcTreeBase).
struct OccupancyModel {
  float hit = 0, miss = 0, clamp_min = 0, clamp_max = 0;
  float roi_hit = 0, roi_miss = 0;

  /// updateNode(key, delta): the early abort at the clamping bounds, then
  /// updateNodeLogOdds. A voxel without a node starts at 0.
  float update(bool observed, float value, float delta) const {
    if (observed && ((delta >= 0 && value >= clamp_max) || (delta <= 0 && value <= clamp_min))) {
      return value;
    }
    return updateLogOdds(observed ? value : 0.0f, delta);
  }
  /// updateNodeLogOdds: add, then clamp.
  float updateLogOdds(float value, float delta) const {
    value += delta;
    if (value < clamp_min) return clamp_min;
    if (value > clamp_max) return clamp_max;
    return value;
  }
};

/// Per-voxel arrays shared by the fine box and the coarse blocks, and the
/// marks of the scan being integrated (OctoMap's computeUpdate key sets).
class VoxelArrays {
 public:
  static constexpr std::uint8_t kMarkFree = 1, kMarkHit = 2, kMarkRoi = 4;

  std::size_t size() const { return bits_.size(); }
  std::uint8_t bits(std::size_t i) const { return bits_[i]; }
  float logOdds(std::size_t i) const { return log_odds_[i]; }
  float roiLogOdds(std::size_t i) const { return roi_ ? roi_log_odds_[i] : 0.0f; }
  bool observed(std::size_t i) const { return (bits_[i] & voxel_bits::kObserved) != 0; }

  /// Sets a voxel as a node of these values would be (map loading).
  void set(std::size_t i, float log_odds, float roi_log_odds) {
    log_odds_[i] = log_odds;
    if (roi_) roi_log_odds_[i] = roi_log_odds;
    refresh(i);
  }

  /// Records one of the scan's updates (OR of the marks). Voxels the map does
  /// not own may be marked: applyMarks skips them, which keeps this one store.
  void mark(std::size_t i, std::uint8_t what) { marks_[i] |= what; }

  /// Applies the scan's updates to the owned voxels as OctoMap's
  /// insertPointCloud does: a hit wins over free space. With ROI values (the
  /// ROI octree) a hit is its endpoint update: occupancy +hit without the
  /// early abort, ROI +hit or +miss.
  void applyMarks(const OccupancyModel& model) {
    for (std::size_t i = 0; i < marks_.size(); ++i) {
      const std::uint8_t m = marks_[i];
      if (m == 0) continue;
      marks_[i] = 0;
      if ((bits_[i] & voxel_bits::kOwned) == 0) continue;
      const bool was_observed = observed(i);
      if ((m & kMarkHit) == 0) {
        log_odds_[i] = model.update(was_observed, log_odds_[i], model.miss);
      } else if (roi_) {
        log_odds_[i] = model.updateLogOdds(was_observed ? log_odds_[i] : 0.0f, model.hit);
        const float roi_before = was_observed ? roi_log_odds_[i] : 0.0f;
        roi_log_odds_[i] =
            model.updateLogOdds(roi_before, (m & kMarkRoi) != 0 ? model.roi_hit : model.roi_miss);
      } else {
        log_odds_[i] = model.update(was_observed, log_odds_[i], model.hit);
      }
      refresh(i);
    }
  }

 protected:
  /// Grows the arrays by n voxels of the given flags (no node).
  void grow(std::size_t n, bool roi) {
    roi_ = roi;
    log_odds_.resize(log_odds_.size() + n, 0.0f);
    if (roi_) roi_log_odds_.resize(log_odds_.size(), 0.0f);
    bits_.resize(log_odds_.size(), 0);
    marks_.resize(log_odds_.size(), 0);
  }
  void setStaticBits(std::size_t i, std::uint8_t bits) { bits_[i] = bits; }

 private:
  void refresh(std::size_t i) {
    std::uint8_t b = bits_[i] & (voxel_bits::kInAttention | voxel_bits::kOwned);
    b |= voxel_bits::kObserved | static_cast<std::uint8_t>(classifyLogOdds(log_odds_[i]));
    if (roi_ && roi_log_odds_[i] > 0.0f) b |= voxel_bits::kRoi;
    bits_[i] = b;
  }

  bool roi_ = false;
  std::vector<float> log_odds_;
  std::vector<float> roi_log_odds_;
  std::vector<std::uint8_t> bits_;
  std::vector<std::uint8_t> marks_;
};

/// A dense box of keys [lo, lo + extent) of one resolution (the fine map).
class DenseBox : public VoxelArrays {
 public:
  static constexpr std::ptrdiff_t kOutside = -1;

  DenseBox() = default;
  /// `static_bits(centre)` gives the kInAttention / kOwned flags of a voxel.
  template <class StaticBits>
  DenseBox(const detail::KeyGrid& grid, const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
           StaticBits&& static_bits)
      : lo_(lo) {
    for (int i = 0; i < 3; ++i) extent_[i] = static_cast<unsigned>(hi[i] - lo[i] + 1);
    grow(static_cast<std::size_t>(extent_[0]) * extent_[1] * extent_[2], true);
    forEachKey([&](const octomap::OcTreeKey& key, std::size_t i) {
      setStaticBits(i, static_bits(grid.keyCenter(key)));
    });
  }

  /// Index of the voxel at `key`, or kOutside.
  std::ptrdiff_t index(const octomap::OcTreeKey& key) const {
    const unsigned x = static_cast<unsigned>(key[0] - lo_[0]);
    const unsigned y = static_cast<unsigned>(key[1] - lo_[1]);
    const unsigned z = static_cast<unsigned>(key[2] - lo_[2]);
    if (x >= extent_[0] || y >= extent_[1] || z >= extent_[2]) return kOutside;
    return static_cast<std::ptrdiff_t>((static_cast<std::size_t>(x) * extent_[1] + y) * extent_[2] +
                                       z);
  }

  /// Calls f(key, index) for every voxel of the box, in key order.
  template <class F>
  void forEachKey(F&& f) const {
    std::size_t i = 0;
    for (unsigned x = 0; x < extent_[0]; ++x)
      for (unsigned y = 0; y < extent_[1]; ++y)
        for (unsigned z = 0; z < extent_[2]; ++z, ++i)
          f(octomap::OcTreeKey(static_cast<octomap::key_type>(lo_[0] + x),
                               static_cast<octomap::key_type>(lo_[1] + y),
                               static_cast<octomap::key_type>(lo_[2] + z)),
            i);
  }

 private:
  octomap::OcTreeKey lo_{0, 0, 0};
  unsigned extent_[3] = {0, 0, 0};
};

/// 16^3 blocks of one resolution allocated on first touch (the coarse map).
class VoxelBlocks : public VoxelArrays {
 public:
  static constexpr unsigned kBits = 4;
  static constexpr unsigned kSide = 1u << kBits;
  static constexpr std::size_t kBlockVoxels = kSide * kSide * kSide;
  static constexpr std::ptrdiff_t kAbsent = -1;

  /// The last block a walk looked up, so that most lookups skip the hash.
  struct Cursor {
    std::uint64_t block = ~std::uint64_t{0};
    std::ptrdiff_t base = kAbsent;
  };

  std::size_t blocks() const { return origins_.size(); }

  /// Index of the voxel at `key`, or kAbsent when its block was never touched.
  std::ptrdiff_t find(const octomap::OcTreeKey& key, Cursor& cursor) const {
    const std::uint64_t block = blockOf(key);
    if (block != cursor.block) {
      cursor.block = block;
      const auto it = index_.find(block);
      cursor.base = it == index_.end() ? kAbsent : static_cast<std::ptrdiff_t>(it->second);
    }
    return cursor.base == kAbsent ? kAbsent : cursor.base + local(key);
  }

  /// Index of the voxel at `key`, allocating its block (static_bits as DenseBox's).
  template <class StaticBits>
  std::size_t touch(const octomap::OcTreeKey& key, Cursor& cursor, const detail::KeyGrid& grid,
                    StaticBits&& static_bits) {
    const std::uint64_t block = blockOf(key);
    if (block != cursor.block) enter(key, block, cursor, grid, static_bits);
    return static_cast<std::size_t>(cursor.base) + local(key);
  }

  /// Calls f(key, index) for every voxel of every block.
  template <class F>
  void forEachKey(F&& f) const {
    for (std::size_t b = 0; b < origins_.size(); ++b) {
      detail::forEachKeyInCube(origins_[b], kSide, [&](const octomap::OcTreeKey& key) {
        f(key, b * kBlockVoxels + local(key));
      });
    }
  }

 private:
  static std::uint64_t blockOf(const octomap::OcTreeKey& key) {
    const auto part = [&](int i) { return static_cast<std::uint64_t>(key[i] >> kBits); };
    return (part(0) << 32) | (part(1) << 16) | part(2);
  }
  static std::size_t local(const octomap::OcTreeKey& key) {
    constexpr unsigned m = kSide - 1;
    return ((key[0] & m) << (2 * kBits)) | ((key[1] & m) << kBits) | (key[2] & m);
  }
  template <class StaticBits>
  __attribute__((noinline)) void enter(const octomap::OcTreeKey& key, std::uint64_t block,
                                       Cursor& cursor, const detail::KeyGrid& grid,
                                       StaticBits& static_bits) {
    cursor.block = block;
    auto [it, fresh] = index_.try_emplace(block, size());
    if (fresh) allocate(key, grid, static_bits);
    cursor.base = static_cast<std::ptrdiff_t>(it->second);
  }
  template <class StaticBits>
  void allocate(const octomap::OcTreeKey& key, const detail::KeyGrid& grid,
                StaticBits& static_bits) {
    constexpr unsigned m = ~(kSide - 1) & 0xFFFFu;
    const octomap::OcTreeKey origin(static_cast<octomap::key_type>(key[0] & m),
                                    static_cast<octomap::key_type>(key[1] & m),
                                    static_cast<octomap::key_type>(key[2] & m));
    const std::size_t base = size();
    origins_.push_back(origin);
    grow(kBlockVoxels, false);
    detail::forEachKeyInCube(origin, kSide, [&](const octomap::OcTreeKey& k) {
      setStaticBits(base + local(k), static_bits(grid.keyCenter(k)));
    });
  }

  std::unordered_map<std::uint64_t, std::size_t> index_;
  std::vector<octomap::OcTreeKey> origins_;
};

}  // namespace fvp
