#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fvp/core/xml_escape.hpp>
#include <fvp/sizing/size_plot.hpp>
#include <sstream>
#include <string>

namespace fvp {

namespace {

constexpr double kSize = 520;   // the square canvas, px
constexpr double kMargin = 60;  // room for the axes' labels
constexpr double kPlot = kSize - 2 * kMargin;

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Both axes share one range of whole millimetres around every size.
struct AxisRange {
  double lo = 6, hi = 15;
  double x(double mm) const { return kMargin + (mm - lo) / (hi - lo) * kPlot; }
  double y(double mm) const { return kSize - kMargin - (mm - lo) / (hi - lo) * kPlot; }
};

AxisRange rangeOf(const std::vector<SizeMatch>& matches) {
  if (matches.empty()) return {};
  double lo = matches.front().true_mm, hi = lo;
  for (const SizeMatch& m : matches) {
    lo = std::min({lo, m.true_mm, m.predicted_mm});
    hi = std::max({hi, m.true_mm, m.predicted_mm});
  }
  return {std::floor(lo) - 1, std::ceil(hi) + 1};
}

void axes(std::ostringstream& svg, const AxisRange& r) {
  const double step = std::max(1.0, std::ceil((r.hi - r.lo) / 10));
  // Counted ticks, not mm += step: at magnitudes where step is below the
  // spacing of doubles the sum would never reach hi.
  const int ticks =
      std::isfinite(r.hi - r.lo) ? std::min(100, int((r.hi - r.lo) / step + 1e-9)) : 0;
  svg << "<g stroke=\"#ccc\" stroke-width=\"1\">\n";
  for (int i = 0; i <= ticks; ++i) {
    const double mm = r.lo + i * step;
    svg << "<line x1=\"" << r.x(mm) << "\" y1=\"" << r.y(r.lo) << "\" x2=\"" << r.x(mm)
        << "\" y2=\"" << r.y(r.hi) << "\"/>\n";
    svg << "<line x1=\"" << r.x(r.lo) << "\" y1=\"" << r.y(mm) << "\" x2=\"" << r.x(r.hi)
        << "\" y2=\"" << r.y(mm) << "\"/>\n";
  }
  svg << "</g>\n<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">\n";
  for (int i = 0; i <= ticks; ++i) {
    const double mm = r.lo + i * step;
    svg << "<text x=\"" << r.x(mm) << "\" y=\"" << r.y(r.lo) + 18 << "\" text-anchor=\"middle\">"
        << fixed(mm, 0) << "</text>\n";
    svg << "<text x=\"" << r.x(r.lo) - 8 << "\" y=\"" << r.y(mm) + 4 << "\" text-anchor=\"end\">"
        << fixed(mm, 0) << "</text>\n";
  }
  svg << "<text x=\"" << kSize / 2 << "\" y=\"" << kSize - 15
      << "\" text-anchor=\"middle\">Ground truth size (mm)</text>\n";
  svg << "<text x=\"18\" y=\"" << kSize / 2
      << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << kSize / 2
      << ")\">Predicted size (mm)</text>\n</g>\n";
  svg << "<rect x=\"" << kMargin << "\" y=\"" << kMargin << "\" width=\"" << kPlot << "\" height=\""
      << kPlot << "\" fill=\"none\" stroke=\"#333\"/>\n";
}

}  // namespace

std::string sizePlotSvg(const std::vector<SizeMatch>& matches, const std::string& title) {
  const AxisRange r = rangeOf(matches);
  const LineFit fit = fitSizeLine(matches);
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << kSize
      << "\" height=\"" << kSize << "\" viewBox=\"0 0 " << kSize << " " << kSize << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty())
    svg << "<text x=\"" << kSize / 2 << "\" y=\"30\" font-family=\"sans-serif\" font-size=\"15\" "
        << "text-anchor=\"middle\">" << escapeXml(title) << "</text>\n";
  axes(svg, r);
  svg << "<defs><clipPath id=\"plot\"><rect x=\"" << kMargin << "\" y=\"" << kMargin
      << "\" width=\"" << kPlot << "\" height=\"" << kPlot << "\"/></clipPath></defs>\n";
  svg << "<g clip-path=\"url(#plot)\">\n";
  // y = x, dashed; then the least-squares line.
  svg << "<line class=\"identity\" x1=\"" << r.x(r.lo) << "\" y1=\"" << r.y(r.lo) << "\" x2=\""
      << r.x(r.hi) << "\" y2=\"" << r.y(r.hi)
      << "\" stroke=\"#888\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n";
  if (std::isfinite(fit.slope))
    svg << "<line class=\"fit\" x1=\"" << r.x(r.lo) << "\" y1=\""
        << r.y(fit.intercept + fit.slope * r.lo) << "\" x2=\"" << r.x(r.hi) << "\" y2=\""
        << r.y(fit.intercept + fit.slope * r.hi) << "\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
  for (const SizeMatch& m : matches)
    svg << "<circle class=\"match\" cx=\"" << r.x(m.true_mm) << "\" cy=\"" << r.y(m.predicted_mm)
        << "\" r=\"4\" fill=\"#1f77b4\" fill-opacity=\"0.7\"/>\n";
  svg << "</g>\n";
  const std::string r2 = std::isfinite(fit.r2) ? fixed(fit.r2, 3) : "n/a";
  svg << "<text class=\"r2\" x=\"" << kMargin + 10 << "\" y=\"" << kMargin + 22
      << "\" font-family=\"sans-serif\" font-size=\"15\">R\u00b2 = " << r2 << "</text>\n<text x=\""
      << kMargin + 10 << "\" y=\"" << kMargin + 40
      << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#555\">n = " << matches.size()
      << "</text>\n</svg>\n";
  return svg.str();
}

}  // namespace fvp
