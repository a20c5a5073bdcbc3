// Round trips and error cases of images, masks and disparities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io_test_support.hpp"

namespace fvp {
namespace {

using test::scratchDir;

cv::Mat rampDisparity(int rows, int cols) {
  cv::Mat d(rows, cols, CV_32FC1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) d.at<float>(r, c) = 100.0f + 0.37f * r + 0.011f * c;
  return d;
}

// A .npy file written byte by byte from the NumPy format specification.
void writeNpy(const std::filesystem::path& file, const cv::Mat& d, std::size_t cut_bytes = 0) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(d.rows) + ", " + std::to_string(d.cols) + "), }";
  while ((10 + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(d.data), d.total() * sizeof(float));
  bytes.resize(bytes.size() - cut_bytes);
  writeTextAtomic(file, bytes);
}

TEST(DisparityIo, TiffRoundTripsExactly) {
  const auto file = scratchDir("disp_tiff") / "000000.tiff";
  const cv::Mat d = rampDisparity(40, 60);
  writeDisparity(file, d);
  const cv::Mat back = readDisparity(file);
  ASSERT_EQ(back.type(), CV_32FC1);
  EXPECT_EQ(cv::norm(back, d, cv::NORM_INF), 0.0);
}

TEST(DisparityIo, NanAndNegativeReadAsInvalid) {
  const auto file = scratchDir("disp_nan") / "000000.tiff";
  cv::Mat d = rampDisparity(4, 4);
  d.at<float>(1, 1) = std::nanf("");
  d.at<float>(2, 2) = -3;
  writeDisparity(file, d);
  const cv::Mat back = readDisparity(file);
  EXPECT_EQ(back.at<float>(1, 1), 0.0f);
  EXPECT_EQ(back.at<float>(2, 2), 0.0f);
  EXPECT_EQ(back.at<float>(3, 3), d.at<float>(3, 3));
}

TEST(DisparityIo, ReadsNpyFloat32) {
  const auto file = scratchDir("disp_npy") / "000000.npy";
  const cv::Mat d = rampDisparity(7, 9);
  writeNpy(file, d);
  EXPECT_EQ(cv::norm(readDisparity(file), d, cv::NORM_INF), 0.0);
}

TEST(DisparityIo, TruncatedNpyIsNamed) {
  const auto file = scratchDir("disp_npy_cut") / "000000.npy";
  writeNpy(file, rampDisparity(7, 9), 5);
  try {
    readDisparity(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), file);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
}

TEST(DisparityIo, Reads16BitPngAsDisparityTimes256) {
  const auto file = scratchDir("disp_png") / "000000.png";
  cv::Mat raw(3, 3, CV_16UC1, cv::Scalar(0));
  raw.at<uint16_t>(0, 0) = 256 * 200 + 128;  // 200.5 px (the format tops out at 256 px)
  raw.at<uint16_t>(2, 1) = 64;               // 0.25 px
  ASSERT_TRUE(cv::imwrite(file.string(), raw));
  const cv::Mat d = readDisparity(file);
  EXPECT_FLOAT_EQ(d.at<float>(0, 0), 200.5f);
  EXPECT_FLOAT_EQ(d.at<float>(2, 1), 0.25f);
  EXPECT_FLOAT_EQ(d.at<float>(1, 1), 0.0f);
}

TEST(DisparityIo, CorruptFileIsNamed) {
  const auto file = scratchDir("disp_corrupt") / "000000.tiff";
  writeTextAtomic(file, "this is not a tiff");
  EXPECT_THROW(readDisparity(file), Error);
}

TEST(MaskIo, SixteenBitLabelsRoundTrip) {
  const auto file = scratchDir("mask") / "000000.png";
  cv::Mat labels(20, 30, CV_16UC1, cv::Scalar(0));
  labels(cv::Rect(2, 3, 5, 4)).setTo(1);
  labels(cv::Rect(10, 10, 3, 3)).setTo(700);  // > 255: needs 16 bits
  writeMask(file, labels);
  EXPECT_EQ(cv::norm(readMask(file), labels, cv::NORM_INF), 0.0);
}

TEST(MaskIo, EightBitMaskIsRejected) {
  const auto file = scratchDir("mask8") / "000000.png";
  ASSERT_TRUE(cv::imwrite(file.string(), cv::Mat(5, 5, CV_8UC1, cv::Scalar(1))));
  try {
    readMask(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a 16-bit"), std::string::npos);
  }
}

TEST(ImageIo, ColourRoundTripsAndSizeIsReadFromTheHeader) {
  const auto file = scratchDir("image") / "000000.png";
  cv::Mat bgr(12, 17, CV_8UC3);
  cv::randu(bgr, 0, 255);
  writeImage(file, bgr);
  EXPECT_EQ(cv::norm(readImage(file), bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(imageSize(file), cv::Size(17, 12));
}

TEST(ImageIo, CorruptPngIsNamed) {
  const auto file = scratchDir("image_bad") / "000000.png";
  writeTextAtomic(file, "\x89PNG garbage");
  try {
    readImage(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), file);
  }
}

}  // namespace
}  // namespace fvp
