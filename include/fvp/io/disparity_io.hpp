#pragma once
// Disparity maps: CV_32FC1 pixels of the left image, invalid = 0.
// Written as 32-bit float TIFF; read from .tiff/.tif, .npy (float32,
// C order) or 16-bit .png holding disparity*256. NaN and negative values read
// as 0 (invalid).

#include <filesystem>
#include <opencv2/core.hpp>

namespace fvp {

cv::Mat readDisparity(const std::filesystem::path& file);
void writeDisparity(const std::filesystem::path& file, const cv::Mat& disparity);

}  // namespace fvp
