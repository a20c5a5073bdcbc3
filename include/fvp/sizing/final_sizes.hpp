#pragma once
// A fruitlet's size from its associated views (DESIGN.md section 3 "Sizing").

#include <Eigen/Core>
#include <fvp/io/tables.hpp>
#include <vector>

namespace fvp {

enum class SizeAggregate {
  Largest,  // the paper: the largest over the views (the least occluded one)
  Median,   // the upper median view
};

struct FinalSizeOptions {
  SizeAggregate aggregate = SizeAggregate::Largest;
  /// Views whose mask fills less than this share of its ellipse (EllipseRow::
  /// fill) do not set the size while the fruitlet has a view that does. The
  /// largest-view rule trusts the least occluded view, but a mask that also
  /// holds a touching fruitlet of the same colour, or a stray fragment, gives
  /// an ellipse around both. Over 53 views of one simulated 8.3 mm fruitlet
  /// the largest view was 24 % oversize (fill 0.57), the largest with fill
  /// >= 0.9 0.2 % over; a whole fruitlet's mask fills 0.98-1.02 of its
  /// ellipse, and the merged masks of that run 0.57-0.85. 0 turns the gate off.
  double min_fill = 0.9;
};

/// One row per fruitlet of `associations` that has at least one sized view
/// (an ellipse row with the same frame and detection), ascending by fruitlet:
/// the aggregated size, the number of sized views, the view that set the size,
/// and the mean registered position of the fruitlet's associated detections
/// (`positions[i]` is the position of `associations[i]`).
std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                const FinalSizeOptions& options = {});

}  // namespace fvp
