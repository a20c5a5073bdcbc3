#include <algorithm>
#include <fvp/core/error.hpp>
#include <fvp/sizing/final_sizes.hpp>
#include <map>
#include <utility>

namespace fvp {

namespace {

struct FruitletViews {
  Eigen::Vector3d position_sum = Eigen::Vector3d::Zero();
  int associated = 0;
  std::vector<const EllipseRow*> sized;
};

// A view of the whole fruitlet: its mask fills its ellipse, which is about
// as round as a fruitlet.
bool seesItWhole(const EllipseRow& e, const FinalSizeOptions& options) {
  return e.fill >= options.min_fill && e.minor_px >= options.min_aspect * e.major_px;
}

// The view that sets the size, among those that see the whole fruitlet;
// nullptr when there is none.
const EllipseRow* chosenView(std::vector<const EllipseRow*> views,
                             const FinalSizeOptions& options) {
  views.erase(std::remove_if(views.begin(), views.end(),
                             [&](const EllipseRow* e) { return !seesItWhole(*e, options); }),
              views.end());
  if (views.empty()) return nullptr;
  // Sorted by size, then by (frame, detection) so that ties are deterministic.
  std::sort(views.begin(), views.end(), [](const EllipseRow* a, const EllipseRow* b) {
    if (a->size_mm != b->size_mm) return a->size_mm < b->size_mm;
    return std::make_pair(a->frame, a->detection) < std::make_pair(b->frame, b->detection);
  });
  return options.aggregate == SizeAggregate::Largest ? views.back() : views[views.size() / 2];
}

}  // namespace

std::vector<SizeRow> finalSizes(const std::vector<AssociationRow>& associations,
                                const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<EllipseRow>& ellipses,
                                const FinalSizeOptions& options) {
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
    const EllipseRow* view = chosenView(views.sized, options);
    if (!view) continue;
    SizeRow row;
    row.fruitlet = fruitlet;
    row.size_mm = view->size_mm;
    row.views = static_cast<int>(views.sized.size());
    row.frame = view->frame;
    row.detection = view->detection;
    row.position = views.position_sum / views.associated;
    sizes.push_back(row);
  }
  return sizes;
}

}  // namespace fvp
