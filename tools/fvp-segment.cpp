// fvp-segment: fruitlet instance masks of simulated images (nearest palette
// colour in HSV, DBSCAN on 3D points), written to masks/NNNNNN.png; with
// --centroids also centroids.csv from the masks.
#include <fvp/core/error.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/perception/centroids.hpp>
#include <fvp/perception/segmentation.hpp>
#include <iostream>

#include "centroid_options.hpp"
#include "cli.hpp"

namespace {

struct Settings {
  fvp::SegmentationOptions segmentation;
  fvp::CentroidOptions centroid_options;
  bool segment = true;
  bool centroids = false;
};

void segmentFolder(const fvp::CaptureFolder& capture, const fvp::SegmentationOptions& options) {
  const auto frames = capture.frames(fvp::Stream::LeftImage);
  if (frames.empty()) throw fvp::Error(capture.root(), "no left images");
  std::size_t detections = 0;
  for (const fvp::FrameId id : frames) {
    if (!capture.has(fvp::Stream::Disparity, id))
      throw fvp::Error(capture.path(fvp::Stream::Disparity, id),
                       "no such file (run fvp-disparity first)");
    const cv::Mat mask = fvp::segmentFruitlets(capture.leftImage(id), capture.disparity(id),
                                               capture.camera(), options);
    double max_label = 0;
    cv::minMaxLoc(mask, nullptr, &max_label);
    detections += static_cast<std::size_t>(max_label);
    capture.writeMask(id, mask);
  }
  std::cerr << capture.root().string() << ": " << frames.size() << " masks, " << detections
            << " detections\n";
}

void process(const std::filesystem::path& root, const Settings& settings) {
  const fvp::CaptureFolder capture = fvp::CaptureFolder::open(root);
  if (settings.segment) segmentFolder(capture, settings.segmentation);
  if (settings.centroids) {
    const auto rows = fvp::captureCentroids(capture, settings.centroid_options);
    fvp::writeCentroids(capture.file("centroids.csv"), rows);
    std::cerr << root.string() << ": " << rows.size() << " centroids\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-segment", [&] {
    fvp::cli::Args args(
        "fvp-segment", "CAPTURE... [options]",
        "Segments fruitlets in images/left (simulation: each fruitlet of a cluster has one of six\n"
        "palette colours) into masks/NNNNNN.png (16-bit labels, 0 = background). Pixels go to the\n"
        "nearest palette colour in HSV within the threshold; one colour's pixels are split into\n"
        "instances by DBSCAN on their 3D points (needs disparities/); small masks are dropped.\n"
        "With --centroids, also writes centroids.csv: the mean 3D point of each mask (inside\n"
        "attention.yaml's sphere when present), moved 2r/3 back along its viewing ray to the\n"
        "fruitlet's centre. On real data put the detector's masks in masks/ and run with\n"
        "--centroids-only.");
    const fvp::SegmentationOptions defaults;
    args.positionals("CAPTURE", 1, -1, "capture folders")
        .option("hsv-threshold", fvp::cli::defaultText(defaults.hsv_threshold),
                "max HSV distance to a palette colour")
        .option("value-weight", fvp::cli::defaultText(defaults.value_weight),
                "weight of brightness in the HSV distance")
        .option("eps", fvp::cli::defaultText(defaults.dbscan_eps),
                "DBSCAN neighbourhood radius (metres)")
        .option("min-samples", fvp::cli::defaultText(defaults.dbscan_min_samples),
                "DBSCAN core point threshold")
        .option("min-pixels", fvp::cli::defaultText(defaults.min_mask_pixels),
                "smallest mask kept (pixels)")
        .flag("centroids", "also write centroids.csv")
        .flag("centroids-only", "only write centroids.csv, from the existing masks/");
    fvp::cli::declareCentroidOptions(args);
    args.parse(argc, argv);
    Settings settings;
    settings.segmentation.hsv_threshold = args.number("hsv-threshold", fvp::Range::positive(10));
    settings.segmentation.value_weight = args.number("value-weight", fvp::Range::nonNegative(100));
    settings.segmentation.dbscan_eps = args.number("eps", fvp::Range::positive(10));
    settings.segmentation.dbscan_min_samples =
        static_cast<int>(args.integer("min-samples", 1, 1000000));
    settings.segmentation.min_mask_pixels =
        static_cast<int>(args.integer("min-pixels", 0, 100000000));
    settings.segment = !args.has("centroids-only");
    settings.centroids = args.has("centroids") || args.has("centroids-only");
    fvp::cli::readCentroidOptions(args, settings.centroid_options);
    return fvp::cli::forEachFolder("fvp-segment", args.positional(),
                                   [&](const auto& root) { process(root, settings); });
  });
}
