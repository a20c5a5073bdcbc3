// The budget curves' plot: a band of ±1 std per method while few methods
// share the plot, a dot per budget instead once their bands would overlap
// into one area; one curve per method either way.

#include <gtest/gtest.h>

#include <fvp/experiment/budget_curves.hpp>
#include <string>

namespace fvp::experiment {
namespace {

std::vector<CurvePoint> curves(int methods) {
  std::vector<CurvePoint> points;
  for (int m = 0; m < methods; ++m)
    for (const double budget : {60.0, 120.0}) {
      CurvePoint p;
      p.column.method = "m" + std::to_string(m);
      p.column.metrics.mp = 50 + budget / 4;
      p.budget_s = budget;
      p.mp.std = 10;
      points.push_back(p);
    }
  return points;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(BudgetCurves, FewMethodsGetBands) {
  const std::string svg = curvesSvg(curves(3), "mp");
  EXPECT_EQ(count(svg, "class=\"curve\""), 3);
  EXPECT_EQ(count(svg, "class=\"band\""), 3);
  EXPECT_EQ(count(svg, "class=\"point\""), 0);
  EXPECT_NE(svg.find("band: ±1 std"), std::string::npos);
}

TEST(BudgetCurves, ManyMethodsGetDotsInsteadOfBands) {
  const std::string svg = curvesSvg(curves(9), "mp");
  EXPECT_EQ(count(svg, "class=\"curve\""), 9);
  EXPECT_EQ(count(svg, "class=\"band\""), 0);
  EXPECT_EQ(count(svg, "class=\"point\""), 18);  // 9 methods x 2 budgets
  EXPECT_EQ(svg.find("band:"), std::string::npos);
}

}  // namespace
}  // namespace fvp::experiment
