#pragma once
// The planner's max-heap of scored candidates (docs/design.md#utility): the
// highest utility first; equal utilities in sampling order,
// so a run does not depend on the standard library's heap internals.

#include <cstddef>
#include <fvp/planning/candidate.hpp>
#include <optional>
#include <vector>

namespace fvp {

class UtilityHeap {
 public:
  UtilityHeap() = default;
  explicit UtilityHeap(std::vector<Candidate> candidates);

  void push(Candidate candidate);
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  /// The best candidate; the heap must not be empty.
  const Candidate& top() const { return heap_.front(); }
  /// Removes and returns the best candidate; the heap must not be empty.
  Candidate pop();
  /// Pops the best candidate when its utility is above `threshold`, else
  /// returns nothing (and leaves the heap as it is).
  std::optional<Candidate> popAbove(double threshold);

  /// True when a should come out after b: lower utility, or equal utility
  /// and a later sampling index.
  static bool after(const Candidate& a, const Candidate& b);

 private:
  std::vector<Candidate> heap_;
};

/// Utility U = IG - alpha * |p_view - p_camera| of a scored candidate: sets
/// its cost and utility from `ig` (already set) and the current camera position.
void setUtility(Candidate& candidate, const Eigen::Vector3d& camera_position, double alpha);

/// The ordering used once no candidate beats the threshold: IG alone, and
/// among equal IGs (typically all zero: nothing unknown left in view) the
/// candidate farthest from the camera, the most different view. Leaves
/// candidates without an IG (naive samplers) as they are.
void setRelaxedUtility(Candidate& candidate);

}  // namespace fvp
