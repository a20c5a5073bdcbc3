#pragma once
// Ellipse fitting and per-view sizing (docs/design.md#ellipse-sizing):
// cv::fitEllipse on the convex hull of a detection's mask pixels (the
// authors' code), then
// size = baseline * minor_axis_px / d, d a disparity statistic of the mask,
// the axes corrected for the pixel-centre hull's inward bias (edge_px).

#include <fvp/core/option_check.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/sizing/partial_fit.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace fvp {

enum class DisparityStatistic {
  Median,   // the paper
  Maximum,  // the authors' final code
};

struct EllipseOptions {
  DisparityStatistic disparity = DisparityStatistic::Median;
  int min_pixels = 5;  // smaller masks are not sized
  /// Added to both fitted axes, pixels. The hull of pixel centres lies inside
  /// the true edge of a shape rasterised by pixel centres: over 25 sub-pixel
  /// positions a disc's minor axis came out 0.46 px short at 20 px across,
  /// 0.33 at 25-30 px, 0.31 at 40, 0.25 at 50-60 and 0.22 at 80 (-1.3 % for
  /// a 7 mm fruitlet at 0.45 m). 0.3 px leaves under 0.8 % from 20 px up.
  double edge_px = 0.3;
  /// The fit to the outline that is not an occlusion edge (partial_mm).
  PartialFitOptions partial;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void EllipseOptions::validate() const {
  requireOption("EllipseOptions", "min_pixels", min_pixels, Range::closed(1, 1e8));
  requireOption("EllipseOptions", "edge_px", edge_px, Range::closed(0, 100));
  partial.validate();
}

/// The ellipse and size of detection `detection` of `labels` (CV_16UC1 or
/// CV_8UC1), with `disparity` (CV_32FC1, same size, invalid <= 0 or NaN) and
/// the stereo baseline in metres, with the partial fit (partial_mm,
/// partial_se_mm; NaN when it cannot be fitted). std::nullopt when the mask has fewer than
/// min_pixels pixels or no valid disparity. Throws fvp::Error on bad images.
std::optional<EllipseRow> fitDetectionEllipse(const cv::Mat& labels, const cv::Mat& disparity,
                                              int detection, double baseline,
                                              const EllipseOptions& options = {});

/// The centres of the detection's boundary pixels (mask pixels with a 4-neighbour
/// outside the mask), whose convex hull is the hull of the whole mask. The
/// hull of pixel centres lies inside the rasterised shape's true edge, so a
/// disc comes out slightly small: -0.34 px of diameter at 26 px, -0.26 px at
/// 60 px (measured on discs rasterised by pixel centres).
std::vector<cv::Point2f> maskOutline(const cv::Mat& labels, int detection);

/// `statistic` of the valid disparities of a detection; 0 when there are none.
double maskDisparity(const cv::Mat& labels, const cv::Mat& disparity, int detection,
                     DisparityStatistic statistic);

}  // namespace fvp
