// fvp-sim-capture: render stereo frames of a scene at given camera poses into
// a capture folder.
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/io/pose_io.hpp>
#include <fvp/sim/capture.hpp>
#include <fvp/sim/sim_session.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-sim-capture", [&] {
    fvp::cli::Args args(
        "fvp-sim-capture",
        "--scene SCENE.yaml --poses POSES.yaml -o CAPTURE [--truth] [--no-wind] [--no-noise] "
        "[--seed N] [--preview]",
        "Renders the scene (Embree ray casting, one flash between the lenses) at each\n"
        "camera pose of the pose list into a capture folder: camera_info, images/left,\n"
        "images/right, poses, ground_truth.yaml. --truth adds exact per-frame truth:\n"
        "truth/depth/NNNNNN.tiff (z, metres), truth/disparity/NNNNNN.tiff (pixels),\n"
        "truth/instances/NNNNNN.png (16-bit, fruitlet id + 1, 0 = none) with the legend\n"
        "truth/instances.yaml, and truth/wind.yaml (per-frame cluster offsets).\n"
        "Wind (clusters displaced 3-5 mm, up to 1 cm) and image noise are on by default.");
    const fvp::sim::CaptureOptions defaults;
    args.option("scene", "", "scene file (fvp-sim-scene)")
        .option("poses", "", "pose list: poses: [{translation, quaternion}, ...] (left camera)")
        .option("out", "", "capture folder to write (also -o)")
        .flag("truth", "also write exact depth, disparity and instance images")
        .flag("no-wind", "clusters stay at rest")
        .flag("no-noise", "noise-free images")
        .option("seed", fvp::cli::defaultText(defaults.seed), "seed of wind and noise")
        .option("session-seed", "",
                "render as fvp-run --seed N renders its frames (instead of --seed)")
        .option("first-frame", fvp::cli::defaultText(defaults.first_frame),
                "id of the first frame; earlier frames in CAPTURE stay")
        .option("frontal", "",
                "instead of --poses: one view this far (m) in front of the target cluster")
        .option("robot-base", "",
                "also write here the robot base pose fvp-run uses for this scene (world <- "
                "slider base), e.g. for fvp-step --base")
        .flag("preview", "also write preview/NNNNNN.png: left image with fruitlet outlines")
        .flag("overwrite", "replace the frames of an existing capture folder")
        .option("scale", "1", "image scale relative to the 1440x1080 field camera")
        .option("threads", fvp::cli::defaultText(defaults.render.threads),
                "render threads (0 = all cores)");
    args.parse(argc, argv);
    for (const char* required : {"scene", "out"})
      if (!args.has(required) || args.get(required).empty())
        throw fvp::cli::UsageError(std::string("--") + required + " is required");
    if (args.has("poses") == args.has("frontal"))
      throw fvp::cli::UsageError("give --poses or --frontal");
    const long first_frame = args.integer("first-frame");
    if (first_frame < 0 || first_frame > 999999)
      throw fvp::cli::UsageError("--first-frame must be in 0..999999");
    const double scale = args.number("scale");
    if (!(scale > 0.05 && scale <= 4)) throw fvp::cli::UsageError("--scale must be in (0.05, 4]");
    const long seed = args.seed("seed");
    if (seed < 0) throw fvp::cli::UsageError("--seed must not be negative");

    const fvp::sim::Scene scene = fvp::sim::readScene(args.get("scene"));
    const std::vector<fvp::Pose> poses =
        args.has("poses")
            ? fvp::readPoseList(args.get("poses"))
            : std::vector<fvp::Pose>{fvp::sim::frontalView(scene, args.number("frontal"))};
    fvp::sim::CaptureOptions options;
    options.truth = args.has("truth");
    options.preview = args.has("preview");
    options.overwrite = args.has("overwrite");
    options.seed = args.has("session-seed")
                       ? fvp::sim::sessionCaptureSeed(std::stoull(args.get("session-seed")))
                       : static_cast<std::uint64_t>(seed);
    options.first_frame = static_cast<int>(first_frame);
    options.render.wind = !args.has("no-wind");
    options.render.noise = !args.has("no-noise");
    options.render.threads = static_cast<int>(args.integer("threads", 0, 1024));
    if (args.has("robot-base"))
      fvp::writePose(args.get("robot-base"),
                     fvp::sim::sessionRobotBase(scene, fvp::loadSessionRobot(fvp::SessionConfig{}),
                                                fvp::sim::SessionOptions{}.placement));
    fvp::sim::writeSimCapture(scene, fvp::StereoCamera::fieldDefault().scaled(scale), poses,
                              args.get("out"), options, [](int done, int total) {
                                std::cerr << "fvp-sim-capture: frame " << done << "/" << total
                                          << "\n";
                              });
    return 0;
  });
}
