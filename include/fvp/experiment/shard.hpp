#pragma once
// Shards of an experiment, for cluster array jobs: shard I of N holds the
// trials whose place in the plan's order is I mod N. Every process computes
// the same plan, so N shards run every trial exactly once, whichever node
// runs which shard, with no scheduler of our own.

#include <charconv>
#include <cstddef>
#include <optional>
#include <string>

namespace fvp::experiment {

struct Shard {
  std::size_t index = 0;  // I, 0 <= I < N
  std::size_t count = 1;  // N

  /// Whether the trial at `position` in planTrials' order is this shard's.
  bool holds(std::size_t position) const { return position % count == index; }
};

/// "I/N" with decimal I and N, 0 <= I < N; nullopt for anything else
/// ("3/3", "-1/2", "a/b", "0/0", "1/2 ").
inline std::optional<Shard> parseShard(const std::string& text) {
  const char* const end = text.data() + text.size();
  const auto number = [end](const char* from, std::size_t& value) -> const char* {
    // from_chars on an unsigned type takes digits only: no sign, no spaces.
    const auto [stop, error] = std::from_chars(from, end, value);
    return error == std::errc() ? stop : nullptr;
  };
  Shard shard;
  const char* slash = number(text.data(), shard.index);
  if (slash == nullptr || slash == end || *slash != '/') return std::nullopt;
  if (number(slash + 1, shard.count) != end) return std::nullopt;
  if (shard.index >= shard.count) return std::nullopt;
  return shard;
}

}  // namespace fvp::experiment
