#include <algorithm>
#include <cstdio>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/experiment/trial_plan.hpp>

namespace fvp::experiment {

const std::vector<std::string>& tableMethods() {
  static const std::vector<std::string> methods = {"fvp",    "nag-fvp", "sm-fvp-lr", "sm-fvp-hr",
                                                   "rvp-lr", "rvp-hr",  "rs",        "eds"};
  return methods;
}

std::vector<double> scoredBudgets(const ExperimentOptions& options) {
  std::vector<double> budgets = options.budgets;
  budgets.push_back(options.budget_s);
  std::sort(budgets.begin(), budgets.end());
  budgets.erase(std::unique(budgets.begin(), budgets.end()), budgets.end());
  return budgets;
}

double runBudget(const ExperimentOptions& options) { return scoredBudgets(options).back(); }

ExperimentOptions preset(const std::string& name) {
  ExperimentOptions options;
  if (name == "paper") return options;
  if (name == "quick") {
    options.trials = 1;
    return options;
  }
  throw Error("unknown preset '" + name + "' (use paper or quick)");
}

std::string Trial::sceneName() const {
  char index_text[16];
  std::snprintf(index_text, sizeof index_text, "%02d", index);
  return topology + "-" + index_text;
}

std::filesystem::path Trial::folder(const std::filesystem::path& results) const {
  return results / "trials" / method / sceneName();
}

namespace {

// A topology's place in the paper's list (spindle, central-leader, bi-axis),
// whatever subset a run asks for; unknown names come after them.
std::uint64_t topologyNumber(const std::string& topology) {
  static const std::vector<std::string> kPaper = ExperimentOptions{}.topologies;
  for (std::size_t i = 0; i < kPaper.size(); ++i)
    if (kPaper[i] == topology) return i;
  throw Error("unknown topology '" + topology + "' (use spindle, central-leader or bi-axis)");
}

}  // namespace

std::vector<Trial> planTrials(const ExperimentOptions& options) {
  static const char* const kFoliage[] = {"low", "medium", "high"};
  const Rng base(options.seed);
  std::vector<Trial> trials;
  for (int index = 0; index < options.trials; ++index) {
    for (const std::string& topology : options.topologies) {
      // A scene depends on its topology and index only, so adding trials,
      // methods or topologies never changes the scenes already run. Foliage
      // cycles with both, so that even one trial per topology sees all three.
      const std::uint64_t t = topologyNumber(topology);
      Rng scene_rng = base.fork(t * 1000 + static_cast<std::uint64_t>(index));
      const std::uint64_t seed = scene_rng.next() >> 1;
      const char* foliage = kFoliage[(static_cast<std::uint64_t>(index) + t) % 3];
      for (const std::string& method : options.methods)
        trials.push_back({method, topology, foliage, index, seed});
    }
  }
  return trials;
}

}  // namespace fvp::experiment
