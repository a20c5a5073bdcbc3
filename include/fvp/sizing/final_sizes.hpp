#pragma once
// A fruitlet's size from its associated views (docs/design.md#ellipse-sizing).

#include <Eigen/Core>
#include <fvp/core/option_check.hpp>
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
  /// Nor do views whose ellipse is flatter than this (minor / major axis).
  /// Apple fruitlets are near-spheres, length / diameter at most ~1.2, so a
  /// whole view has a ratio of at least ~0.83; a fruitlet cut by a straight
  /// occluding edge can leave a convex sliver that fills its ellipse (the
  /// fill gate passes it) but is sized by its short axis: a 9.28 mm
  /// fruitlet seen as a 0.64 sliver was sized 5.32 mm. Over 1433 views sized
  /// within 5 % on 334 paper-preset trials the ratio was at least 0.825.
  /// 0 turns the gate off.
  double min_aspect = 0.8;
  /// Whole views that disagree with the fruitlet's other whole views do not
  /// set the size (docs/sizing.md): a view farther from the median whole
  /// view than outlier_mads scaled MADs (1.4826 MAD, the normal sigma) and
  /// than outlier_floor of the median is dropped, then `aggregate` picks
  /// among the rest. A wrongly associated whole view of a bigger neighbour
  /// is whole, so the fill and aspect gates cannot catch it; this does, as
  /// long as the fruitlet's own whole views are the majority. 0 turns it off.
  double outlier_mads = 3.0;
  double outlier_floor = 0.05;
  /// A fruitlet never seen whole is sized from the partial fits
  /// (EllipseRow::partial_mm) of its best partial_views views, those of the
  /// smallest relative standard error: the largest of their sizes, since an
  /// occlusion the fit did not see only shrinks it (docs/sizing.md). 0: not
  /// sized.
  int partial_views = 3;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void FinalSizeOptions::validate() const {
  requireOption("FinalSizeOptions", "min_fill", min_fill, Range::closed(0, 10));
  requireOption("FinalSizeOptions", "min_aspect", min_aspect, Range::closed(0, 1));
  requireOption("FinalSizeOptions", "outlier_mads", outlier_mads, Range::nonNegative(100));
  requireOption("FinalSizeOptions", "outlier_floor", outlier_floor, Range::closed(0, 1));
  requireOption("FinalSizeOptions", "partial_views", partial_views, Range::closed(0, 1000));
}

/// One row per fruitlet of `associations` that has at least one sized view
/// (an ellipse row with the same frame and detection) passing min_fill and
/// min_aspect, or else a partial fit (partial = true), ascending by fruitlet:
/// the aggregated size, its standard error (from the standard deviation of
/// the consistent whole views, scaled for the largest of them with
/// Largest; with one whole view or for a partial size, its fit's), the number of sized views, the
/// view that set the size, and the mean registered position of the fruitlet's associated detections
/// (`positions[i]` is the position of `associations[i]`).
std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                const FinalSizeOptions& options = {});

}  // namespace fvp
