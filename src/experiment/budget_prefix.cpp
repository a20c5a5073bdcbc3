#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/experiment/budget_prefix.hpp>
#include <fvp/io/csv.hpp>

namespace fvp::experiment {
namespace fs = std::filesystem;

namespace {

// Budgets are sums of charged seconds; a prefix at exactly the budget used
// must not lose its last frame to rounding.
constexpr double kBudgetTolerance = 1e-9;

void linkOrCopy(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  std::error_code linked;
  fs::create_hard_link(from, to, linked);
  if (linked) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

std::vector<FrameId> framesWithinBudget(const std::vector<StepRecord>& steps, double budget_s) {
  std::vector<FrameId> frames;
  for (const StepRecord& step : steps)
    if (step.frame >= 0 && step.budget_used_s <= budget_s + kBudgetTolerance)
      frames.push_back(step.frame);
  return frames;
}

fs::path prefixFolder(const fs::path& trial, double budget_s) {
  return trial / ("budget-" + formatNumber(budget_s));
}

fs::path writeBudgetPrefix(const fs::path& trial, double budget_s) {
  const CaptureFolder capture = CaptureFolder::open(trial);
  const std::vector<FrameId> frames =
      framesWithinBudget(readRunCsv(capture.file("run.csv")), budget_s);
  const fs::path prefix = prefixFolder(trial, budget_s);
  fs::remove_all(prefix);
  fs::create_directories(prefix);
  for (const char* file :
       {"camera_info/left.yaml", "camera_info/right.yaml", "attention.yaml", "ground_truth.yaml"})
    if (fs::exists(trial / file)) linkOrCopy(trial / file, prefix / file);
  for (const FrameId id : frames)
    for (const Stream stream : kAllStreams)
      if (capture.has(stream, id))
        linkOrCopy(capture.path(stream, id),
                   prefix / fs::relative(capture.path(stream, id), trial));
  YAML::Node node;
  node["budget_s"] = budget_s;
  node["views"] = static_cast<int>(frames.size());
  writeYamlFile(prefix / "prefix.yaml", node);
  return prefix;
}

int prefixViews(const fs::path& prefix) {
  return required<int>(loadYamlFile(prefix / "prefix.yaml"), "views", prefix / "prefix.yaml");
}

}  // namespace fvp::experiment
