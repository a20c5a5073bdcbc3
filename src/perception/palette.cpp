#include <algorithm>
#include <cmath>
#include <fvp/perception/palette.hpp>

namespace fvp {

Hsv rgbToHsv(int r, int g, int b) {
  const int max = std::max({r, g, b});
  const int min = std::min({r, g, b});
  const double delta = max - min;
  Hsv hsv;
  hsv.v = max / 255.0;
  hsv.s = max == 0 ? 0.0 : delta / max;
  if (delta == 0) return hsv;
  double sextant;  // hue in sixths of a turn
  if (max == r)
    sextant = (g - b) / delta;
  else if (max == g)
    sextant = 2.0 + (b - r) / delta;
  else
    sextant = 4.0 + (r - g) / delta;
  hsv.h = sextant / 6.0;
  if (hsv.h < 0) hsv.h += 1.0;
  return hsv;
}

double hsvDistance(const Hsv& a, const Hsv& b, double value_weight) {
  double dh = std::abs(a.h - b.h);
  dh = std::min(dh, 1.0 - dh);
  const double ds = a.s - b.s;
  const double dv = value_weight * (a.v - b.v);
  return std::sqrt(dh * dh + ds * ds + dv * dv);
}

const std::array<PaletteColor, 6>& fruitletPalette() {
  static const std::array<PaletteColor, 6> palette{{{"purple", {255, 100, 255}},
                                                    {"blue", {40, 40, 255}},
                                                    {"orange", {255, 140, 67}},
                                                    {"red", {253, 39, 39}},
                                                    {"yellow", {255, 255, 41}},
                                                    {"teal", {42, 254, 255}}}};
  return palette;
}

int paletteIndex(const std::string& name) {
  const auto& palette = fruitletPalette();
  for (std::size_t i = 0; i < palette.size(); ++i)
    if (name == palette[i].name) return static_cast<int>(i);
  return -1;
}

}  // namespace fvp
