#pragma once
// Sizing metrics against ground truth (docs/design.md#metrics): sized
// fruitlets are matched one-to-one to true ones by a minimum-total-distance
// assignment restricted to pairs closer than a gate; MP is the % of true
// fruitlets matched, MAE and MAPE the mean absolute and absolute-percentage
// errors over the matches, R^2 that of the least-squares line of predicted on
// true size.

#include <fvp/core/option_check.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/tables.hpp>
#include <limits>
#include <vector>

namespace fvp {

struct MatchOptions {
  double gate = 0.01;  // largest centre distance of a match, metres

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void MatchOptions::validate() const {
  requireOption("MatchOptions", "gate", gate, Range::positive(1));
}

struct SizeMatch {
  int fruitlet = 0;  // sizes.csv fruitlet
  int truth_id = 0;  // ground-truth id
  double predicted_mm = 0;
  double true_mm = 0;
  double distance = 0;   // metres
  bool partial = false;  // sized from partial views
  double se_mm = std::numeric_limits<double>::quiet_NaN();
};

/// The matches of one capture, with the counts needed to pool captures.
struct Evaluation {
  std::vector<SizeMatch> matches;
  int ground_truth = 0;   // true fruitlets
  int sized = 0;          // sized fruitlets
  int sized_partial = 0;  // of which sized from partial views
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

/// The evaluation without the partial sizes: as if fruitlets never seen
/// whole had not been sized (the paper's sizing).
Evaluation wholeViewsOnly(const Evaluation& evaluation);

/// How often the truth lies within +-k standard errors of the size, over the
/// matches with a finite standard error.
struct Coverage {
  int with_se = 0;       // matches with a finite se_mm
  int within = 0;        // of which |predicted - true| <= k se_mm
  double share() const;  // within / with_se, NaN when none has one
};
Coverage coverageOf(const Evaluation& evaluation, double k = 2);

/// Least-squares line predicted = intercept + slope * true over the matches;
/// all NaN with fewer than two matches or no spread in the true sizes.
struct LineFit {
  double intercept = 0;
  double slope = 0;
  double r2 = 0;
};
LineFit fitSizeLine(const std::vector<SizeMatch>& matches);

}  // namespace fvp
