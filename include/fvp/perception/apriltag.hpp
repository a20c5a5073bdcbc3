#pragma once
// AprilTag detection (libapriltag) with the tag's pose in the camera and world
// frames.
//
// Tag frame (docs/design.md#frames-and-conventions): origin at the tag centre, z out of the
// tag's printed face (towards a camera that sees it), x to the right of the
// upright tag image and y up. libapriltag's estimate_tag_pose reports a frame
// with y down and z into the face; the two differ by a half turn about x.

#include <Eigen/Core>
#include <array>
#include <fvp/core/option_check.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fvp {

struct TagOptions {
  std::string family = "tag36h11";  // tag36h11, tag25h9, tag16h5, tagStandard41h12
  double size_m = 0.02795;          // black-border edge length
  double decimate = 2.0;            // libapriltag quad_decimate
  /// When nothing is found at decimate > 1, detect again at full resolution:
  /// a small or oblique tag can vanish in the decimated quad search (seen on
  /// a rendered spindle view with high foliage that decimate 1 finds at
  /// margin 49), while decimate 2 is about 3x faster when it finds the tag.
  bool retry_full_resolution = true;
  double sigma = 0.0;  // libapriltag quad_sigma (blur)
  int threads = 1;
  double min_decision_margin = 20.0;  // weaker detections are dropped

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void TagOptions::validate() const {
  requireOption("TagOptions", "size_m", size_m, Range::positive(10));
  requireOption("TagOptions", "decimate", decimate, Range::closed(1, 16));
  requireOption("TagOptions", "sigma", sigma, Range::nonNegative(100));
  requireOption("TagOptions", "threads", threads, Range::closed(1, 1024));
  requireOption("TagOptions", "min_decision_margin", min_decision_margin, Range::nonNegative(1e6));
}

struct TagDetection {
  int id = 0;
  std::string family;
  std::array<Eigen::Vector2d, 4> corners;  // pixels, libapriltag's order
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double decision_margin = 0;
  double pose_error = 0;  // libapriltag's object-space reprojection error
  Pose tag_in_camera = Pose::Identity();
  Pose tag_in_world = Pose::Identity();
};

/// A tag's printable bitmap: one pixel per cell, white border included
/// (CV_8UC1, 255 white, 0 black, row 0 at the top of the upright tag), and the
/// width of its black square in cells (the tag size measures that square).
struct TagBitmap {
  cv::Mat cells;
  int width_at_border = 0;
};
TagBitmap tagBitmap(const std::string& family, int id);

/// Every tag of `options.family` in a BGR or grey image, strongest first.
std::vector<TagDetection> detectTags(const cv::Mat& image, const StereoCamera& camera,
                                     const Pose& camera_pose, const TagOptions& options = {});

}  // namespace fvp
