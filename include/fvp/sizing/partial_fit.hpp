#pragma once
// An ellipse fitted only to the part of a mask's outline that is the
// fruitlet's own silhouette (docs/sizing.md "Partial views"): an outline
// point next to a nearer surface (a larger disparity, another fruitlet's mask
// that is not behind, or the image border) is an occlusion edge, where the
// mask ends because something hides the fruitlet, and is left out.

#include <fvp/core/option_check.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fvp {

struct PartialFitOptions {
  /// An outline point is an occlusion edge when an occluder lies this close, pixels.
  int occlusion_radius_px = 2;
  /// A neighbour is nearer when its disparity exceeds the outline point's own
  /// by this share: the silhouette of a 10 mm fruitlet at 0.45 m lies about
  /// 1 % of the depth behind its front, a leaf that hides it is in front.
  double nearer_fraction = 0.01;
  /// Fewer free outline points than this share of the outline are not fitted.
  double min_free = 0.3;
  /// Added to both fitted axes, pixels: boundary pixel centres lie inside
  /// the edge of a shape rasterised by pixel centres. Unoccluded ray-cast
  /// 7 and 10 mm fruitlets at 0.45 m (27 and 39 px) came out 0.82 and
  /// 0.92 px short of their diameter without it (the disparity's own -0.6 %
  /// taken out), twice the pixel-centre hull's bias (EllipseOptions::edge_px).
  double edge_px = 0.9;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void PartialFitOptions::validate() const {
  requireOption("PartialFitOptions", "occlusion_radius_px", occlusion_radius_px,
                Range::closed(0, 100));
  requireOption("PartialFitOptions", "nearer_fraction", nearer_fraction, Range::closed(0, 1));
  requireOption("PartialFitOptions", "min_free", min_free, Range::closed(0, 1));
  requireOption("PartialFitOptions", "edge_px", edge_px, Range::closed(0, 100));
}

struct PartialFit {
  double major_px = 0, minor_px = 0;  // full axes, pixels, edge_px added
  double minor_se_px = 0;             // standard error of minor_px from the fit residual
  int free_points = 0;                // outline points that are not occlusion edges
};

/// The points of `outline` (pixel centres of the mask's boundary, image
/// coordinates) that are not occlusion edges of detection `detection` of
/// `labels` (CV_16UC1 or CV_8UC1) with `disparity` (CV_32FC1; invalid <= 0
/// or NaN). `mask_disparity` stands in for an outline point without a valid
/// disparity of its own.
std::vector<cv::Point2f> freeOutline(const cv::Mat& labels, const cv::Mat& disparity, int detection,
                                     double mask_disparity, const std::vector<cv::Point2f>& outline,
                                     const PartialFitOptions& options = {});

/// The ellipse through the free outline points, their least squares radial
/// distances (Levenberg-Marquardt from cv::fitEllipseDirect, which always
/// returns an ellipse, even on an arc), and the standard error of its minor
/// axis, sigma^2 (J^T J)^-1 of the radial residuals; std::nullopt when fewer
/// than min_free of the `outline_points` or than five points are free.
std::optional<PartialFit> fitFreeOutline(const std::vector<cv::Point2f>& free_points,
                                         std::size_t outline_points,
                                         const PartialFitOptions& options = {});

}  // namespace fvp
