#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/planning/utility_heap.hpp>

namespace fvp {

bool UtilityHeap::after(const Candidate& a, const Candidate& b) {
  if (a.utility != b.utility) return a.utility < b.utility;
  return a.index > b.index;
}

UtilityHeap::UtilityHeap(std::vector<Candidate> candidates) : heap_(std::move(candidates)) {
  std::make_heap(heap_.begin(), heap_.end(), &UtilityHeap::after);
}

void UtilityHeap::push(Candidate candidate) {
  heap_.push_back(std::move(candidate));
  std::push_heap(heap_.begin(), heap_.end(), &UtilityHeap::after);
}

Candidate UtilityHeap::pop() {
  if (heap_.empty()) throw Error("UtilityHeap::pop on an empty heap");
  std::pop_heap(heap_.begin(), heap_.end(), &UtilityHeap::after);
  Candidate best = std::move(heap_.back());
  heap_.pop_back();
  return best;
}

std::optional<Candidate> UtilityHeap::popAbove(double threshold) {
  if (heap_.empty() || !(top().utility > threshold)) return std::nullopt;
  return pop();
}

void setUtility(Candidate& candidate, const Eigen::Vector3d& camera_position, double alpha) {
  candidate.cost = (candidate.position() - camera_position).norm();
  candidate.utility = candidate.ig - alpha * candidate.cost;
}

void setRelaxedUtility(Candidate& candidate) {
  // The cost term is below 1e-5 (views lie within metres), far below any IG
  // difference that matters, so it only orders (near) ties.
  constexpr double kTieBreakPerMetre = 1e-6;
  if (std::isfinite(candidate.ig))
    candidate.utility = candidate.ig + kTieBreakPerMetre * candidate.cost;
}

}  // namespace fvp
