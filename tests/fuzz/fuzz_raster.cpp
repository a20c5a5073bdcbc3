// The raster readers: images and masks (PNG), disparities (PNG, TIFF, .npy).
// The first byte picks the reader and file extension, the rest is the file.
#include <fvp/io/disparity_io.hpp>
#include <fvp/io/image_io.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using fvp::fuzz::expectCleanRefusal;
  using fvp::fuzz::writeInput;
  switch (data[0] % 5) {
    case 0:
      expectCleanRefusal([&] { fvp::readImage(writeInput("i.png", data + 1, size - 1)); });
      break;
    case 1:
      expectCleanRefusal([&] { fvp::readMask(writeInput("m.png", data + 1, size - 1)); });
      break;
    case 2:
      expectCleanRefusal([&] { fvp::readDisparity(writeInput("d.png", data + 1, size - 1)); });
      break;
    case 3:
      expectCleanRefusal([&] { fvp::readDisparity(writeInput("d.tiff", data + 1, size - 1)); });
      break;
    default:
      expectCleanRefusal([&] { fvp::readDisparity(writeInput("d.npy", data + 1, size - 1)); });
  }
  return 0;
}
