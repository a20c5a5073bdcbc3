#pragma once
// The capture folder (docs/design.md#capture-folder): what a planning session writes
// and what sizing reads. Frames are listed from the file names; each part of
// a frame is loaded only when asked for.

#include <filesystem>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/pose.hpp>
#include <fvp/core/stereo_camera.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

using FrameId = int;

/// "000042" for frame 42.
std::string frameName(FrameId id);

enum class Stream { LeftImage, RightImage, Disparity, Mask, Pose };
/// "images/left", "images/right", "disparities", "masks", "poses".
const char* streamName(Stream stream);
constexpr Stream kAllStreams[] = {Stream::LeftImage, Stream::RightImage, Stream::Disparity,
                                  Stream::Mask, Stream::Pose};

class CaptureFolder {
 public:
  /// An existing capture folder; fvp::Error if `root` is not a folder.
  static CaptureFolder open(const std::filesystem::path& root);
  /// A new (or existing) capture folder, with its camera_info written.
  static CaptureFolder create(const std::filesystem::path& root, const StereoCamera& camera);

  const std::filesystem::path& root() const { return root_; }
  /// A file in the folder, e.g. file("sizes.csv").
  std::filesystem::path file(const std::string& name) const { return root_ / name; }

  /// Ids with a file in `stream`, ascending.
  std::vector<FrameId> frames(Stream stream) const;
  /// Ids present in any stream, ascending.
  std::vector<FrameId> frames() const;
  bool has(Stream stream, FrameId id) const;
  /// Path of frame `id` in `stream`: the existing file (any accepted
  /// disparity extension) or, when none exists, the name a writer uses.
  std::filesystem::path path(Stream stream, FrameId id) const;

  /// The stereo camera of camera_info/{left,right}.yaml (loaded once).
  const StereoCamera& camera() const;
  Pose pose(FrameId id) const;
  cv::Mat leftImage(FrameId id) const;  // CV_8UC3 BGR, size checked against camera
  cv::Mat rightImage(FrameId id) const;
  cv::Mat disparity(FrameId id) const;  // CV_32FC1, invalid = 0
  cv::Mat mask(FrameId id) const;       // CV_16UC1

  void writeCamera(const StereoCamera& camera);
  void writePose(FrameId id, const Pose& pose) const;
  void writeLeftImage(FrameId id, const cv::Mat& bgr) const;
  void writeRightImage(FrameId id, const cv::Mat& bgr) const;
  void writeDisparity(FrameId id, const cv::Mat& disparity) const;
  void writeMask(FrameId id, const cv::Mat& labels) const;

  bool hasAttention() const;
  AttentionRegion attention() const;
  void writeAttention(const AttentionRegion& region) const;
  bool hasGroundTruth() const;
  GroundTruth groundTruth() const;

  /// Checks the folder: camera_info readable, every frame of every stream
  /// present in each of `required` and in every other non-empty stream, image,
  /// disparity and mask sizes equal to camera_info's. Throws fvp::Error naming
  /// the first offending file.
  void validate(const std::vector<Stream>& required = {Stream::Pose}) const;

 private:
  explicit CaptureFolder(std::filesystem::path root) : root_(std::move(root)) {}
  void checkSize(const std::filesystem::path& file, const cv::Size& size) const;

  std::filesystem::path root_;
  mutable std::optional<StereoCamera> camera_;
};

}  // namespace fvp
