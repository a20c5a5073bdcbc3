#include <array>
#include <cstdint>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/quiet_stderr.hpp>
#include <fvp/io/image_io.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {
namespace fs = std::filesystem;

namespace {

// OpenCV's own log lines ("imread_(...): can't open") would be a second line
// on stderr after fvp's error; fvp reports every failure itself.
[[maybe_unused]] const bool kOpenCvSilenced = [] {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return true;
}();

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// A TIFF's first IFD: ImageWidth (256) and ImageLength (257), SHORT or LONG.
cv::Size tiffHeaderSize(std::ifstream& in, const fs::path& file, bool little) {
  const auto read = [&](std::streamoff at, int bytes) {
    unsigned char b[4] = {};
    in.seekg(at);
    in.read(reinterpret_cast<char*>(b), bytes);
    if (in.gcount() != bytes) throw Error(file, "truncated TIFF header");
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint32_t(b[little ? i : bytes - 1 - i]) << (8 * i);
    return v;
  };
  const std::uint32_t ifd = read(4, 4);
  const std::uint32_t entries = read(ifd, 2);
  long long width = -1, height = -1;
  for (std::uint32_t i = 0; i < entries && i < 4096; ++i) {
    const std::streamoff entry = std::streamoff(ifd) + 2 + 12 * std::streamoff(i);
    const std::uint32_t tag = read(entry, 2), type = read(entry + 2, 2);
    if (tag != 256 && tag != 257) continue;
    const std::uint32_t value = type == 3 ? read(entry + 8, 2) : read(entry + 8, 4);
    (tag == 256 ? width : height) = value;
  }
  if (width < 0 || height < 0) throw Error(file, "TIFF header has no image width or length");
  if (width > kMaxImageSide || height > kMaxImageSide)
    return {kMaxImageSide + 1, kMaxImageSide + 1};  // beyond the limits, whatever it is
  return {static_cast<int>(width), static_cast<int>(height)};
}

cv::Mat readRaw(const fs::path& file, int flags) {
  if (!fs::exists(file)) throw Error(file, "no such file");
  if (!std::ifstream(file, std::ios::binary)) throw Error(file, "cannot read file");
  requireRasterLimits(file, headerSize(file));
  cv::Mat image;
  {
    QuietStderr quiet;  // libpng's warnings
    image = withFile(file, [&] { return cv::imread(file.string(), flags); });
  }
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

cv::Size headerSize(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file, fs::exists(file) ? "cannot read file" : "no such file");
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const auto got = in.gcount();
  in.clear();
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got >= 8 && std::equal(kPng, kPng + 8, head.begin())) {
    if (got < 24 || std::string(head.begin() + 12, head.begin() + 16) != "IHDR")
      throw Error(file, "truncated PNG header");
    const std::uint32_t w = be32(&head[16]), h = be32(&head[20]);
    if (w == 0 || h == 0) throw Error(file, "PNG header declares an empty image");
    if (w > std::uint32_t(kMaxImageSide) || h > std::uint32_t(kMaxImageSide))
      return {kMaxImageSide + 1, kMaxImageSide + 1};
    return {static_cast<int>(w), static_cast<int>(h)};
  }
  if (got >= 8 && ((head[0] == 'I' && head[1] == 'I' && head[2] == 42 && head[3] == 0) ||
                   (head[0] == 'M' && head[1] == 'M' && head[2] == 0 && head[3] == 42)))
    return tiffHeaderSize(in, file, head[0] == 'I');
  return {};
}

void requireRasterLimits(const fs::path& file, const cv::Size& size) {
  if (size.width > kMaxImageSide || size.height > kMaxImageSide ||
      double(size.width) * size.height > kMaxImagePixels)
    throw Error(file, "image header declares " +
                          (size.width > kMaxImageSide || size.height > kMaxImageSide
                               ? std::string("more than ") + std::to_string(kMaxImageSide) +
                                     " pixels a side"
                               : std::to_string(size.width) + "x" + std::to_string(size.height)) +
                          ", beyond the raster limit");
}

cv::Size imageSize(const fs::path& file) {
  const cv::Size size = headerSize(file);
  if (!size.empty()) return size;
  return readRaw(file, cv::IMREAD_UNCHANGED).size();
}

}  // namespace fvp
