// fvp-register: robust global registration of the fruitlet centroids of
// capture folders (centroids.csv, then registration.csv).

#include <fvp/sizing/pipeline.hpp>
#include <iostream>

#include "centroid_options.hpp"
#include "cli.hpp"
#include "registration_options.hpp"

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-register", [&] {
    fvp::cli::Args args("fvp-register", "CAPTURE... [options]",
                        "Computes each detection's centroid (centroids.csv, when missing) and one\n"
                        "translation offset per frame in its camera frame that aligns all frames'\n"
                        "centroids (registration.csv): the all-pairs arctan-robust objective,\n"
                        "solved by Ceres's bounded trust-region method, then refined from that\n"
                        "solution at a narrower scale; the frame with most centroids held fixed,\n"
                        "then reported from the mean frame (zero centroid-weighted mean shift).");
    const fvp::SizingOptions defaults;
    args.positionals("CAPTURE...", 1, -1, "capture folders (poses, disparities, masks)")
        .option("out", "", "write the tables here (several captures: OUT/<capture name>/)")
        .option("max-iterations", fvp::cli::defaultText(defaults.registration.max_iterations),
                "trust-region iterations")
        .flag("redo", "recompute centroids.csv even when it exists");
    fvp::cli::declareRegistrationOptions(args);
    fvp::cli::declareCentroidOptions(args);
    args.parse(argc, argv);
    fvp::SizingOptions options;
    fvp::cli::readCentroidOptions(args, options.centroids);
    fvp::cli::readRegistrationOptions(args, options.registration);
    options.registration.max_iterations =
        static_cast<int>(args.integer("max-iterations", 1, 100000));
    const std::optional<std::filesystem::path> out =
        args.has("out") ? std::optional<std::filesystem::path>(args.get("out")) : std::nullopt;
    const auto& folders = args.positional();
    return fvp::cli::forEachFolder(
        "fvp-register", folders, [&](const std::filesystem::path& folder) {
          const fvp::SizingWorkspace ws(folder,
                                        fvp::outputFolderFor(folder, out, folders.size() > 1));
          const std::vector<fvp::CentroidRow> centroids = args.has("redo")
                                                              ? fvp::writeCentroidsStep(ws, options)
                                                              : fvp::ensureCentroids(ws, options);
          const fvp::RegistrationResult result = fvp::writeRegistrationStep(ws, options);
          std::cout << folder.string() << ": " << centroids.size() << " centroids in "
                    << result.offsets.size() << " frames, fixed frame " << result.fixed_frame;
          if (result.refine_scale > 0)
            std::cout << ", refined at " << result.refine_scale * 1e3 << " mm";
          std::cout << ", cost " << result.initial_cost << " -> " << result.final_cost << " ("
                    << result.iterations << " iterations"
                    << (result.converged ? "" : ", not converged") << ")\n";
        });
  });
}
