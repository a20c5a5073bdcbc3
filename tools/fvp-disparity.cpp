// fvp-disparity: SGBM disparity maps from the rectified stereo pairs of
// capture folders (docs/design.md#disparity), written to disparities/NNNNNN.tiff.
#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/perception/disparity.hpp>
#include <iostream>

#include "cli.hpp"

namespace {

fvp::SgbmOptions sgbmOptions(const fvp::cli::Args& args, const fvp::StereoCamera& camera) {
  fvp::SgbmOptions o =
      fvp::sgbmOptionsFor(camera, args.number("max-depth", fvp::Range::positive(1000)));
  if (args.get("min-disparity") != "auto")
    o.min_disparity = static_cast<int>(args.integer("min-disparity"));
  o.num_disparities = static_cast<int>(args.integer("num-disparities"));
  o.block_size = static_cast<int>(args.integer("block-size"));
  o.p1 = static_cast<int>(args.integer("p1"));
  o.p2 = static_cast<int>(args.integer("p2"));
  o.uniqueness = static_cast<int>(args.integer("uniqueness"));
  o.speckle_window = static_cast<int>(args.integer("speckle-window"));
  o.speckle_range = static_cast<int>(args.integer("speckle-range"));
  o.disp12_max_diff = static_cast<int>(args.integer("disp12-max-diff"));
  fvp::cli::asUsage([&] { o.mode = fvp::sgbmModeFromName(args.get("mode")); });
  o.pad_left = args.integer("pad-left") != 0;
  o.min_brightness = args.number("min-brightness");
  fvp::cli::asUsage([&] { o.validate(); });
  return o;
}

void process(const std::filesystem::path& root, const fvp::cli::Args& args) {
  const fvp::CaptureFolder capture = fvp::CaptureFolder::open(root);
  const fvp::SgbmOptions options = sgbmOptions(args, capture.camera());
  const bool missing_only = args.has("missing-only");
  const auto frames = capture.frames(fvp::Stream::LeftImage);
  if (frames.empty()) throw fvp::Error(root, "no left images");
  int written = 0;
  for (const fvp::FrameId id : frames) {
    if (missing_only && capture.has(fvp::Stream::Disparity, id)) continue;
    if (!capture.has(fvp::Stream::RightImage, id))
      throw fvp::Error(capture.path(fvp::Stream::RightImage, id), "no such file");
    capture.writeDisparity(
        id, fvp::computeDisparity(capture.leftImage(id), capture.rightImage(id), options));
    ++written;
  }
  std::cerr << root.string() << ": " << written << " disparity maps\n";
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-disparity", [&] {
    fvp::cli::Args args("fvp-disparity", "CAPTURE... [options]",
                        "Computes disparities/NNNNNN.tiff (32-bit float pixels, 0 = invalid) from\n"
                        "images/left and images/right with OpenCV StereoSGBM.");
    const fvp::SgbmOptions defaults;
    args.positionals("CAPTURE", 1, -1, "capture folders")
        .option("min-disparity", "auto",
                "smallest disparity searched (pixels); auto = fx*baseline/max-depth")
        .option("max-depth", "1.0", "farthest depth searched when min-disparity is auto (m)")
        .option("num-disparities", fvp::cli::defaultText(defaults.num_disparities),
                "disparity range, a multiple of 16")
        .option("block-size", fvp::cli::defaultText(defaults.block_size),
                "matched block size (odd)")
        .option("p1", fvp::cli::defaultText(defaults.p1),
                "SGBM penalty P1 (0 = 2*channels*block^2)")
        .option("p2", fvp::cli::defaultText(defaults.p2),
                "SGBM penalty P2 (0 = 5*channels*block^2)")
        .option("uniqueness", fvp::cli::defaultText(defaults.uniqueness), "uniqueness ratio (%)")
        .option("speckle-window", fvp::cli::defaultText(defaults.speckle_window),
                "speckle filter window (pixels, 0 = off)")
        .option("speckle-range", fvp::cli::defaultText(defaults.speckle_range),
                "speckle filter disparity range")
        .option("disp12-max-diff", fvp::cli::defaultText(defaults.disp12_max_diff),
                "left-right consistency tolerance (pixels, -1 = off)")
        .option("mode", "sgbm", "sgbm, hh, 3way or hh4")
        .option("min-brightness", fvp::cli::defaultText(defaults.min_brightness),
                "darker pixels (5x5 mean grey) are invalid (0 = off)")
        .option("pad-left", fvp::cli::defaultText(defaults.pad_left),
                "1: pad images so the leftmost columns get disparities too")
        .flag("missing-only", "skip frames that already have a disparity map");
    args.parse(argc, argv);
    sgbmOptions(args, fvp::StereoCamera::fieldDefault());  // bad flags: exit 2 before any folder
    return fvp::cli::forEachFolder("fvp-disparity", args.positional(),
                                   [&](const auto& root) { process(root, args); });
  });
}
