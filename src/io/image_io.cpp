#include <array>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/image_io.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {
namespace fs = std::filesystem;

namespace {

cv::Mat readRaw(const fs::path& file, int flags) {
  if (!fs::exists(file)) throw Error(file, "no such file");
  cv::Mat image = cv::imread(file.string(), flags);
  if (image.empty()) throw Error(file, "not a readable image (corrupt or unknown format)");
  return image;
}

void writeRaw(const fs::path& file, const cv::Mat& image) {
  writeAtomic(file, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), image)) throw Error(file, "cannot write image");
  });
}

}  // namespace

cv::Mat readImage(const fs::path& file) {
  cv::Mat image = readRaw(file, cv::IMREAD_COLOR);
  if (image.depth() != CV_8U) throw Error(file, "image is not 8-bit");
  return image;
}

void writeImage(const fs::path& file, const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw Error(file, "image to write must be 8-bit BGR");
  writeRaw(file, bgr);
}

cv::Mat readMask(const fs::path& file) {
  cv::Mat mask = readRaw(file, cv::IMREAD_UNCHANGED);
  if (mask.type() != CV_16UC1) throw Error(file, "mask is not a 16-bit single-channel image");
  return mask;
}

void writeMask(const fs::path& file, const cv::Mat& labels) {
  if (labels.type() != CV_16UC1) throw Error(file, "mask to write must be 16-bit single-channel");
  writeRaw(file, labels);
}

cv::Size imageSize(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file, "no such file");
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() == 24 && std::equal(kPng, kPng + 8, head.begin())) {
    const auto be32 = [&](int at) {
      return int(head[at]) << 24 | int(head[at + 1]) << 16 | int(head[at + 2]) << 8 |
             int(head[at + 3]);
    };
    return {be32(16), be32(20)};  // IHDR width, height
  }
  return readRaw(file, cv::IMREAD_UNCHANGED).size();
}

}  // namespace fvp
