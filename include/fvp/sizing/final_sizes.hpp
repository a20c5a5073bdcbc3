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

/// One row per fruitlet of `associations` that has at least one sized view
/// (an ellipse row with the same frame and detection), ascending by fruitlet:
/// the aggregated size, the number of sized views, the view that set the size,
/// and the mean registered position of the fruitlet's associated detections
/// (`positions[i]` is the position of `associations[i]`).
std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                SizeAggregate aggregate = SizeAggregate::Largest);

}  // namespace fvp
