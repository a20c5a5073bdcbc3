#pragma once
// Images and instance masks. In memory images are OpenCV's 8-bit BGR
// (CV_8UC3); on disk they are ordinary RGB PNGs. Masks are CV_16UC1 labels,
// 0 = background, k = detection k.

#include <filesystem>
#include <opencv2/core.hpp>

namespace fvp {

/// An 8-bit colour image (grey images are expanded to 3 channels).
cv::Mat readImage(const std::filesystem::path& file);
void writeImage(const std::filesystem::path& file, const cv::Mat& bgr);

/// A 16-bit single-channel instance mask; fvp::Error if the file is not one.
cv::Mat readMask(const std::filesystem::path& file);
void writeMask(const std::filesystem::path& file, const cv::Mat& labels);

/// Width and height of an image file, reading only its header where the
/// format allows (PNG), else the whole image.
cv::Size imageSize(const std::filesystem::path& file);

}  // namespace fvp
