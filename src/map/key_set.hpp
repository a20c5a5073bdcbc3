#pragma once
// A set of octree keys for deduplicating one scan's updates: open addressing
// over the 48-bit packed key, much cheaper per insert than octomap::KeySet
// (std::unordered_set), which dominates scan integration at 3 mm otherwise.
// (Private header of the map module.)

// clang-format off
#include <cstddef>
#include <cstdint>
#include <vector>
#include <octomap/OcTreeKey.h>  // uses std::uint16_t without including <cstdint>
// clang-format on

namespace fvp::detail {

class KeySet {
 public:
  explicit KeySet(std::size_t expected = 1024) { rehash(capacityFor(expected)); }

  /// True when the key was not in the set yet.
  bool insert(const octomap::OcTreeKey& key) {
    const std::uint64_t packed = pack(key);
    std::size_t slot = hash(packed) & mask_;
    while (true) {
      const std::uint64_t here = slots_[slot];
      if (here == packed) return false;
      if (here == kEmpty) break;
      slot = (slot + 1) & mask_;
    }
    slots_[slot] = packed;
    if (++size_ * 2 > slots_.size()) rehash(slots_.size() * 2);
    return true;
  }

  bool contains(const octomap::OcTreeKey& key) const {
    const std::uint64_t packed = pack(key);
    std::size_t slot = hash(packed) & mask_;
    while (true) {
      const std::uint64_t here = slots_[slot];
      if (here == packed) return true;
      if (here == kEmpty) return false;
      slot = (slot + 1) & mask_;
    }
  }

  std::size_t size() const { return size_; }

  /// Calls f(key) for every key (in no particular order).
  template <class F>
  void forEach(F&& f) const {
    for (std::uint64_t packed : slots_) {
      if (packed != kEmpty) f(unpack(packed));
    }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static std::uint64_t pack(const octomap::OcTreeKey& key) {
    return (std::uint64_t{key[0]} << 32) | (std::uint64_t{key[1]} << 16) | key[2];
  }
  static octomap::OcTreeKey unpack(std::uint64_t packed) {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(packed >> 32),
                              static_cast<octomap::key_type>(packed >> 16),
                              static_cast<octomap::key_type>(packed));
  }
  static std::size_t hash(std::uint64_t x) {  // splitmix64 finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return static_cast<std::size_t>(x);
  }
  static std::size_t capacityFor(std::size_t expected) {
    std::size_t capacity = 64;
    while (capacity < expected * 2) capacity *= 2;
    return capacity;
  }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    slots_.assign(capacity, kEmpty);
    mask_ = capacity - 1;
    size_ = 0;
    for (std::uint64_t packed : old) {
      if (packed != kEmpty) insert(unpack(packed));
    }
  }

  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace fvp::detail
