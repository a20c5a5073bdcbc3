#pragma once
// Ellipse fitting and per-view sizing (DESIGN.md section 3 "Sizing"):
// cv::fitEllipse on the convex hull of a detection's mask, then
// size = baseline * minor_axis_px / d, d a disparity statistic of the mask.

#include <fvp/io/tables.hpp>

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace fvp {

enum class DisparityStatistic {
  Median,   // the paper
  Maximum,  // the authors' final code
};

/// Which points outline a mask before the convex hull.
enum class MaskOutline {
  /// Midpoints of the pixel edges between mask and background (the 0.5
  /// iso-contour of the binary mask). A shape rasterised by pixel centres has
  /// its true edge there on average, so a disc is sized without the ~1 px
  /// shrinkage of pixel centres.
  PixelEdges,
  /// Centres of the mask pixels (the authors' code).
  PixelCenters,
};

struct EllipseOptions {
  DisparityStatistic disparity = DisparityStatistic::Median;
  MaskOutline outline = MaskOutline::PixelEdges;
  int min_pixels = 5;  // smaller masks are not sized
};

/// The ellipse and size of detection `detection` of `labels` (CV_16UC1 or
/// CV_8UC1), with `disparity` (CV_32FC1, same size, invalid <= 0 or NaN) and
/// the stereo baseline in metres. std::nullopt when the mask has fewer than
/// min_pixels pixels or no valid disparity. Throws fvp::Error on bad images.
std::optional<EllipseRow> fitDetectionEllipse(const cv::Mat& labels, const cv::Mat& disparity,
                                              int detection, double baseline,
                                              const EllipseOptions& options = {});

/// The outline points of a detection's mask (see MaskOutline), in pixels.
std::vector<cv::Point2f> maskOutline(const cv::Mat& labels, int detection, MaskOutline outline);

/// `statistic` of the valid disparities of a detection; 0 when there are none.
double maskDisparity(const cv::Mat& labels, const cv::Mat& disparity, int detection,
                     DisparityStatistic statistic);

}  // namespace fvp
