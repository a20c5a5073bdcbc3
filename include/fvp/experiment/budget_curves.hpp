#pragma once
// Results against the time budget, as NBV papers plot them: for each planner
// variant and budget, the metrics pooled over the trials (as in Table I) and
// each one's standard deviation over the trials (per-trial metrics, trials
// where a metric is undefined left out). curves.csv holds them, and
// curves-<metric>.svg draws one line per variant, with a +-1 std band while
// at most three variants share the plot and a dot per budget past that.

#include <filesystem>
#include <fvp/experiment/results_table.hpp>
#include <string>
#include <vector>

namespace fvp::experiment {

struct TrialResult;

/// A sample mean and standard deviation (n - 1; 0 for a single value, NaN
/// for none). Non-finite values are left out.
struct Spread {
  double mean = 0, std = 0;
  int n = 0;
};
Spread spreadOf(const std::vector<double>& values);

struct CurvePoint {
  MethodColumn column;  // pooled metrics and MNI at this budget
  double budget_s = 0;
  Spread mp, mae_mm, mape, r2, mni;  // over the trials
};

/// One point per method and budget (methods outer, budgets ascending) from
/// `results`, each TrialResult scored at its budget_s.
std::vector<CurvePoint> budgetCurves(const std::vector<TrialResult>& results,
                                     const std::vector<std::string>& methods,
                                     const std::vector<double>& budgets);

/// curves.csv: method, budget_s, trials, then mp, mp_std, mae_mm, mae_mm_std,
/// mape, mape_std, r2, r2_std, mni, mni_std.
void writeCurvesCsv(const std::filesystem::path& file, const std::vector<CurvePoint>& points);

/// The SVG of one metric ("mp" or "mape") against the budget: the pooled
/// value per variant, with a band of +-1 std over trials.
std::string curvesSvg(const std::vector<CurvePoint>& points, const std::string& metric);

}  // namespace fvp::experiment
