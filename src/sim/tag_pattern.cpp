#include "tag_pattern.hpp"

#include <fvp/core/error.hpp>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <apriltag/common/image_u8.h>

namespace fvp::sim {

TagPattern tagPattern(const std::string& family, int id) {
  if (family != "tag36h11") throw Error("tag family '" + family + "' is not supported (tag36h11)");
  apriltag_family_t* tf = tag36h11_create();
  if (id < 0 || id >= static_cast<int>(tf->ncodes)) {
    tag36h11_destroy(tf);
    throw Error("tag id " + std::to_string(id) + " is not in tag36h11");
  }
  // libapriltag's own rendering of the code: white border, black square, bits.
  image_u8_t* image = apriltag_to_image(tf, id);
  TagPattern pattern;
  pattern.cells = image->width;
  pattern.border_cells = tf->width_at_border;
  for (int r = 0; r < image->height && r < 16; ++r)
    for (int c = 0; c < image->width && c < 16; ++c)
      pattern.white[r * 16 + c] = image->buf[r * image->stride + c] > 127;
  image_u8_destroy(image);
  tag36h11_destroy(tf);
  return pattern;
}

}  // namespace fvp::sim
