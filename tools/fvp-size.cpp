// fvp-size: ellipse fitting and final fruitlet sizes of capture folders
// (ellipses.csv, sizes.csv), running the missing earlier sizing steps.

#include <fvp/sizing/pipeline.hpp>
#include <iostream>

#include "centroid_options.hpp"
#include "cli.hpp"
#include "registration_options.hpp"

namespace {

fvp::SizingOptions parseOptions(const fvp::cli::Args& args) {
  fvp::SizingOptions options;
  fvp::cli::readCentroidOptions(args, options.centroids);
  fvp::cli::readRegistrationOptions(args, options.registration);
  options.association.tau = args.number("tau", fvp::Range::positive(1));
  options.association.min_cluster = static_cast<int>(args.integer("min-views", 1, 100000));
  const std::string disparity = args.get("disparity");
  if (disparity == "median")
    options.ellipse.disparity = fvp::DisparityStatistic::Median;
  else if (disparity == "max")
    options.ellipse.disparity = fvp::DisparityStatistic::Maximum;
  else
    throw fvp::cli::UsageError("--disparity wants median or max, not '" + disparity + "'");
  const std::string aggregate = args.get("final");
  if (aggregate == "largest")
    options.final_size.aggregate = fvp::SizeAggregate::Largest;
  else if (aggregate == "median")
    options.final_size.aggregate = fvp::SizeAggregate::Median;
  else
    throw fvp::cli::UsageError("--final wants largest or median, not '" + aggregate + "'");
  options.ellipse.min_pixels = static_cast<int>(args.integer("min-pixels", 1, 100000000));
  options.ellipse.edge_px = args.number("edge-px", fvp::Range::closed(0, 100));
  options.final_size.min_fill = args.number("min-fill", fvp::Range::closed(0, 10));
  options.final_size.min_aspect = args.number("min-aspect", fvp::Range::closed(0, 1));
  options.final_size.outlier_mads = args.number("outlier-mads", fvp::Range::nonNegative(100));
  options.final_size.outlier_floor = args.number("outlier-floor", fvp::Range::closed(0, 1));
  options.final_size.partial_views = static_cast<int>(args.integer("partial-views", 0, 1000));
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-size", [&] {
    fvp::cli::Args args("fvp-size", "CAPTURE... [options]",
                        "Sizes the fruitlets of capture folders: an ellipse fitted to the convex\n"
                        "hull of each associated mask, size = baseline * minor axis / disparity\n"
                        "(ellipses.csv), and each fruitlet's size over its views (sizes.csv):\n"
                        "the largest of the whole views that agree with each other, else (partial\n"
                        "= 1) from fits to the outline that is not an occlusion edge, with a\n"
                        "standard error (se_mm; docs/sizing.md).\n"
                        "Runs the centroid, registration and association steps first when their\n"
                        "tables are missing (or always, with --redo). A folder without masks (a\n"
                        "finished fvp-experiment trial) is sized from its ellipses.csv.");
    const fvp::SizingOptions defaults;
    const fvp::EllipseOptions& ellipse = defaults.ellipse;
    const fvp::FinalSizeOptions& final_size = defaults.final_size;
    args.positionals("CAPTURE...", 1, -1, "capture folders")
        .option("out", "", "read/write the tables here (several captures: OUT/<capture name>/)")
        .option("disparity", "median", "disparity of a mask: median or max")
        .option("final", "largest", "size of a fruitlet over its views: largest or median")
        .option("min-pixels", fvp::cli::defaultText(ellipse.min_pixels),
                "smallest mask sized, pixels")
        .option("edge-px", fvp::cli::defaultText(ellipse.edge_px),
                "added to both ellipse axes: the pixel-centre hull's inward bias")
        .option("min-fill", fvp::cli::defaultText(final_size.min_fill),
                "views whose mask fills less of its ellipse do not set the size (0: off)")
        .option("min-aspect", fvp::cli::defaultText(final_size.min_aspect),
                "views whose ellipse is flatter (minor / major) do not set the size (0: off)")
        .option("outlier-mads", fvp::cli::defaultText(final_size.outlier_mads),
                "whole views this many scaled MADs from the median do not set the size (0: off)")
        .option("outlier-floor", fvp::cli::defaultText(final_size.outlier_floor),
                "whole views within this share of the median always agree")
        .option("partial-views", fvp::cli::defaultText(final_size.partial_views),
                "a fruitlet never seen whole: largest of its best partial fits (0: not sized)")
        .option("tau", fvp::cli::defaultText(defaults.association.tau),
                "association: edge distance threshold, metres")
        .option("min-views", fvp::cli::defaultText(defaults.association.min_cluster),
                "association: smallest cluster kept")
        .flag("redo", "recompute every earlier step even when its table exists");
    fvp::cli::declareRegistrationOptions(args, "registration: ");
    fvp::cli::declareCentroidOptions(args);
    args.parse(argc, argv);
    const fvp::SizingOptions options = parseOptions(args);
    const std::optional<std::filesystem::path> out =
        args.has("out") ? std::optional<std::filesystem::path>(args.get("out")) : std::nullopt;
    const auto& folders = args.positional();
    return fvp::cli::forEachFolder("fvp-size", folders, [&](const std::filesystem::path& folder) {
      const fvp::SizingWorkspace ws(folder, fvp::outputFolderFor(folder, out, folders.size() > 1));
      if (args.has("redo")) {
        fvp::writeCentroidsStep(ws, options);
        fvp::writeRegistrationStep(ws, options);
        fvp::writeAssociationStep(ws, options);
      }
      const std::vector<fvp::SizeRow> sizes = fvp::writeSizingStep(ws, options);
      std::cout << folder.string() << ": " << sizes.size() << " fruitlets sized";
      for (const auto& s : sizes) std::cout << (&s == &sizes.front() ? ": " : ", ") << s.size_mm;
      std::cout << (sizes.empty() ? "\n" : " mm\n");
    });
  });
}
