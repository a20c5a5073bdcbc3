#pragma once
// The six fruitlet colours of the simulator (docs/design.md#segmentation) and the
// HSV distance used to assign pixels to them.

#include <array>
#include <string>

namespace fvp {

/// HSV with every channel normalised to [0, 1]: hue in turns (0 = red,
/// 1/3 = green, 2/3 = blue), saturation and value as fractions.
struct Hsv {
  double h = 0, s = 0, v = 0;
};

/// From 8-bit RGB.
Hsv rgbToHsv(int r, int g, int b);

/// Euclidean distance in the normalised HSV parameter space, with hue measured
/// around the circle: sqrt(dh^2 + ds^2 + (w dv)^2), where
/// dh = min(|h1 - h2|, 1 - |h1 - h2|) is in [0, 0.5] and w = value_weight.
/// Every channel has the same unit (a full turn of hue = full range of s or
/// v = 1). A weight below 1 tolerates shading, which changes value most.
double hsvDistance(const Hsv& a, const Hsv& b, double value_weight = 1.0);

/// A fruitlet colour of the palette (docs/design.md#segmentation, from the
/// authors' code), 8-bit RGB: what the simulator paints and segmentation seeks.
struct PaletteColor {
  const char* name;
  std::array<unsigned char, 3> rgb;
};

/// purple, blue, orange, red, yellow, teal: the order in which instances are
/// numbered.
const std::array<PaletteColor, 6>& fruitletPalette();

/// Index into fruitletPalette() of a colour name; -1 when unknown.
int paletteIndex(const std::string& name);

}  // namespace fvp
