#pragma once
// Structural check of OctoMap files before OctoMap reads them. OctoMap's own
// readers trust the file: a wrong tree id makes them parse one node layout as
// another, a truncated stream leaves them reading uninitialised bytes, and
// nothing bounds their recursion. This walks the node stream once over the
// bytes (no allocation beyond the file): the header names the expected tree
// type and a sane resolution, every node lies within the 16 levels of an
// OctoMap key, the stream ends exactly where the last node does, and the node
// count equals the header's size.

#include <cstddef>
#include <filesystem>
#include <string>

namespace fvp {

struct OctreeFileHeader {
  std::string id;               // tree type, e.g. "OcTree", "RoiOcTree"
  std::size_t size = 0;         // nodes
  double resolution = 0;        // metres
  std::size_t data_offset = 0;  // first byte of the node stream
};

/// Checks a full (.ot) file: `payload_floats` floats per node (OcTree 1,
/// RoiOcTree 2), each finite, then a byte of child flags. fvp::Error naming
/// `file` on any defect.
OctreeFileHeader checkFullOctree(const std::string& bytes, const std::filesystem::path& file,
                                 const std::string& expected_id, int payload_floats);

/// Checks a binary (.bt) file: two bytes of 2-bit child codes per inner node.
OctreeFileHeader checkBinaryOctree(const std::string& bytes, const std::filesystem::path& file);

}  // namespace fvp
