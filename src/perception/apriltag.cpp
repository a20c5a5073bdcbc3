#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fvp/core/error.hpp>
#include <fvp/perception/apriltag.hpp>
#include <memory>
#include <opencv2/imgproc.hpp>

namespace fvp {
namespace {

// A libapriltag family with its destructor.
struct Family {
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

Family familyByName(const std::string& name) {
  if (name == "tag36h11") return {tag36h11_create, tag36h11_destroy};
  if (name == "tag25h9") return {tag25h9_create, tag25h9_destroy};
  if (name == "tag16h5") return {tag16h5_create, tag16h5_destroy};
  if (name == "tagStandard41h12") return {tagStandard41h12_create, tagStandard41h12_destroy};
  throw Error("unknown AprilTag family '" + name + "'");
}

// libapriltag's tag frame has y down and z into the face; fvp's has y up and
// z out of it: a half turn about x.
Pose fromApriltagFrame(const apriltag_pose_t& pose) {
  Pose tag = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) tag.linear()(r, c) = MATD_EL(pose.R, r, c);
    tag.translation()(r) = MATD_EL(pose.t, r, 0);
  }
  Pose flip = Pose::Identity();
  flip.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return tag * flip;
}

TagDetection toDetection(apriltag_detection_t* det, const StereoCamera& camera,
                         const Pose& camera_pose, const TagOptions& options) {
  TagDetection out;
  out.id = det->id;
  out.family = options.family;
  out.decision_margin = det->decision_margin;
  out.center = {det->c[0], det->c[1]};
  for (int i = 0; i < 4; ++i) out.corners[i] = {det->p[i][0], det->p[i][1]};
  apriltag_detection_info_t info{det,         options.size_m, camera.fx(),
                                 camera.fy(), camera.cx(),    camera.cy()};
  apriltag_pose_t pose{nullptr, nullptr};
  out.pose_error = estimate_tag_pose(&info, &pose);
  out.tag_in_camera = fromApriltagFrame(pose);
  out.tag_in_world = camera_pose * out.tag_in_camera;
  // libapriltag 3.3 does not export matd_destroy; it is free() of the
  // calloc'd matrix, so free them directly.
  std::free(pose.R);
  std::free(pose.t);
  return out;
}

}  // namespace

TagBitmap tagBitmap(const std::string& family_name, int id) {
  const Family family = familyByName(family_name);
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> tag_family(family.create(),
                                                                              family.destroy);
  if (id < 0 || static_cast<std::uint32_t>(id) >= tag_family->ncodes)
    throw Error("AprilTag " + family_name + " has no id " + std::to_string(id));
  image_u8_t* image = apriltag_to_image(tag_family.get(), id);
  TagBitmap bitmap;
  bitmap.width_at_border = tag_family->width_at_border;
  bitmap.cells = cv::Mat(image->height, image->width, CV_8UC1);
  for (int r = 0; r < image->height; ++r)
    for (int c = 0; c < image->width; ++c)
      bitmap.cells.at<std::uint8_t>(r, c) = image->buf[r * image->stride + c];
  // image_u8_destroy is not exported by libapriltag 3.3: it frees both blocks.
  std::free(image->buf);
  std::free(image);
  return bitmap;
}

namespace {

// One libapriltag pass over a grey image at `decimate`; detections above the
// margin, unsorted.
std::vector<TagDetection> detectAt(const cv::Mat& grey, double decimate, const StereoCamera& camera,
                                   const Pose& camera_pose, const TagOptions& options) {
  const Family family = familyByName(options.family);
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> tag_family(family.create(),
                                                                              family.destroy);
  std::unique_ptr<apriltag_detector_t, void (*)(apriltag_detector_t*)> detector(
      apriltag_detector_create(), apriltag_detector_destroy);
  apriltag_detector_add_family(detector.get(), tag_family.get());
  detector->quad_decimate = static_cast<float>(decimate);
  detector->quad_sigma = static_cast<float>(options.sigma);
  detector->nthreads = std::max(options.threads, 1);
  detector->refine_edges = true;

  image_u8_t frame{grey.cols, grey.rows, static_cast<int32_t>(grey.step[0]), grey.data};
  zarray_t* found = apriltag_detector_detect(detector.get(), &frame);
  std::vector<TagDetection> detections;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->decision_margin < options.min_decision_margin) continue;
    detections.push_back(toDetection(det, camera, camera_pose, options));
  }
  apriltag_detections_destroy(found);
  return detections;
}

}  // namespace

std::vector<TagDetection> detectTags(const cv::Mat& image, const StereoCamera& camera,
                                     const Pose& camera_pose, const TagOptions& options) {
  options.validate();
  if (image.empty() || image.depth() != CV_8U) throw Error("AprilTag: image must be 8-bit");
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image.isContinuous() ? image : image.clone();

  std::vector<TagDetection> detections =
      detectAt(grey, options.decimate, camera, camera_pose, options);
  if (detections.empty() && options.retry_full_resolution && options.decimate > 1)
    detections = detectAt(grey, 1.0, camera, camera_pose, options);
  std::sort(detections.begin(), detections.end(),
            [](const auto& a, const auto& b) { return a.decision_margin > b.decision_margin; });
  return detections;
}

}  // namespace fvp
