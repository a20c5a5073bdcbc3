#pragma once
// Images and instance masks. In memory images are OpenCV's 8-bit BGR
// (CV_8UC3); on disk they are ordinary RGB PNGs. Masks are CV_16UC1 labels,
// 0 = background, k = detection k.

#include <filesystem>
#include <opencv2/core.hpp>

namespace fvp {

/// Largest raster fvp reads (docs/input-limits.md): 16384 a side and 2^26
/// pixels (the field camera is 1440x1080). Checked from the file's header
/// before anything is decoded, so a small file cannot claim gigabytes.
constexpr int kMaxImageSide = 16384;
constexpr double kMaxImagePixels = 67108864.0;

/// An 8-bit colour image (grey images are expanded to 3 channels).
cv::Mat readImage(const std::filesystem::path& file);
void writeImage(const std::filesystem::path& file, const cv::Mat& bgr);

/// A 16-bit single-channel instance mask; fvp::Error if the file is not one.
cv::Mat readMask(const std::filesystem::path& file);
void writeMask(const std::filesystem::path& file, const cv::Mat& labels);

/// Width and height of an image file, reading only its header where the
/// format allows (PNG, TIFF), else the whole image.
cv::Size imageSize(const std::filesystem::path& file);

/// Width and height from the header of a PNG or TIFF file without decoding
/// it; an empty size for other formats. fvp::Error when the header is corrupt.
cv::Size headerSize(const std::filesystem::path& file);

/// fvp::Error unless `size` is within the raster limits above.
void requireRasterLimits(const std::filesystem::path& file, const cv::Size& size);

}  // namespace fvp
