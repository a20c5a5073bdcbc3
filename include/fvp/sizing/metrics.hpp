#pragma once
// Sizing metrics against ground truth (docs/design.md#metrics): sized
// fruitlets are matched one-to-one to true ones by a minimum-total-distance
// assignment restricted to pairs closer than a gate; MP is the % of true
// fruitlets matched, MAE and MAPE the mean absolute and absolute-percentage
// errors over the matches, R^2 that of the least-squares line of predicted on
// true size.

#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/tables.hpp>
#include <vector>

namespace fvp {

struct MatchOptions {
  double gate = 0.01;  // largest centre distance of a match, metres
};

struct SizeMatch {
  int fruitlet = 0;  // sizes.csv fruitlet
  int truth_id = 0;  // ground-truth id
  double predicted_mm = 0;
  double true_mm = 0;
  double distance = 0;  // metres
};

/// The matches of one capture, with the counts needed to pool captures.
struct Evaluation {
  std::vector<SizeMatch> matches;
  int ground_truth = 0;  // true fruitlets
  int sized = 0;         // sized fruitlets
};

/// Matches `sizes` to `truth`: the largest number of pairs within the gate,
/// and among those the smallest total distance.
Evaluation evaluateSizes(const std::vector<SizeRow>& sizes, const GroundTruth& truth,
                         const MatchOptions& options = {});

/// Metrics of one evaluation. Undefined metrics are NaN (metrics.json: null):
/// MP with no ground truth, MAE/MAPE with no match, R^2 with fewer than two
/// matches or no spread in the true sizes.
Metrics metricsOf(const Evaluation& evaluation);

/// The evaluations pooled as one (Table I pools its trials this way): every
/// match of every capture, ground-truth and sized counts summed.
Evaluation poolEvaluations(const std::vector<Evaluation>& evaluations);
inline Metrics pooledMetrics(const std::vector<Evaluation>& evaluations) {
  return metricsOf(poolEvaluations(evaluations));
}

/// Least-squares line predicted = intercept + slope * true over the matches;
/// all NaN with fewer than two matches or no spread in the true sizes.
struct LineFit {
  double intercept = 0;
  double slope = 0;
  double r2 = 0;
};
LineFit fitSizeLine(const std::vector<SizeMatch>& matches);

}  // namespace fvp
