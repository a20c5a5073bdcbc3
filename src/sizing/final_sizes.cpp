#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/final_sizes.hpp>
#include <limits>
#include <map>
#include <utility>

namespace fvp {

namespace {

using Views = std::vector<const EllipseRow*>;

struct FruitletViews {
  Eigen::Vector3d position_sum = Eigen::Vector3d::Zero();
  int associated = 0;
  Views sized;
};

// The size set by one view, and its standard error.
struct ChosenSize {
  const EllipseRow* view = nullptr;
  double size_mm = 0;
  double se_mm = std::numeric_limits<double>::quiet_NaN();
  bool partial = false;
};

// A view of the whole fruitlet: its mask fills its ellipse, which is about
// as round as a fruitlet.
bool seesItWhole(const EllipseRow& e, const FinalSizeOptions& options) {
  return e.fill >= options.min_fill && e.minor_px >= options.min_aspect * e.major_px;
}

// Sorted by `size`, then by (frame, detection) so that ties are deterministic.
template <typename Size>
void sortBy(Views& views, Size size) {
  std::sort(views.begin(), views.end(), [&](const EllipseRow* a, const EllipseRow* b) {
    if (size(*a) != size(*b)) return size(*a) < size(*b);
    return std::make_pair(a->frame, a->detection) < std::make_pair(b->frame, b->detection);
  });
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The whole views (sorted by size) that agree with the median whole view.
Views consistentViews(const Views& sorted, const FinalSizeOptions& options) {
  if (!(options.outlier_mads > 0) || sorted.size() < 3) return sorted;
  std::vector<double> sizes, deviations;
  for (const EllipseRow* e : sorted) sizes.push_back(e->size_mm);
  const double centre = median(sizes);
  for (double s : sizes) deviations.push_back(std::abs(s - centre));
  const double tolerance =
      std::max(options.outlier_mads * 1.4826 * median(deviations), options.outlier_floor * centre);
  Views kept;
  for (const EllipseRow* e : sorted)
    if (std::abs(e->size_mm - centre) <= tolerance) kept.push_back(e);
  return kept;
}

double standardDeviation(const Views& views) {
  double mean = 0, squares = 0;
  for (const EllipseRow* e : views) mean += e->size_mm / views.size();
  for (const EllipseRow* e : views) squares += (e->size_mm - mean) * (e->size_mm - mean);
  return std::sqrt(squares / (views.size() - 1));
}

// The root mean square of the largest of n standard normal draws:
// sqrt(integral x^2 n phi(x) Phi(x)^(n-1) dx), by the midpoint rule.
double largestOfNormalsRms(int n) {
  const double step = 1e-3;
  double sum = 0;
  for (double x = -8 + step / 2; x < 8; x += step) {
    const double phi = std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    sum += x * x * n * phi * std::pow(cdf, n - 1) * step;
  }
  return std::sqrt(sum);
}

// Among the whole views, robustly; view == nullptr when there is none.
ChosenSize wholeSize(Views views, const FinalSizeOptions& options) {
  views.erase(std::remove_if(views.begin(), views.end(),
                             [&](const EllipseRow* e) { return !seesItWhole(*e, options); }),
              views.end());
  if (views.empty()) return {};
  sortBy(views, [](const EllipseRow& e) { return e.size_mm; });
  const Views kept = consistentViews(views, options);
  ChosenSize chosen;
  chosen.view = options.aggregate == SizeAggregate::Largest ? kept.back() : kept[kept.size() / 2];
  chosen.size_mm = chosen.view->size_mm;
  // The views scatter about the truth with their standard deviation; the
  // largest of n of them is off by largestOfNormalsRms(n) of it (1.60 for
  // nine views), not by one. One view has no spread: its fit's error stands in.
  const int n = static_cast<int>(kept.size());
  const double spread_factor =
      options.aggregate == SizeAggregate::Largest ? largestOfNormalsRms(n) : 1.0;
  chosen.se_mm = n >= 2 ? spread_factor * standardDeviation(kept) : chosen.view->partial_se_mm;
  return chosen;
}

// The largest partial fit of the best views, those of the smallest relative
// error; view == nullptr when no view has a partial fit.
ChosenSize partialSize(Views views, const FinalSizeOptions& options) {
  views.erase(std::remove_if(views.begin(), views.end(),
                             [](const EllipseRow* e) {
                               return !(std::isfinite(e->partial_mm) && e->partial_mm > 0 &&
                                        std::isfinite(e->partial_se_mm));
                             }),
              views.end());
  if (views.empty() || options.partial_views <= 0) return {};
  sortBy(views, [](const EllipseRow& e) { return e.partial_se_mm / e.partial_mm; });
  views.resize(std::min<std::size_t>(views.size(), options.partial_views));
  sortBy(views, [](const EllipseRow& e) { return e.partial_mm; });
  ChosenSize chosen;
  chosen.view = views.back();
  chosen.size_mm = chosen.view->partial_mm;
  chosen.se_mm = chosen.view->partial_se_mm;
  chosen.partial = true;
  return chosen;
}

}  // namespace

std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                const FinalSizeOptions& options) {
  options.validate();
  if (positions.size() != associations.size())
    throw Error("sizes: one position per association row expected");
  std::map<std::pair<int, int>, const EllipseRow*> ellipse_of;
  for (const EllipseRow& e : ellipses) ellipse_of[{e.frame, e.detection}] = &e;

  std::map<int, FruitletViews> fruitlets;
  for (std::size_t i = 0; i < associations.size(); ++i) {
    const AssociationRow& a = associations[i];
    if (a.fruitlet < 0) continue;
    FruitletViews& views = fruitlets[a.fruitlet];
    views.position_sum += positions[i];
    ++views.associated;
    const auto it = ellipse_of.find({a.frame, a.detection});
    if (it != ellipse_of.end()) views.sized.push_back(it->second);
  }

  std::vector<SizeRow> sizes;
  for (const auto& [fruitlet, views] : fruitlets) {
    ChosenSize chosen = wholeSize(views.sized, options);
    if (!chosen.view) chosen = partialSize(views.sized, options);
    if (!chosen.view) continue;
    SizeRow row;
    row.fruitlet = fruitlet;
    row.size_mm = chosen.size_mm;
    row.views = static_cast<int>(views.sized.size());
    row.frame = chosen.view->frame;
    row.detection = chosen.view->detection;
    row.position = views.position_sum / views.associated;
    row.partial = chosen.partial;
    row.se_mm = chosen.se_mm;
    sizes.push_back(row);
  }
  return sizes;
}

}  // namespace fvp
