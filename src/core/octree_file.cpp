#include <cmath>
#include <cstring>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/octree_file.hpp>
#include <sstream>

namespace fvp {
namespace {

constexpr unsigned kTreeDepth = 16;  // OctoMap's 16-bit keys

// The text header OctoMap writes: a first line, comment lines, then "id",
// "size", "res" and "data" lines. Parsed as OctoMap's readHeader does, but
// every field must be present and valid.
OctreeFileHeader readHeader(const std::string& bytes, const std::filesystem::path& file,
                            const std::string& first_line) {
  if (bytes.compare(0, first_line.size(), first_line) != 0)
    throw Error(file, "not an OctoMap file (first line is not '" + first_line + "')");
  OctreeFileHeader header;
  bool have_size = false, have_res = false;
  std::size_t at = bytes.find('\n');
  while (at != std::string::npos) {
    const std::size_t begin = at + 1;
    at = bytes.find('\n', begin);
    if (at == std::string::npos) break;
    std::istringstream line(bytes.substr(begin, at - begin));
    std::string key, value, extra;
    line >> key >> value;
    if (key.empty() || key[0] == '#') continue;
    if (key == "data") {
      header.data_offset = at + 1;
      break;
    }
    if (key == "id") {
      header.id = value;
    } else if (key == "size") {
      // A .bt leaf costs two bits, so no file holds more than 4 nodes a byte.
      const auto size = parseInteger(value, 0, 4 * static_cast<long long>(bytes.size()) + 1);
      if (!size) throw Error(file, "OctoMap header: bad size '" + value + "'");
      header.size = static_cast<std::size_t>(*size);
      have_size = true;
    } else if (key == "res") {
      const auto res = parseFinite(value);
      if (!res || !(*res > 0)) throw Error(file, "OctoMap header: bad resolution '" + value + "'");
      header.resolution = *res;
      have_res = true;
    } else {
      throw Error(file, "OctoMap header: unknown line '" + key + "'");
    }
    if (line >> extra) throw Error(file, "OctoMap header: trailing text after '" + key + "'");
  }
  if (header.data_offset == 0) throw Error(file, "truncated OctoMap header (no 'data' line)");
  if (header.id.empty() || !have_size || !have_res)
    throw Error(file, "OctoMap header lacks id, size or res");
  return header;
}

// Walks the pre-order node stream without recursion, so a file cannot
// overflow the stack. `read_node` reads one node and returns how many of its
// children follow as nodes of their own; it adds to `leaves` the children the
// node's codes make without data of their own (.bt leaves).
class NodeWalk {
 public:
  NodeWalk(const std::string& bytes, std::size_t at, const std::filesystem::path& file)
      : bytes_(bytes), at_(at), file_(file) {}

  const unsigned char* take(std::size_t n) {
    if (bytes_.size() - at_ < n)
      throw Error(file_,
                  "truncated OctoMap data (ends inside node " + std::to_string(nodes_) + ")");
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + at_);
    at_ += n;
    return p;
  }
  template <class ReadNode>
  void walk(ReadNode read_node) {
    // pending[d] = nodes at depth d still to read.
    std::size_t pending[kTreeDepth + 1] = {1};
    unsigned depth = 0;
    for (;;) {
      while (pending[depth] == 0) {
        if (depth == 0) return;
        --depth;
      }
      --pending[depth];
      ++nodes_;
      unsigned leaves = 0;
      const unsigned inner = read_node(leaves);
      nodes_ += leaves;
      if ((inner > 0 || leaves > 0) && depth == kTreeDepth)
        throw Error(file_, "corrupt OctoMap data: a node below the 16 levels of a key");
      if (inner > 0) pending[++depth] = inner;
    }
  }
  void finish(std::size_t expected) const {
    if (at_ != bytes_.size())
      throw Error(file_, "corrupt OctoMap data: " + std::to_string(bytes_.size() - at_) +
                             " bytes after the last node");
    if (nodes_ != expected)
      throw Error(file_, "OctoMap header says " + std::to_string(expected) + " nodes, data holds " +
                             std::to_string(nodes_));
  }

 private:
  const std::string& bytes_;
  std::size_t at_;
  const std::filesystem::path& file_;
  std::size_t nodes_ = 0;
};

}  // namespace

OctreeFileHeader checkFullOctree(const std::string& bytes, const std::filesystem::path& file,
                                 const std::string& expected_id, int payload_floats) {
  const OctreeFileHeader header = readHeader(bytes, file, "# Octomap OcTree file");
  if (header.id != expected_id)
    throw Error(file, "holds an octree of type " + header.id + ", expected " + expected_id);
  NodeWalk nodes(bytes, header.data_offset, file);
  if (header.size > 0) {
    nodes.walk([&](unsigned&) {
      for (int i = 0; i < payload_floats; ++i) {
        float value;
        std::memcpy(&value, nodes.take(sizeof value), sizeof value);
        if (!std::isfinite(value)) throw Error(file, "corrupt OctoMap data: a non-finite value");
      }
      unsigned children = *nodes.take(1), count = 0;
      for (; children; children &= children - 1) ++count;
      return count;
    });
  }
  nodes.finish(header.size);
  return header;
}

OctreeFileHeader checkBinaryOctree(const std::string& bytes, const std::filesystem::path& file) {
  const OctreeFileHeader header = readHeader(bytes, file, "# Octomap OcTree binary file");
  if (header.id != "OcTree")
    throw Error(file, "holds an octree of type " + header.id + ", expected OcTree");
  NodeWalk nodes(bytes, header.data_offset, file);
  if (header.size > 0) {
    nodes.walk([&](unsigned& leaves) {
      const unsigned char* codes = nodes.take(2);
      unsigned inner = 0;
      for (int i = 0; i < 8; ++i) {
        const unsigned code =
            (codes[i / 4] >> (2 * (i % 4))) & 3u;  // 01 occupied, 10 free, 11 inner
        if (code == 3)
          ++inner;
        else if (code != 0)
          ++leaves;
      }
      return inner;
    });
  }
  nodes.finish(header.size);
  return header;
}

}  // namespace fvp
