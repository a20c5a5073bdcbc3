// The structural check of OctoMap files, against files OctoMap itself writes:
// every intact file passes with OctoMap's node count, and every damage (cut
// anywhere, extra bytes, wrong type, lying size, non-finite value) is refused.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <fvp/core/error.hpp>
#include <fvp/core/octree_file.hpp>
#include <fvp/map/roi_octree.hpp>
#include <sstream>

namespace fvp {
namespace {

template <class Tree>
void fill(Tree& tree) {
  for (int i = 0; i < 40; ++i)
    tree.updateNode(octomap::point3d(0.01f * i, 0.02f * (i % 7), -0.015f * (i % 5)), i % 3 != 0);
}

std::string fullFile(const octomap::AbstractOcTree& tree) {
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

std::string binaryFile(const octomap::OcTree& tree) {
  std::ostringstream out;
  tree.writeBinaryConst(out);
  return out.str();
}

TEST(OctreeFile, IntactFilesPassWithOctoMapsNodeCount) {
  RoiOcTree roi(0.003);
  fill(roi);
  const auto roi_header = checkFullOctree(fullFile(roi), "fine.ot", "RoiOcTree", 2);
  EXPECT_EQ(roi_header.size, roi.size());
  EXPECT_DOUBLE_EQ(roi_header.resolution, 0.003);
  octomap::OcTree tree(0.01);
  fill(tree);
  EXPECT_EQ(checkFullOctree(fullFile(tree), "coarse.ot", "OcTree", 1).size, tree.size());
  tree.toMaxLikelihood();
  tree.prune();
  EXPECT_EQ(checkBinaryOctree(binaryFile(tree), "w.bt").size, tree.size());
}

TEST(OctreeFile, EveryTruncationAndExtraByteIsRefused) {
  octomap::OcTree tree(0.01);
  fill(tree);
  const std::string full = fullFile(tree);
  const std::string binary = binaryFile(tree);
  for (std::size_t cut = 0; cut < full.size(); ++cut)
    EXPECT_THROW(checkFullOctree(full.substr(0, cut), "c.ot", "OcTree", 1), Error) << cut;
  for (std::size_t cut = 0; cut < binary.size(); ++cut)
    EXPECT_THROW(checkBinaryOctree(binary.substr(0, cut), "w.bt"), Error) << cut;
  EXPECT_THROW(checkFullOctree(full + "x", "c.ot", "OcTree", 1), Error);
  EXPECT_THROW(checkBinaryOctree(binary + "x", "w.bt"), Error);
}

TEST(OctreeFile, WrongTypeLyingSizeAndNonFiniteValuesAreRefused) {
  RoiOcTree roi(0.003);
  fill(roi);
  const std::string file = fullFile(roi);
  // Read as the other node layout, the stream would be parsed as garbage.
  EXPECT_THROW(checkFullOctree(file, "fine.ot", "OcTree", 1), Error);
  std::string lying = file;
  const auto size_at = lying.find("size ") + 5;
  lying.replace(size_at, lying.find('\n', size_at) - size_at, std::to_string(roi.size() + 1));
  EXPECT_THROW(checkFullOctree(lying, "fine.ot", "RoiOcTree", 2), Error);
  std::string nan_value = file;
  const float nan = std::nanf("");
  nan_value.replace(nan_value.find("data\n") + 5, sizeof nan, reinterpret_cast<const char*>(&nan),
                    sizeof nan);
  EXPECT_THROW(checkFullOctree(nan_value, "fine.ot", "RoiOcTree", 2), Error);
  std::string bad_res = file;
  bad_res.replace(bad_res.find("res ") + 4, 5, "-1e99");
  EXPECT_THROW(checkFullOctree(bad_res, "fine.ot", "RoiOcTree", 2), Error);
}

// An inner node below 16 levels would take OctoMap's recursion past its keys.
TEST(OctreeFile, NodesDeeperThanTheKeysAreRefused) {
  std::string deep = "# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.1\ndata\n";
  for (int level = 0; level <= 16; ++level) deep += std::string("\x03\x00", 2);  // child 0 inner
  EXPECT_THROW(checkBinaryOctree(deep, "deep.bt"), Error);
}

}  // namespace
}  // namespace fvp
