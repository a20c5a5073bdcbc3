#pragma once
// The printed AprilTag: tag36h11 cells from libapriltag's own code table.

#include <array>
#include <string>

namespace fvp::sim {

/// total_width x total_width cells (10 x 10 for tag36h11), row 0 at the top
/// of the printed tag, true = white. Includes the white outer border.
struct TagPattern {
  int cells = 0;
  int border_cells = 0;  // width_at_border: the black square's edge, in cells
  std::array<bool, 16 * 16> white{};
  bool at(int row, int col) const { return white[row * 16 + col]; }
};

/// fvp::Error for an unknown family or id.
TagPattern tagPattern(const std::string& family, int id);

}  // namespace fvp::sim
