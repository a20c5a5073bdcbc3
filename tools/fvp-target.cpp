// fvp-target: the target cluster and its Attention Region from one frame
// (AprilTag + density map of fruitlet centroids), written to attention.yaml.
#include <fvp/core/error.hpp>
#include <fvp/io/attention_io.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/perception/target_cluster.hpp>
#include <iostream>

#include "cli.hpp"

namespace {

fvp::TargetOptions targetOptions(const fvp::cli::Args& args) {
  fvp::TargetOptions o;
  o.tag.family = args.get("tag-family");
  o.tag.size_m = args.number("tag-size", fvp::Range::positive(10));
  o.tag_id = static_cast<int>(args.integer("tag-id", -1, 100000));
  o.density.resolution = args.number("resolution", fvp::Range::closed(1e-4, 1));
  o.density.sigma = args.number("sigma", fvp::Range::positive(10));
  o.sphere.default_radius = args.number("radius", fvp::Range::positive(fvp::kMaxAttentionRadius));
  o.sphere.min_radius = args.number("min-radius", fvp::Range::positive(fvp::kMaxAttentionRadius));
  o.sphere.margin = args.number("margin", fvp::Range::nonNegative(10));
  o.max_tag_distance = args.number("max-tag-distance", fvp::Range::positive(100));
  return o;
}

void requireFrame(const fvp::CaptureFolder& capture, fvp::Stream stream, fvp::FrameId id,
                  const std::string& hint) {
  if (!capture.has(stream, id)) throw fvp::Error(capture.path(stream, id), "no such file" + hint);
}

void process(const std::filesystem::path& root, fvp::FrameId id, const fvp::TargetOptions& options,
             const std::string& preview) {
  const fvp::CaptureFolder capture = fvp::CaptureFolder::open(root);
  requireFrame(capture, fvp::Stream::LeftImage, id, "");
  requireFrame(capture, fvp::Stream::Pose, id, "");
  requireFrame(capture, fvp::Stream::Disparity, id, " (run fvp-disparity first)");
  requireFrame(capture, fvp::Stream::Mask, id, " (run fvp-segment first)");
  const cv::Mat left = capture.leftImage(id), mask = capture.mask(id);
  const fvp::Pose pose = capture.pose(id);
  fvp::TargetResult result;
  try {
    result = fvp::findTarget(left, capture.disparity(id), mask, pose, capture.camera(), options);
  } catch (const fvp::Error& e) {
    throw fvp::Error(capture.path(fvp::Stream::LeftImage, id), e.problem());
  }
  if (!preview.empty())
    fvp::writeImage(preview, fvp::drawTargetPreview(left, mask, pose, capture.camera(), result));
  capture.writeAttention(result.region);
  int members = 0;
  for (int cluster : result.clusters.assignment) members += cluster == result.target;
  const auto& c = result.region.center;
  std::cerr << root.string() << ": tag " << result.tag.id << ", " << result.fruitlets.size()
            << " fruitlets in " << result.clusters.centres.size() << " clusters; target has "
            << members << "; sphere at (" << c.x() << ", " << c.y() << ", " << c.z() << ") radius "
            << result.region.radius << " m\n";
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-target", [&] {
    fvp::cli::Args args(
        "fvp-target", "CAPTURE... [options]",
        "Finds the AprilTag and the fruitlets (masks/ + disparities/) of one frame, clusters the\n"
        "fruitlet centroids by the local maxima of their Gaussian-smoothed density, takes the\n"
        "cluster whose centre is nearest the tag, and writes the sphere around its fruitlets as\n"
        "attention.yaml (centre = mean of the cluster's centroids; radius = --radius, grown to\n"
        "reach every cluster fruitlet plus --margin, else shrunk to keep other fruitlets --margin\n"
        "outside, never below --min-radius). No tag, or no cluster near it: exit 1, nothing\n"
        "written.");
    const fvp::TargetOptions defaults;
    args.positionals("CAPTURE", 1, -1, "capture folders")
        .option("frame", "0", "frame id to use")
        .option("tag-family", "tag36h11", "AprilTag family")
        .option("tag-size", fvp::cli::defaultText(defaults.tag.size_m),
                "tag edge length (black border, metres)")
        .option("tag-id", fvp::cli::defaultText(defaults.tag_id),
                "tag id to use (-1 = the strongest detection)")
        .option("resolution", fvp::cli::defaultText(defaults.density.resolution),
                "density grid cell (metres)")
        .option("sigma", fvp::cli::defaultText(defaults.density.sigma),
                "density Gaussian standard deviation (metres)")
        .option("radius", fvp::cli::defaultText(defaults.sphere.default_radius),
                "default Attention Region radius (metres)")
        .option("min-radius", fvp::cli::defaultText(defaults.sphere.min_radius),
                "smallest Attention Region radius (metres)")
        .option("margin", fvp::cli::defaultText(defaults.sphere.margin),
                "clearance between sphere and fruitlet centres (metres)")
        .option("max-tag-distance", fvp::cli::defaultText(defaults.max_tag_distance),
                "farthest a cluster centre may be from the tag (m)")
        .option("preview", "", "write a preview PNG to this file");
    args.parse(argc, argv);
    const fvp::TargetOptions options = targetOptions(args);
    const auto frame = static_cast<fvp::FrameId>(args.integer("frame", 0, 999999));
    const std::string preview = args.has("preview") ? args.get("preview") : "";
    if (!preview.empty() && args.positional().size() > 1)
      throw fvp::cli::UsageError("--preview takes one capture folder");
    return fvp::cli::forEachFolder("fvp-target", args.positional(), [&](const auto& root) {
      process(root, frame, options, preview);
    });
  });
}
