#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/perception/disparity.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {

SgbmOptions::Mode sgbmModeFromName(const std::string& name) {
  if (name == "sgbm") return SgbmOptions::Mode::Sgbm;
  if (name == "hh") return SgbmOptions::Mode::Hh;
  if (name == "3way") return SgbmOptions::Mode::Sgbm3Way;
  if (name == "hh4") return SgbmOptions::Mode::Hh4;
  throw Error("unknown SGBM mode '" + name + "' (sgbm, hh, 3way, hh4)");
}

SgbmOptions sgbmOptionsFor(const StereoCamera& camera, double max_depth) {
  if (!(max_depth > 0)) throw Error("SGBM: the maximum depth must be positive");
  SgbmOptions options;
  options.min_disparity = static_cast<int>(std::floor(camera.disparityFromDepth(max_depth)));
  return options;
}

namespace {

int openCvMode(SgbmOptions::Mode mode) {
  switch (mode) {
    case SgbmOptions::Mode::Hh:
      return cv::StereoSGBM::MODE_HH;
    case SgbmOptions::Mode::Sgbm3Way:
      return cv::StereoSGBM::MODE_SGBM_3WAY;
    case SgbmOptions::Mode::Hh4:
      return cv::StereoSGBM::MODE_HH4;
    case SgbmOptions::Mode::Sgbm:
      break;
  }
  return cv::StereoSGBM::MODE_SGBM;
}

}  // namespace

void SgbmOptions::validate() const {
  if (num_disparities < 16 || num_disparities > 1024 || num_disparities % 16 != 0)
    throw Error("SGBM: the number of disparities must be a multiple of 16 in [16, 1024], not " +
                std::to_string(num_disparities));
  if (min_disparity < -4096 || min_disparity > 4096)
    throw Error("SGBM: the minimum disparity must be in [-4096, 4096]");
  if (block_size < 1 || block_size > 51 || block_size % 2 == 0)
    throw Error("SGBM: the block size must be odd and in [1, 51]");
  if (p1 < 0 || p2 < 0 || (p1 > 0 && p2 > 0 && p2 <= p1))
    throw Error("SGBM: penalties must satisfy 0 < P1 < P2");
  if (uniqueness < 0 || uniqueness > 100) throw Error("SGBM: uniqueness must be in [0, 100]");
  if (speckle_window < 0 || speckle_range < 0)
    throw Error("SGBM: the speckle window and range must not be negative");
  if (!(min_brightness >= 0 && min_brightness <= 255))
    throw Error("SGBM: the minimum brightness must be in [0, 255]");
}

cv::Mat computeDisparity(const cv::Mat& left, const cv::Mat& right, const SgbmOptions& options) {
  options.validate();
  if (left.empty() || left.size() != right.size() || left.type() != right.type() ||
      left.depth() != CV_8U || (left.channels() != 1 && left.channels() != 3))
    throw Error("SGBM: the images must be 8-bit grey or BGR pairs of one size");
  // Penalties per channel per block pixel (see SgbmOptions).
  const int area = options.block_size * options.block_size * left.channels();
  const int p1 = options.p1 > 0 ? options.p1 : 2 * area;
  const int p2 = options.p2 > 0 ? options.p2 : 5 * area;
  const cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      options.min_disparity, options.num_disparities, options.block_size, p1, p2,
      options.disp12_max_diff, options.pre_filter_cap, options.uniqueness, options.speckle_window,
      options.speckle_range, openCvMode(options.mode));
  cv::Mat fixed_point;  // CV_16S, disparity * 16; invalid = (min_disparity - 1) * 16
  if (options.pad_left) {
    // Constant padding: no texture to match, so a padded right pixel never wins
    // over the true match inside the image.
    const int pad = std::max(options.min_disparity, 0) + options.num_disparities;
    cv::Mat padded_left, padded_right;
    cv::copyMakeBorder(left, padded_left, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    cv::copyMakeBorder(right, padded_right, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    cv::Mat padded;
    sgbm->compute(padded_left, padded_right, padded);
    fixed_point = padded.colRange(pad, padded.cols).clone();
  } else {
    sgbm->compute(left, right, fixed_point);
  }
  cv::Mat disparity;
  fixed_point.convertTo(disparity, CV_32F, 1.0 / 16.0);
  // Invalid and non-positive disparities become 0, and so do those within a
  // pixel of either end of the search range: a cost minimum at the end of the
  // range is usually a surface beyond it (e.g. closer than the nearest depth
  // searched), not one at its edge.
  const double lowest = std::max(options.min_disparity, 0) + 1.0;
  const double highest = options.min_disparity + options.num_disparities - 2.0;
  disparity.setTo(0.0f, disparity < lowest);
  disparity.setTo(0.0f, disparity > highest);
  if (options.min_brightness > 0) {
    cv::Mat grey;
    if (left.channels() == 3)
      cv::cvtColor(left, grey, cv::COLOR_BGR2GRAY);
    else
      grey = left.clone();  // blurred below; never touch the caller's image
    cv::blur(grey, grey, cv::Size(5, 5));
    disparity.setTo(0.0f, grey < options.min_brightness);
  }
  return disparity;
}

}  // namespace fvp
