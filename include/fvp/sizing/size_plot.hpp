#pragma once
// The predicted-vs-true size plot (sizes.svg): the matches as points, the
// least-squares line, y = x, and R^2 in the corner. Plain SVG 1.1 text.

#include <fvp/sizing/metrics.hpp>
#include <string>
#include <vector>

namespace fvp {

std::string sizePlotSvg(const std::vector<SizeMatch>& matches, const std::string& title = "");

}  // namespace fvp
