// fvp-sim-scene: generate a synthetic orchard scene file.
#include <fvp/core/error.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/sim/scene.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-sim-scene", [&] {
    fvp::cli::Args args(
        "fvp-sim-scene", "--topology T --foliage F --seed N -o SCENE.yaml [--truth FILE]",
        "Generates a procedural apple tree (branches, spurs with leaf rosettes, leafy\n"
        "shoots, 3-6-fruitlet clusters, an AprilTag tag36h11 beside the target cluster)\n"
        "and writes the scene YAML: everything needed to re-render it plus ground truth.\n"
        "World: metres, z up, trunk at the origin, row along x; the robot stands at y < 0\n"
        "and looks along +y. Same arguments, byte-identical file.");
    args.option("topology", "spindle", "spindle, central-leader or bi-axis")
        .option("foliage", "medium", "low, medium or high")
        .option("seed", "0", "random seed (unsigned integer)")
        .option("out", "", "scene file to write (also -o)")
        .option("truth", "", "also write the target cluster's ground_truth.yaml here");
    args.parse(argc, argv);
    if (!args.has("out") || args.get("out").empty()) throw fvp::cli::UsageError("-o is required");
    fvp::sim::Topology topology;
    fvp::sim::Foliage foliage;
    try {
      topology = fvp::sim::parseTopology(args.get("topology"));
      foliage = fvp::sim::parseFoliage(args.get("foliage"));
    } catch (const fvp::Error& e) {
      throw fvp::cli::UsageError(e.what());
    }
    const long seed = args.seed("seed");
    if (seed < 0) throw fvp::cli::UsageError("--seed must not be negative");
    const fvp::sim::Scene scene =
        fvp::sim::generateScene(topology, foliage, static_cast<std::uint64_t>(seed));
    fvp::sim::writeScene(args.get("out"), scene);
    if (args.has("truth") && !args.get("truth").empty())
      fvp::writeGroundTruth(args.get("truth"), fvp::sim::groundTruth(scene));
    std::cerr << "fvp-sim-scene: " << args.get("out") << ": " << scene.clusters.size()
              << " clusters, " << scene.fruitlets.size() << " fruitlets, " << scene.leaves.size()
              << " leaves, " << scene.segments.size() << " segments\n";
    return 0;
  });
}
