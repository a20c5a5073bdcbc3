#include "tag_pattern.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <fvp/core/error.hpp>

namespace fvp::sim {

TagPattern tagPattern(const std::string& family, int id) {
  if (family != "tag36h11") throw Error("tag family '" + family + "' is not supported (tag36h11)");
  apriltag_family_t* tf = tag36h11_create();
  if (id < 0 || id >= static_cast<int>(tf->ncodes)) {
    tag36h11_destroy(tf);
    throw Error("tag id " + std::to_string(id) + " is not in tag36h11");
  }
  // As libapriltag prints a tag (apriltag_to_image): a white outer ring, the
  // black square of width_at_border cells, and the code's bits, most
  // significant first, at (bit_x, bit_y) from the black square's corner.
  TagPattern pattern;
  pattern.cells = tf->total_width;
  pattern.border_cells = tf->width_at_border;
  const int start = (tf->total_width - tf->width_at_border) / 2;
  for (int r = 0; r < pattern.cells; ++r)
    for (int c = 0; c < pattern.cells; ++c) {
      const bool inside = r >= start && r < start + pattern.border_cells && c >= start &&
                          c < start + pattern.border_cells;
      pattern.white[r * 16 + c] = !inside;
    }
  const std::uint64_t code = tf->codes[id];
  for (unsigned i = 0; i < tf->nbits; ++i)
    if (code & (std::uint64_t(1) << (tf->nbits - i - 1)))
      pattern.white[(tf->bit_y[i] + start) * 16 + tf->bit_x[i] + start] = true;
  tag36h11_destroy(tf);
  return pattern;
}

}  // namespace fvp::sim
