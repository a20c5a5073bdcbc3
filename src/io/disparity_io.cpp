#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/quiet_stderr.hpp>
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>
#include <opencv2/imgcodecs.hpp>

namespace fvp {
namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// "1080, 1440" -> rows, cols, each in 1..kMaxImageSide (no sscanf overflow).
bool parseDims(const std::string& dims, int& rows, int& cols) {
  const auto comma = dims.find(',');
  const auto trim = [](std::string t) {
    t.erase(0, t.find_first_not_of(' '));
    t.erase(t.find_last_not_of(' ') + 1);
    return t;
  };
  const auto r = parseInteger(trim(dims.substr(0, comma)), 1, kMaxImageSide);
  const auto c = parseInteger(trim(dims.substr(comma + 1)), 1, kMaxImageSide);
  if (!r || !c) return false;
  rows = static_cast<int>(*r);
  cols = static_cast<int>(*c);
  return true;
}

// NumPy .npy, version 1-3, little-endian float32, C order, 2-D.
cv::Mat readNpy(const fs::path& file) {
  const std::string bytes = readText(file);
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
    throw Error(file, "not a .npy file");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8;
    offset = 10;
  } else {
    if (bytes.size() < 12) throw Error(file, "truncated .npy header");
    for (int i = 0; i < 4; ++i)
      header_len |= std::size_t(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    offset = 12;
  }
  if (bytes.size() < offset + header_len) throw Error(file, "truncated .npy header");
  const std::string header = bytes.substr(offset, header_len);
  if (header.find("'descr': '<f4'") == std::string::npos)
    throw Error(file, ".npy disparity must be little-endian float32 ('<f4')");
  if (header.find("'fortran_order': False") == std::string::npos)
    throw Error(file, ".npy disparity must be in C order");
  if (header.empty() || header.back() != '\n' || header.front() != '{')
    throw Error(file, ".npy header is not a dictionary ending in a newline");
  // The shape tuple, e.g. "'shape': (1080, 1440), ": exactly two integers.
  const auto at = header.find("'shape'");
  const auto open = at == std::string::npos ? at : header.find('(', at);
  const auto close = open == std::string::npos ? open : header.find(')', open);
  if (close == std::string::npos) throw Error(file, ".npy header has no shape");
  std::string dims = header.substr(open + 1, close - open - 1);
  while (!dims.empty() && (dims.back() == ' ' || dims.back() == ',')) dims.pop_back();
  int rows = 0, cols = 0;
  if (std::count(dims.begin(), dims.end(), ',') != 1 || !parseDims(dims, rows, cols))
    throw Error(file, ".npy disparity must be a 2-D array of at most " +
                          std::to_string(kMaxImageSide) + " a side");
  requireRasterLimits(file, {cols, rows});
  const std::size_t data_bytes = std::size_t(rows) * cols * sizeof(float);
  const std::size_t have = bytes.size() - offset - header_len;
  if (have != data_bytes)
    throw Error(file, std::string(have < data_bytes ? "truncated" : "overlong") +
                          " .npy data: the header's shape needs " + std::to_string(data_bytes) +
                          " bytes, the file holds " + std::to_string(have));
  cv::Mat disparity(rows, cols, CV_32FC1);
  std::memcpy(disparity.data, bytes.data() + offset + header_len, data_bytes);
  return disparity;
}

}  // namespace

cv::Mat readDisparity(const fs::path& file) {
  if (!fs::exists(file)) throw Error(file, "no such file");
  const std::string ext = lowerExtension(file);
  cv::Mat disparity;
  if (ext == ".npy") {
    disparity = readNpy(file);
  } else {
    if (!std::ifstream(file, std::ios::binary)) throw Error(file, "cannot read file");
    requireRasterLimits(file, headerSize(file));
    cv::Mat raw;
    {
      QuietStderr quiet;  // libpng's and libtiff's warnings
      raw = withFile(file, [&] { return cv::imread(file.string(), cv::IMREAD_UNCHANGED); });
    }
    if (raw.empty())
      throw Error(file, "not a readable disparity image (corrupt or unknown format)");
    if (raw.channels() != 1) throw Error(file, "disparity must have one channel");
    if (ext == ".png") {
      if (raw.depth() != CV_16U) throw Error(file, "PNG disparity must be 16-bit (disparity*256)");
      raw.convertTo(disparity, CV_32F, 1.0 / 256.0);
    } else {
      if (raw.depth() != CV_32F) throw Error(file, "TIFF disparity must be 32-bit float");
      disparity = raw;
    }
  }
  // One convention in memory: invalid = 0.
  disparity.forEach<float>([](float& d, const int*) {
    if (!std::isfinite(d) || d < 0) d = 0;
  });
  return disparity;
}

void writeDisparity(const fs::path& file, const cv::Mat& disparity) {
  if (disparity.type() != CV_32FC1) throw Error(file, "disparity to write must be 32-bit float");
  writeAtomic(file, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), disparity)) throw Error(file, "cannot write disparity TIFF");
  });
}

}  // namespace fvp
