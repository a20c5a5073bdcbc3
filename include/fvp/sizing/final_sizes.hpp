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
  /// Only views whose mask fills at least this share of its ellipse
  /// (EllipseRow::fill) set a size, and a fruitlet without such a view is not
  /// sized. The largest-view rule trusts the least occluded view, but a mask
  /// that also holds a touching fruitlet of the same colour, or a stray
  /// fragment, gives an ellipse around both: over 53 views of one simulated
  /// 8.3 mm fruitlet the largest view was 24 % oversize (fill 0.57), the
  /// largest with fill >= 0.9 0.2 % over. A whole fruitlet's mask fills
  /// 0.98-1.02 of its ellipse. A fruitlet never seen whole (in dense foliage
  /// its best view was a 0.55 fill fragment, sized 36 % under) has no
  /// measurable size, as with calipers that cannot reach it: finding whole
  /// views is the planner's job. 0 turns the gate off.
  double min_fill = 0.9;
};

/// One row per fruitlet of `associations` that has at least one sized view
/// (an ellipse row with the same frame and detection) passing min_fill,
/// ascending by fruitlet:
/// the aggregated size, the number of sized views, the view that set the size,
/// and the mean registered position of the fruitlet's associated detections
/// (`positions[i]` is the position of `associations[i]`).
std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                const FinalSizeOptions& options = {});

}  // namespace fvp
