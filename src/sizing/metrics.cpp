#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/hungarian.hpp>
#include <fvp/sizing/metrics.hpp>
#include <limits>

namespace fvp {

Evaluation evaluateSizes(const std::vector<SizeRow>& sizes, const GroundTruth& truth,
                         const MatchOptions& options) {
  options.validate();
  const std::vector<FruitletTruth>& fruitlets = truth.fruitlets;
  Evaluation evaluation;
  evaluation.ground_truth = static_cast<int>(fruitlets.size());
  evaluation.sized = static_cast<int>(sizes.size());
  for (const SizeRow& s : sizes) evaluation.sized_partial += s.partial;
  if (sizes.empty() || fruitlets.empty()) return evaluation;

  // A pair beyond the gate costs more than any set of pairs within it, so
  // the minimum-cost assignment first maximises the number of gated pairs,
  // then minimises their total distance.
  const double forbidden =
      2.0 * options.gate * static_cast<double>(std::min(sizes.size(), fruitlets.size()) + 1);
  Eigen::MatrixXd cost(sizes.size(), fruitlets.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
    for (std::size_t j = 0; j < fruitlets.size(); ++j) {
      const double d = (sizes[i].position - fruitlets[j].center).norm();
      cost(i, j) = d <= options.gate ? d : forbidden;
    }
  const std::vector<int> assigned = minimumCostAssignment(cost);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const int j = assigned[i];
    if (j < 0 || cost(i, j) >= forbidden) continue;
    evaluation.matches.push_back({sizes[i].fruitlet, fruitlets[j].id, sizes[i].size_mm,
                                  fruitlets[j].diameter_mm, cost(i, j), sizes[i].partial,
                                  sizes[i].se_mm});
  }
  return evaluation;
}

LineFit fitSizeLine(const std::vector<SizeMatch>& matches) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(matches.size());
  LineFit fit{nan, nan, nan};
  if (matches.size() < 2) return fit;
  double mean_x = 0, mean_y = 0;
  for (const SizeMatch& m : matches) {
    mean_x += m.true_mm;
    mean_y += m.predicted_mm;
  }
  mean_x /= n;
  mean_y /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (const SizeMatch& m : matches) {
    sxx += (m.true_mm - mean_x) * (m.true_mm - mean_x);
    sxy += (m.true_mm - mean_x) * (m.predicted_mm - mean_y);
    syy += (m.predicted_mm - mean_y) * (m.predicted_mm - mean_y);
  }
  if (!(sxx > 0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  // R^2 = 1 - SS_res / SS_tot of the fitted line (= the squared correlation);
  // undefined when every prediction is equal (SS_tot = 0).
  const double ss_res = std::max(0.0, syy - fit.slope * sxy);
  fit.r2 = syy > 0 ? 1.0 - ss_res / syy : nan;
  return fit;
}

Metrics metricsOf(const Evaluation& evaluation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Metrics metrics;
  metrics.gt = evaluation.ground_truth;
  metrics.matched = static_cast<int>(evaluation.matches.size());
  metrics.spurious = evaluation.sized - metrics.matched;
  metrics.mp = metrics.gt > 0 ? 100.0 * metrics.matched / metrics.gt : nan;
  if (evaluation.matches.empty()) {
    metrics.mae_mm = metrics.mape = nan;
  } else {
    double abs_sum = 0, percent_sum = 0;
    for (const SizeMatch& m : evaluation.matches) {
      const double error = std::abs(m.predicted_mm - m.true_mm);
      abs_sum += error;
      percent_sum += 100.0 * error / m.true_mm;
    }
    metrics.mae_mm = abs_sum / metrics.matched;
    metrics.mape = percent_sum / metrics.matched;
  }
  metrics.r2 = fitSizeLine(evaluation.matches).r2;
  return metrics;
}

Evaluation poolEvaluations(const std::vector<Evaluation>& evaluations) {
  Evaluation pooled;
  for (const Evaluation& e : evaluations) {
    pooled.matches.insert(pooled.matches.end(), e.matches.begin(), e.matches.end());
    pooled.ground_truth += e.ground_truth;
    pooled.sized += e.sized;
    pooled.sized_partial += e.sized_partial;
  }
  return pooled;
}

Evaluation wholeViewsOnly(const Evaluation& evaluation) {
  Evaluation whole = evaluation;
  whole.matches.clear();
  for (const SizeMatch& m : evaluation.matches)
    if (!m.partial) whole.matches.push_back(m);
  whole.sized -= evaluation.sized_partial;
  whole.sized_partial = 0;
  return whole;
}

double Coverage::share() const {
  return with_se > 0 ? static_cast<double>(within) / with_se
                     : std::numeric_limits<double>::quiet_NaN();
}

Coverage coverageOf(const Evaluation& evaluation, double k) {
  Coverage coverage;
  for (const SizeMatch& m : evaluation.matches) {
    if (!std::isfinite(m.se_mm)) continue;
    ++coverage.with_se;
    coverage.within += std::abs(m.predicted_mm - m.true_mm) <= k * m.se_mm;
  }
  return coverage;
}

}  // namespace fvp
