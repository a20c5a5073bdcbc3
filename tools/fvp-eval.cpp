// fvp-eval: sizing metrics of capture folders against ground truth
// (metrics.json, sizes.svg), and their pooled metrics.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fvp/core/atomic_write.hpp>
#include <fvp/sizing/pipeline.hpp>
#include <fvp/sizing/size_plot.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace {

// One line per true fruitlet: its caliper size, the size it was given and how
// far the sized position is from its centre.
void printMatches(const fvp::GroundTruth& truth, const fvp::Evaluation& evaluation) {
  std::printf("  %8s %8s %9s %8s %10s\n", "fruitlet", "true mm", "sized mm", "error", "centre mm");
  for (const fvp::FruitletTruth& t : truth.fruitlets) {
    const auto match = std::find_if(evaluation.matches.begin(), evaluation.matches.end(),
                                    [&](const fvp::SizeMatch& m) { return m.truth_id == t.id; });
    if (match == evaluation.matches.end())
      std::printf("  %8d %8.2f %9s\n", t.id, t.diameter_mm, "missed");
    else
      std::printf("  %8d %8.2f %9.2f %+8.2f %10.2f\n", t.id, t.diameter_mm, match->predicted_mm,
                  match->predicted_mm - t.diameter_mm, 1e3 * match->distance);
  }
}

// How well the matched fruitlets are located: median and largest distance
// from a sized position to its true centre.
std::string describeCentres(const fvp::Evaluation& evaluation) {
  std::vector<double> mm;
  for (const fvp::SizeMatch& m : evaluation.matches) mm.push_back(1e3 * m.distance);
  if (mm.empty()) return "no matches";
  std::sort(mm.begin(), mm.end());
  char text[96];
  std::snprintf(text, sizeof text, "matched centres %.2f mm from the truth (median), %.2f mm worst",
                mm[mm.size() / 2], mm.back());
  return text;
}

// The metrics without the partial sizes, and how often the truth lies within
// two standard errors of the size.
std::string describePartialAndErrors(const fvp::Evaluation& evaluation) {
  const fvp::Metrics whole = fvp::metricsOf(fvp::wholeViewsOnly(evaluation));
  const fvp::Coverage coverage = fvp::coverageOf(evaluation, 2);
  const auto percent = [](double value, int decimals = 1) {
    if (!std::isfinite(value)) return std::string("n/a");
    char text[32];
    std::snprintf(text, sizeof text, "%.*f%%", decimals, value);
    return std::string(text);
  };
  return "without the " + std::to_string(evaluation.sized_partial) + " partial sizes: MP " +
         percent(whole.mp) + "  MAPE " + percent(whole.mape, 2) +
         "\n  truth within +-2 SE: " + std::to_string(coverage.within) + " of " +
         std::to_string(coverage.with_se) + " sizes with a standard error (" +
         percent(100 * coverage.share()) + ")";
}

}  // namespace

int main(int argc, char** argv) {
  return fvp::cli::run("fvp-eval", [&] {
    fvp::cli::Args args(
        "fvp-eval", "CAPTURE... [options]",
        "Matches each capture's sized fruitlets (sizes.csv) one-to-one to the true\n"
        "ones (minimum total centre distance, pairs within the gate) and writes\n"
        "metrics.json (MP, MAE, MAPE, R2) and sizes.svg (predicted vs true). It\n"
        "also prints MP and MAPE without the partial sizes (fruitlets never seen\n"
        "whole) and how often the truth lies within +-2 standard errors. With\n"
        "several captures it also prints the metrics of all matches pooled, as\n"
        "Table I pools its trials.");
    const fvp::MatchOptions defaults;
    args.positionals("CAPTURE...", 1, -1, "capture folders with sizes.csv")
        .option("truth", "", "ground_truth.yaml for every capture (default: each capture's own)")
        .option("out", "", "read/write the tables here (several captures: OUT/<capture name>/)")
        .option("gate", fvp::cli::defaultText(defaults.gate),
                "largest centre distance of a match, metres")
        .option("pooled", "", "also write the pooled metrics.json and sizes.svg into this folder")
        .flag("list", "also print each true fruitlet with its sized match");
    args.parse(argc, argv);
    fvp::MatchOptions match;
    match.gate = args.number("gate", fvp::Range::positive(1));
    const std::optional<std::filesystem::path> out =
        args.has("out") ? std::optional<std::filesystem::path>(args.get("out")) : std::nullopt;
    const std::optional<fvp::GroundTruth> shared_truth =
        args.has("truth") ? std::optional<fvp::GroundTruth>(fvp::readGroundTruth(args.get("truth")))
                          : std::nullopt;
    const auto& folders = args.positional();
    std::vector<fvp::Evaluation> evaluations;
    const int status =
        fvp::cli::forEachFolder("fvp-eval", folders, [&](const std::filesystem::path& folder) {
          const fvp::SizingWorkspace ws(folder,
                                        fvp::outputFolderFor(folder, out, folders.size() > 1));
          const fvp::GroundTruth truth = shared_truth ? *shared_truth : ws.capture().groundTruth();
          evaluations.push_back(fvp::writeEvaluationStep(ws, truth, match));
          std::cout << folder.string() << ": "
                    << fvp::describeMetrics(fvp::metricsOf(evaluations.back())) << "\n  "
                    << describePartialAndErrors(evaluations.back()) << "\n";
          if (args.has("list")) {
            printMatches(truth, evaluations.back());
            std::cout << "  " << describeCentres(evaluations.back()) << "\n";
          }
        });
    if (folders.size() > 1 || args.has("pooled")) {
      const fvp::Evaluation pooled = fvp::poolEvaluations(evaluations);
      std::cout << "pooled over " << evaluations.size()
                << " captures: " << fvp::describeMetrics(fvp::metricsOf(pooled)) << "\n  "
                << describePartialAndErrors(pooled) << "\n  " << describeCentres(pooled) << "\n";
      if (args.has("pooled")) {
        const std::filesystem::path dir = args.get("pooled");
        fvp::writeMetrics(dir / "metrics.json", fvp::metricsOf(pooled));
        fvp::writeTextAtomic(
            dir / "sizes.svg",
            fvp::sizePlotSvg(pooled.matches,
                             "pooled over " + std::to_string(evaluations.size()) + " captures"));
      }
    }
    return status;
  });
}
