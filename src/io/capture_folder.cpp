#include <algorithm>
#include <cstdio>
#include <fvp/core/error.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/io/camera_info_io.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/io/pose_io.hpp>
#include <set>

namespace fvp {
namespace fs = std::filesystem;

namespace {

// The accepted file extensions of a stream; the first is what writers use.
std::vector<std::string> extensions(Stream stream) {
  switch (stream) {
    case Stream::Pose:
      return {".yaml"};
    case Stream::Disparity:
      return {".tiff", ".tif", ".npy", ".png"};
    default:
      return {".png"};
  }
}

// "000042" -> 42; anything else (hidden temp files, README, ...) -> nullopt.
std::optional<FrameId> parseFrameName(const std::string& stem) {
  if (stem.size() != 6 || !std::all_of(stem.begin(), stem.end(), ::isdigit)) return std::nullopt;
  return std::stoi(stem);
}

void requireCameraSize(const fs::path& file, const cv::Size& size, const StereoCamera& cam) {
  if (size.width != cam.width() || size.height != cam.height())
    throw Error(file, "size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                          " disagrees with camera_info " + std::to_string(cam.width()) + "x" +
                          std::to_string(cam.height()));
}

// A raster part read by its format's reader, its size checked against camera_info.
// The header's size is checked first, so a file claiming a huge raster is
// refused before it is decoded.
cv::Mat readSized(const fs::path& file, cv::Mat (*read)(const fs::path&), const StereoCamera& cam) {
  if (fs::exists(file)) {
    const cv::Size declared = headerSize(file);
    requireRasterLimits(file, declared);
    if (!declared.empty()) requireCameraSize(file, declared, cam);
  }
  cv::Mat raster = read(file);
  requireCameraSize(file, raster.size(), cam);
  return raster;
}

}  // namespace

std::string frameName(FrameId id) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%06d", id);
  return buffer;
}

const char* streamName(Stream stream) {
  switch (stream) {
    case Stream::LeftImage:
      return "images/left";
    case Stream::RightImage:
      return "images/right";
    case Stream::Disparity:
      return "disparities";
    case Stream::Mask:
      return "masks";
    case Stream::Pose:
      return "poses";
  }
  return "";
}

CaptureFolder CaptureFolder::open(const fs::path& root) {
  if (!fs::is_directory(root))
    throw Error(root, fs::exists(root) ? "not a folder" : "no such capture folder");
  return CaptureFolder(root);
}

CaptureFolder CaptureFolder::create(const fs::path& root, const StereoCamera& camera) {
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw Error(root, "cannot create capture folder: " + ec.message());
  CaptureFolder folder(root);
  folder.writeCamera(camera);
  return folder;
}

std::vector<FrameId> CaptureFolder::frames(Stream stream) const {
  std::vector<FrameId> ids;
  const fs::path dir = root_ / streamName(stream);
  if (!fs::is_directory(dir)) return ids;
  const auto accepted = extensions(stream);
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path& p = entry.path();
    if (std::find(accepted.begin(), accepted.end(), p.extension().string()) == accepted.end())
      continue;
    if (const auto id = parseFrameName(p.stem().string())) ids.push_back(*id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<FrameId> CaptureFolder::frames() const {
  std::set<FrameId> all;
  for (Stream stream : kAllStreams)
    for (FrameId id : frames(stream)) all.insert(id);
  return {all.begin(), all.end()};
}

fs::path CaptureFolder::path(Stream stream, FrameId id) const {
  const fs::path base = root_ / streamName(stream) / frameName(id);
  const auto accepted = extensions(stream);
  for (const auto& ext : accepted) {
    fs::path candidate = base;
    candidate += ext;
    if (fs::exists(candidate)) return candidate;
  }
  fs::path fallback = base;
  fallback += accepted.front();
  return fallback;
}

bool CaptureFolder::has(Stream stream, FrameId id) const { return fs::exists(path(stream, id)); }

const StereoCamera& CaptureFolder::camera() const {
  if (!camera_) {
    const fs::path left = root_ / "camera_info" / "left.yaml";
    const fs::path right = root_ / "camera_info" / "right.yaml";
    const CameraInfo left_info = readCameraInfo(left);  // each checked on its own first
    const CameraInfo right_info = readCameraInfo(right);
    // What is left is how the pair agrees: sizes, and the right's baseline term.
    camera_ = withFile(right, [&] { return StereoCamera::fromCameraInfo(left_info, right_info); });
  }
  return *camera_;
}

void CaptureFolder::checkSize(const fs::path& file, const cv::Size& size) const {
  requireCameraSize(file, size, camera());
}
Pose CaptureFolder::pose(FrameId id) const { return readPose(path(Stream::Pose, id)); }

cv::Mat CaptureFolder::leftImage(FrameId id) const {
  return readSized(path(Stream::LeftImage, id), readImage, camera());
}

cv::Mat CaptureFolder::rightImage(FrameId id) const {
  return readSized(path(Stream::RightImage, id), readImage, camera());
}

cv::Mat CaptureFolder::disparity(FrameId id) const {
  return readSized(path(Stream::Disparity, id), readDisparity, camera());
}

cv::Mat CaptureFolder::mask(FrameId id) const {
  return readSized(path(Stream::Mask, id), readMask, camera());
}

void CaptureFolder::writeCamera(const StereoCamera& camera) {
  writeCameraInfo(root_ / "camera_info" / "left.yaml", camera.leftInfo());
  writeCameraInfo(root_ / "camera_info" / "right.yaml", camera.rightInfo());
  camera_ = camera;
}

void CaptureFolder::writePose(FrameId id, const Pose& pose) const {
  fvp::writePose(root_ / streamName(Stream::Pose) / (frameName(id) + ".yaml"), pose);
}

void CaptureFolder::writeLeftImage(FrameId id, const cv::Mat& bgr) const {
  writeImage(root_ / streamName(Stream::LeftImage) / (frameName(id) + ".png"), bgr);
}

void CaptureFolder::writeRightImage(FrameId id, const cv::Mat& bgr) const {
  writeImage(root_ / streamName(Stream::RightImage) / (frameName(id) + ".png"), bgr);
}

void CaptureFolder::writeDisparity(FrameId id, const cv::Mat& disparity) const {
  fvp::writeDisparity(root_ / streamName(Stream::Disparity) / (frameName(id) + ".tiff"), disparity);
}

void CaptureFolder::writeMask(FrameId id, const cv::Mat& labels) const {
  fvp::writeMask(root_ / streamName(Stream::Mask) / (frameName(id) + ".png"), labels);
}

bool CaptureFolder::hasAttention() const { return fs::exists(file("attention.yaml")); }
AttentionRegion CaptureFolder::attention() const { return readAttention(file("attention.yaml")); }
void CaptureFolder::writeAttention(const AttentionRegion& region) const {
  fvp::writeAttention(file("attention.yaml"), region);
}
bool CaptureFolder::hasGroundTruth() const { return fs::exists(file("ground_truth.yaml")); }
GroundTruth CaptureFolder::groundTruth() const {
  return readGroundTruth(file("ground_truth.yaml"));
}

void CaptureFolder::validate(const std::vector<Stream>& required) const {
  camera();
  const std::vector<FrameId> all = frames();
  for (Stream stream : kAllStreams) {
    const auto present = frames(stream);
    const bool needed = std::find(required.begin(), required.end(), stream) != required.end();
    if (present.empty() && !needed) continue;
    for (FrameId id : all)
      if (!std::binary_search(present.begin(), present.end(), id))
        throw Error(path(stream, id), "frame " + frameName(id) + " is missing from " +
                                          streamName(stream) + " (present in another stream)");
  }
  for (FrameId id : all) {
    if (has(Stream::Pose, id)) pose(id);
    // Decoded, not only their headers: a truncated image must fail here.
    if (has(Stream::LeftImage, id)) leftImage(id);
    if (has(Stream::RightImage, id)) rightImage(id);
    if (has(Stream::Mask, id)) mask(id);  // size, and really 16-bit
    if (has(Stream::Disparity, id)) disparity(id);
  }
}

}  // namespace fvp
