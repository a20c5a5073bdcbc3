#pragma once
// Synthetic frames with analytic truth for the perception tests: flat
// fronto-parallel discs of given colour and depth on a background plane.

#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace fvp::test {

/// A small camera so that tests stay fast: 320x240, fx = 500 px, b = 0.06 m.
inline StereoCamera smallCamera() { return StereoCamera(500, 500, 159.5, 119.5, 320, 240, 0.06); }

struct Disc {
  cv::Point centre;
  int radius;
  cv::Vec3b rgb;
  double depth;  // metres
};

struct SyntheticFrame {
  cv::Mat bgr;                 // CV_8UC3
  cv::Mat disparity;           // CV_32FC1, exact
  std::vector<cv::Mat> truth;  // per disc: CV_8UC1 visible pixels (later discs occlude earlier)
};

inline SyntheticFrame drawDiscs(const StereoCamera& camera, const std::vector<Disc>& discs,
                                const cv::Vec3b& background_rgb, double background_depth) {
  SyntheticFrame frame;
  const cv::Size size(camera.width(), camera.height());
  frame.bgr =
      cv::Mat(size, CV_8UC3, cv::Scalar(background_rgb[2], background_rgb[1], background_rgb[0]));
  frame.disparity =
      cv::Mat(size, CV_32FC1, cv::Scalar(camera.disparityFromDepth(background_depth)));
  cv::Mat owner(size, CV_32SC1, cv::Scalar(-1));
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Disc& d = discs[i];
    cv::circle(owner, d.centre, d.radius, cv::Scalar(static_cast<int>(i)), cv::FILLED, cv::LINE_8);
  }
  for (std::size_t i = 0; i < discs.size(); ++i) {
    frame.truth.push_back(owner == static_cast<int>(i));
    frame.bgr.setTo(cv::Scalar(discs[i].rgb[2], discs[i].rgb[1], discs[i].rgb[0]), frame.truth[i]);
    frame.disparity.setTo(camera.disparityFromDepth(discs[i].depth), frame.truth[i]);
  }
  return frame;
}

/// Intersection over union of two binary masks (non-zero = in).
inline double iou(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b);
  const double uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 0.0;
}

}  // namespace fvp::test
