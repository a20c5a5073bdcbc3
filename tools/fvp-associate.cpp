// fvp-associate: HCS association of detections across the frames of capture
// folders (associations.csv).

#include <fvp/sizing/pipeline.hpp>
#include <iostream>
#include <set>

#include "centroid_options.hpp"
#include "cli.hpp"

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-associate", [&] {
    fvp::cli::Args args("fvp-associate", "CAPTURE... [options]",
                        "Associates detections across frames: registered centroids of different\n"
                        "frames closer than tau are joined by an edge, and each highly connected\n"
                        "subgraph (minimum cut > n/2, Stoer-Wagner) seen in at least three frames\n"
                        "is one fruitlet (associations.csv). Runs the centroid and registration\n"
                        "steps first when their tables are missing.");
    const fvp::SizingOptions defaults;
    args.positionals("CAPTURE...", 1, -1, "capture folders")
        .option("out", "", "read/write the tables here (several captures: OUT/<capture name>/)")
        .option("tau", fvp::cli::defaultText(defaults.association.tau),
                "edge distance threshold, metres")
        .option("min-views", fvp::cli::defaultText(defaults.association.min_cluster),
                "smallest cluster kept (nodes, at most one per frame)");
    fvp::cli::declareCentroidOptions(args);
    args.parse(argc, argv);
    fvp::SizingOptions options;
    fvp::cli::readCentroidOptions(args, options.centroids);
    options.association.tau = args.number("tau", fvp::Range::positive(1));
    options.association.min_cluster = static_cast<int>(args.integer("min-views", 1, 100000));
    const std::optional<std::filesystem::path> out =
        args.has("out") ? std::optional<std::filesystem::path>(args.get("out")) : std::nullopt;
    const auto& folders = args.positional();
    return fvp::cli::forEachFolder(
        "fvp-associate", folders, [&](const std::filesystem::path& folder) {
          const fvp::SizingWorkspace ws(folder,
                                        fvp::outputFolderFor(folder, out, folders.size() > 1));
          const std::vector<fvp::AssociationRow> rows = fvp::writeAssociationStep(ws, options);
          std::set<int> fruitlets;
          int dropped = 0;
          for (const auto& row : rows)
            row.fruitlet >= 0 ? void(fruitlets.insert(row.fruitlet)) : void(++dropped);
          std::cout << folder.string() << ": " << fruitlets.size() << " fruitlets from "
                    << rows.size() << " detections (" << dropped << " dropped)\n";
        });
  });
}
