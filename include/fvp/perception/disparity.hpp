#pragma once
// Stereo disparity of a rectified pair with OpenCV's semi-global block
// matching, with the reference parameters of docs/design.md#disparity.

#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>
#include <string>

namespace fvp {

struct SgbmOptions {
  enum class Mode { Sgbm, Hh, Sgbm3Way, Hh4 };
  /// Smallest disparity searched. The field camera's disparity is about
  /// 104.4/z px, so 320 disparities from 0 see depths >= 0.33 m; raise this
  /// (or num_disparities, a multiple of 16) for closer views.
  int min_disparity = 0;
  int num_disparities = 320;
  int block_size = 3;
  /// Smoothness penalties; 0 means P1 = 2*cn*b^2, P2 = 5*cn*b^2 (cn channels,
  /// b block size). Measured on four simulator frames (median |error| on fruitlet
  /// pixels): OpenCV's customary 8*cn*b^2 and 32*cn*b^2 give 0.88 px, these
  /// 0.57 px; a fruitlet is a small curved surface that strong smoothing
  /// flattens.
  int p1 = 0;
  int p2 = 0;
  int uniqueness = 10;
  int speckle_window = 100;
  int speckle_range = 2;
  int disp12_max_diff = 1;  // left-right check, pixels (< 0 disables)
  int pre_filter_cap = 63;
  Mode mode = Mode::Sgbm;
  /// OpenCV leaves the leftmost min_disparity + num_disparities columns
  /// invalid (their search range leaves the right image). Padding both images
  /// on the left by that much lets those columns match every disparity that
  /// stays inside the right image (d <= u) instead.
  bool pad_left = true;
  /// Pixels whose 5x5 mean grey level in the left image is below this are
  /// invalid (0 = keep all). Beyond the flash's reach the scene is black and
  /// SGBM matches sensor noise there: on simulator captures 46 % of the points
  /// estimated within 0.6 m lay on empty background; with 12, 3 %.
  double min_brightness = 12;

  /// fvp::Error naming the first field out of its range: num_disparities a
  /// multiple of 16 in [16, 1024] (OpenCV's cost volume grows with it),
  /// block_size odd in [1, 51], 0 <= P1 < P2 (or 0), uniqueness in [0, 100],
  /// speckle window/range >= 0, min_brightness in [0, 255].
  void validate() const;
};

/// The defaults with min_disparity chosen for `camera` so that 320
/// disparities cover depths from `max_depth` down to fx*b/(min + 320): for the
/// field camera (fx*b = 104.4 px m) and 1 m, 104..424 px, i.e. 0.25..1 m,
/// which holds every point the map integrates (<= 0.6 m) and fruitlets closer
/// than the 0.33 m that disparities from 0 would reach.
SgbmOptions sgbmOptionsFor(const StereoCamera& camera, double max_depth = 1.0);

/// "sgbm", "hh", "3way", "hh4"; fvp::Error for another name.
SgbmOptions::Mode sgbmModeFromName(const std::string& name);

/// Disparity in pixels of the left image (CV_32FC1), 0 where invalid (no
/// match, within a pixel of either end of the search range, or dark). Both
/// images 8-bit, grey or BGR, of one size.
cv::Mat computeDisparity(const cv::Mat& left, const cv::Mat& right,
                         const SgbmOptions& options = {});

}  // namespace fvp
