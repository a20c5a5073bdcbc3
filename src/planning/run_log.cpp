#include <algorithm>
#include <fvp/io/csv.hpp>
#include <fvp/planning/run_log.hpp>

namespace fvp {

const std::vector<std::string>& runCsvHeader() {
  static const std::vector<std::string> header = {"step",
                                                  "frame",
                                                  "sampling_s",
                                                  "gain_s",
                                                  "motion_s",
                                                  "map_update_s",
                                                  "trajectory_s",
                                                  "capture_s",
                                                  "charged_s",
                                                  "budget_used_s",
                                                  "x",
                                                  "y",
                                                  "z",
                                                  "qw",
                                                  "qx",
                                                  "qy",
                                                  "qz",
                                                  "ig",
                                                  "utility",
                                                  "candidates",
                                                  "sampled",
                                                  "targets",
                                                  "rounds",
                                                  "attempts",
                                                  "fallback",
                                                  "unknown_m3",
                                                  "render_wall_s",
                                                  "perception_wall_s",
                                                  "write_wall_s",
                                                  "whole_gain"};
  return header;
}

namespace {
// Added after run.csv was first written: read as nan from older files.
const char* const kWholeGain = "whole_gain";

std::vector<std::string> requiredColumns() {
  std::vector<std::string> required = runCsvHeader();
  required.erase(std::find(required.begin(), required.end(), kWholeGain));
  return required;
}
}  // namespace

void writeRunCsv(const std::filesystem::path& file, const std::vector<StepRecord>& steps) {
  CsvTable table(runCsvHeader());
  for (const StepRecord& s : steps) {
    const Eigen::Vector3d t = s.pose.translation();
    const Eigen::Quaterniond q(s.pose.linear());
    auto n = [](double v) { return formatNumber(v); };
    auto z = [](std::size_t v) { return std::to_string(v); };
    table.addRow({std::to_string(s.step),
                  std::to_string(s.frame),
                  n(s.sampling_s),
                  n(s.gain_s),
                  n(s.motion_s),
                  n(s.map_update_s),
                  n(s.trajectory_s),
                  n(s.capture_s),
                  n(s.chargedSeconds()),
                  n(s.budget_used_s),
                  n(t.x()),
                  n(t.y()),
                  n(t.z()),
                  n(q.w()),
                  n(q.x()),
                  n(q.y()),
                  n(q.z()),
                  n(s.ig),
                  n(s.utility),
                  z(s.candidates),
                  z(s.sampled),
                  z(s.targets),
                  std::to_string(s.rounds),
                  std::to_string(s.attempts),
                  s.fallback ? "1" : "0",
                  n(s.unknown_m3),
                  n(s.render_wall_s),
                  n(s.perception_wall_s),
                  n(s.write_wall_s),
                  n(s.whole_gain)});
  }
  table.write(file);
}

std::vector<StepRecord> readRunCsv(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::read(file, requiredColumns());
  const bool has_whole_gain = table.has(kWholeGain);
  std::vector<StepRecord> steps;
  for (std::size_t r = 0; r < table.size(); ++r) {
    StepRecord s;
    s.step = table.integer(r, "step");
    s.frame = table.integer(r, "frame");
    s.sampling_s = table.number(r, "sampling_s");
    s.gain_s = table.number(r, "gain_s");
    s.motion_s = table.number(r, "motion_s");
    s.map_update_s = table.number(r, "map_update_s");
    s.trajectory_s = table.number(r, "trajectory_s");
    s.capture_s = table.number(r, "capture_s");
    s.budget_used_s = table.number(r, "budget_used_s");
    const Eigen::Vector3d t(table.number(r, "x"), table.number(r, "y"), table.number(r, "z"));
    const Eigen::Quaterniond q(table.number(r, "qw"), table.number(r, "qx"), table.number(r, "qy"),
                               table.number(r, "qz"));
    s.pose = makePose(t, q, file.string());
    // nan: does not apply (a view chosen without a gain, no map yet).
    s.ig = table.numberOrNan(r, "ig");
    s.utility = table.numberOrNan(r, "utility");
    s.candidates = static_cast<std::size_t>(table.integer(r, "candidates"));
    s.sampled = static_cast<std::size_t>(table.integer(r, "sampled"));
    s.targets = static_cast<std::size_t>(table.integer(r, "targets"));
    s.rounds = table.integer(r, "rounds");
    s.attempts = table.integer(r, "attempts");
    s.fallback = table.integer(r, "fallback") != 0;
    s.unknown_m3 = table.numberOrNan(r, "unknown_m3");
    s.render_wall_s = table.number(r, "render_wall_s");
    s.perception_wall_s = table.number(r, "perception_wall_s");
    s.write_wall_s = table.number(r, "write_wall_s");
    if (has_whole_gain) s.whole_gain = table.numberOrNan(r, kWholeGain);
    steps.push_back(s);
  }
  return steps;
}

}  // namespace fvp
