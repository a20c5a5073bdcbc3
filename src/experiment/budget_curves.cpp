#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/xml_escape.hpp>
#include <fvp/experiment/budget_curves.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/io/csv.hpp>
#include <sstream>

namespace fvp::experiment {
namespace {

std::string number(double v) { return std::isfinite(v) ? formatNumber(v) : "nan"; }

CurvePoint pointOf(const std::string& method, double budget,
                   const std::vector<const TrialResult*>& trials) {
  CurvePoint point;
  point.budget_s = budget;
  std::vector<Evaluation> evaluations;
  std::vector<double> mp, mae, mape, r2, mni;
  for (const TrialResult* r : trials) {
    evaluations.push_back(r->evaluation);
    mp.push_back(r->metrics.mp);
    mae.push_back(r->metrics.mae_mm);
    mape.push_back(r->metrics.mape);
    r2.push_back(r->metrics.r2);
    mni.push_back(r->views);
  }
  point.column = {method, metricsOf(poolEvaluations(evaluations)), static_cast<int>(trials.size()),
                  spreadOf(mni).mean};
  point.mp = spreadOf(mp);
  point.mae_mm = spreadOf(mae);
  point.mape = spreadOf(mape);
  point.r2 = spreadOf(r2);
  point.mni = spreadOf(mni);
  return point;
}

// The canvas of a curve plot, px.
constexpr double kWidth = 640, kHeight = 420;
constexpr double kLeft = 70, kRight = 150, kTop = 60, kBottom = 55;
constexpr std::size_t kMaxBands = 3;  // methods whose ±1 std bands a plot still shows legibly
const char* const kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

struct Axis {
  double lo, hi, px_lo, px_hi;
  double operator()(double v) const { return px_lo + (v - lo) / (hi - lo) * (px_hi - px_lo); }
};

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  double sum = 0, squares = 0;
  for (const double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++s.n;
    }
  if (s.n == 0) return {NAN, NAN, 0};
  s.mean = sum / s.n;
  for (const double v : values)
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(squares / (s.n - 1)) : 0.0;
  return s;
}

std::vector<CurvePoint> budgetCurves(const std::vector<TrialResult>& results,
                                     const std::vector<std::string>& methods,
                                     const std::vector<double>& budgets) {
  std::vector<CurvePoint> points;
  for (const std::string& method : methods)
    for (const double budget : budgets) {
      std::vector<const TrialResult*> trials;
      for (const TrialResult& r : results)
        if (r.trial.method == method && r.budget_s == budget) trials.push_back(&r);
      points.push_back(pointOf(method, budget, trials));
    }
  return points;
}

void writeCurvesCsv(const std::filesystem::path& file, const std::vector<CurvePoint>& points) {
  CsvTable table({"method", "budget_s", "trials", "mp", "mp_std", "mae_mm", "mae_mm_std", "mape",
                  "mape_std", "r2", "r2_std", "mni", "mni_std"});
  for (const CurvePoint& p : points) {
    const Metrics& m = p.column.metrics;
    table.addRow({p.column.method, number(p.budget_s), std::to_string(p.column.trials),
                  number(m.mp), number(p.mp.std), number(m.mae_mm), number(p.mae_mm.std),
                  number(m.mape), number(p.mape.std), number(m.r2), number(p.r2.std),
                  number(p.column.mni), number(p.mni.std)});
  }
  table.write(file);
}

std::string curvesSvg(const std::vector<CurvePoint>& points, const std::string& metric) {
  if (metric != "mp" && metric != "mape")
    throw Error("curves: no plot for metric '" + metric + "'");
  const bool mp = metric == "mp";
  const auto value = [mp](const CurvePoint& p) {
    return mp ? p.column.metrics.mp : p.column.metrics.mape;
  };
  const auto spread = [mp](const CurvePoint& p) { return mp ? p.mp.std : p.mape.std; };

  double budget_hi = 0, value_hi = mp ? 100 : 1;
  for (const CurvePoint& p : points) {
    budget_hi = std::max(budget_hi, p.budget_s);
    if (!mp && std::isfinite(value(p)))
      value_hi = std::max(value_hi, value(p) + (std::isfinite(spread(p)) ? spread(p) : 0));
  }
  if (!(budget_hi > 0) || !std::isfinite(budget_hi)) budget_hi = 1;
  value_hi = mp ? 100 : std::ceil(value_hi);
  const Axis x{0, budget_hi, kLeft, kWidth - kRight};
  const Axis y{0, value_hi, kHeight - kBottom, kTop};
  const auto clampY = [&](double v) { return y(std::clamp(v, 0.0, value_hi)); };

  std::vector<std::string> methods;
  for (const CurvePoint& p : points)
    if (std::find(methods.begin(), methods.end(), p.column.method) == methods.end())
      methods.push_back(p.column.method);
  // The bands of more than a few methods overlap into one area that hides
  // the curves, so past kMaxBands methods each budget's value is a dot.
  const bool bands = methods.size() <= kMaxBands;

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      << "version=\"1.1\" width=\"" << kWidth << "\" height=\"" << kHeight << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">\n<text x=\"" << kWidth / 2
      << "\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">"
      << (mp ? "Matched percentage" : "Mean absolute percentage error")
      << " against the time budget</text>\n<text x=\"" << kWidth / 2
      << "\" y=\"40\" text-anchor=\"middle\" fill=\"#666\">pooled over trials"
      << (bands ? "; band: ±1 std of the trials" : "") << "</text>\n";
  std::vector<double> budgets;  // x ticks: the budgets scored
  for (const CurvePoint& p : points)
    if (std::find(budgets.begin(), budgets.end(), p.budget_s) == budgets.end())
      budgets.push_back(p.budget_s);
  for (const double bv : budgets)
    svg << "<line x1=\"" << x(bv) << "\" y1=\"" << y(0) << "\" x2=\"" << x(bv) << "\" y2=\""
        << y(value_hi) << "\" stroke=\"#eee\"/>\n<text x=\"" << x(bv) << "\" y=\"" << y(0) + 18
        << "\" text-anchor=\"middle\">" << fixed(bv, 0) << "</text>\n";
  for (int i = 0; i <= 5; ++i) {  // value grid and labels
    const double vv = value_hi * i / 5;
    svg << "<line x1=\"" << x(0) << "\" y1=\"" << y(vv) << "\" x2=\"" << x(budget_hi) << "\" y2=\""
        << y(vv) << "\" stroke=\"#eee\"/>\n<text x=\"" << x(0) - 8 << "\" y=\"" << y(vv) + 4
        << "\" text-anchor=\"end\">" << fixed(vv, mp ? 0 : 1) << "</text>\n";
  }
  svg << "<text x=\"" << (x(0) + x(budget_hi)) / 2 << "\" y=\"" << kHeight - 15
      << "\" text-anchor=\"middle\">Budget (s)</text>\n<text x=\"18\" y=\""
      << (y(0) + y(value_hi)) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
      << (y(0) + y(value_hi)) / 2 << ")\">" << (mp ? "MP (%)" : "MAPE (%)") << "</text>\n";

  // A curve's ±1 std band: along its upper edge, then back along its lower one.
  const auto bandPoints = [&](const std::vector<Eigen::Vector3d>& curve) {
    std::ostringstream band;
    for (const Eigen::Vector3d& c : curve) band << x(c[0]) << "," << clampY(c[1] + c[2]) << " ";
    for (auto c = curve.rbegin(); c != curve.rend(); ++c)
      band << x((*c)[0]) << "," << clampY((*c)[1] - (*c)[2]) << " ";
    return band.str();
  };
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const char* colour = kColours[m % std::size(kColours)];
    std::vector<Eigen::Vector3d> curve;  // budget, value, std
    for (const CurvePoint& p : points)
      if (p.column.method == methods[m] && std::isfinite(value(p)))
        curve.emplace_back(p.budget_s, value(p), std::isfinite(spread(p)) ? spread(p) : 0);
    std::ostringstream line;
    for (const Eigen::Vector3d& c : curve) line << x(c[0]) << "," << clampY(c[1]) << " ";
    if (bands)
      svg << "<polygon class=\"band\" points=\"" << bandPoints(curve) << "\" fill=\"" << colour
          << "\" fill-opacity=\"0.12\" stroke=\"none\"/>\n";
    else
      for (const Eigen::Vector3d& c : curve)
        svg << "<circle class=\"point\" cx=\"" << x(c[0]) << "\" cy=\"" << clampY(c[1])
            << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
    svg << "<polyline class=\"curve\" "
        << "points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"2\"/>\n<text x=\"" << kWidth - kRight + 12 << "\" y=\""
        << kTop + 18 * m + 4 << "\" fill=\"" << colour << "\">" << escapeXml(methods[m])
        << "</text>\n";
  }
  svg << "</g>\n</svg>\n";
  return svg.str();
}

}  // namespace fvp::experiment
