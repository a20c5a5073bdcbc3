#include <gtest/gtest.h>

#include <fvp/sizing/size_plot.hpp>
#include <regex>

namespace fvp {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SizePlot, PointsLinesAndR2) {
  std::vector<SizeMatch> matches = {{0, 1, 11, 10, 0}, {1, 2, 7.5, 8, 0}, {2, 3, 12.6, 12, 0}};
  const std::string svg = sizePlotSvg(matches, "trial <1>");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<circle class=\"match\""), 3);
  EXPECT_EQ(count(svg, "class=\"identity\""), 1);
  EXPECT_EQ(count(svg, "class=\"fit\""), 1);
  EXPECT_NE(svg.find("R\u00b2 = 0.956"), std::string::npos);
  EXPECT_NE(svg.find("trial &lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // The point (true 10, predicted 11) on axes 6..14 mm over [60, 460] px.
  EXPECT_NE(svg.find("cx=\"260\" cy=\"210\""), std::string::npos) << svg;
}

TEST(SizePlot, EmptyPlotHasNoFitLine) {
  const std::string svg = sizePlotSvg({});
  EXPECT_EQ(count(svg, "class=\"fit\""), 0);
  EXPECT_NE(svg.find("R\u00b2 = n/a"), std::string::npos);
}

}  // namespace
}  // namespace fvp
