#pragma once
// The seeded random number generator used everywhere randomness is needed:
// the same seed gives the same numbers on every machine (the distributions
// are implemented here, not taken from the standard library, whose
// distributions differ between implementations).

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace fvp {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  /// Next raw 64-bit value (SplitMix64-seeded xoshiro256**).
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi], both inclusive.
  std::int64_t integer(std::int64_t lo, std::int64_t hi);
  /// Normal with the given mean and standard deviation (Box-Muller).
  double normal(double mean = 0.0, double stddev = 1.0);
  /// A unit vector uniform on the sphere.
  Eigen::Vector3d unitVector();
  /// An independent generator derived from this one's seed and `stream`,
  /// e.g. one per trial or per thread, without disturbing this sequence.
  Rng fork(std::uint64_t stream) const;

  /// The whole state (seed, then the four xoshiro words), to save a
  /// generator and go on with it later: fromState(state()) draws what this
  /// one would.
  using State = std::array<std::uint64_t, 5>;
  State state() const { return {seed_, s_[0], s_[1], s_[2], s_[3]}; }
  static Rng fromState(const State& state) {
    Rng rng(state[0]);
    for (int i = 0; i < 4; ++i) rng.s_[i] = state[static_cast<std::size_t>(i) + 1];
    return rng;
  }

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
};

}  // namespace fvp
