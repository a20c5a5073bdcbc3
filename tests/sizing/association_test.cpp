#include <gtest/gtest.h>

#include <fvp/sizing/association.hpp>
#include <map>
#include <set>

#include "synthetic_centroids.hpp"

namespace fvp {
namespace {

AssociationNode node(int frame, int detection, double x, double y = 0, double z = 0) {
  return {frame, detection, Eigen::Vector3d(x, y, z)};
}

TEST(Association, EdgesJoinDifferentFramesCloserThanTau) {
  const std::vector<AssociationNode> nodes = {node(0, 1, 0), node(1, 1, 0.006), node(0, 2, 0.003),
                                              node(2, 1, 0.0071)};
  const Graph g = associationGraph(nodes, 0.007);
  // 0-1 (6 mm, frames 0/1), 1-2 (3 mm), 1-3 (1.1 mm), 2-3 (4.1 mm);
  // 0-2 is one frame, 0-3 is 7.1 mm.
  EXPECT_EQ(g.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(Association, TwoFruitletsSeenInFourFrames) {
  std::vector<AssociationNode> nodes;
  for (int f = 0; f < 4; ++f) {
    nodes.push_back(node(f, 1, 0.001 * f));         // fruitlet A near x = 0
    nodes.push_back(node(f, 2, 0.03 + 0.001 * f));  // fruitlet B near x = 3 cm
  }
  nodes.push_back(node(1, 3, 0.1));  // spurious, alone
  const std::vector<AssociationRow> rows = associate(nodes);
  ASSERT_EQ(rows.size(), nodes.size());
  for (int f = 0; f < 4; ++f) {
    EXPECT_EQ(rows[2 * f].fruitlet, 0);
    EXPECT_EQ(rows[2 * f + 1].fruitlet, 1);
    EXPECT_EQ(rows[2 * f].frame, f);
  }
  EXPECT_EQ(rows.back().fruitlet, -1);
}

TEST(Association, ClustersSeenInFewerThanThreeFramesAreDropped) {
  const std::vector<AssociationNode> nodes = {node(0, 1, 0), node(1, 1, 0.001)};
  for (const AssociationRow& row : associate(nodes)) EXPECT_EQ(row.fruitlet, -1);
}

TEST(Association, OneNodePerFrameKeepsTheBestConnected) {
  // Frames 0..3 see a fruitlet at the origin; frame 0 has a second detection
  // 4 mm away that links to frames 1 and 2 only (frame 3 is 6 mm to the other side).
  std::vector<AssociationNode> nodes = {node(0, 1, 0), node(1, 1, 0.001), node(2, 1, 0.002),
                                        node(3, 1, -0.003), node(0, 2, 0.0045)};
  AssociationOptions options;
  const std::vector<AssociationRow> rows = associate(nodes, options);
  // Node 4 (frame 0, detection 2) has edges to 1 and 2; node 0 to 1, 2, 3.
  // HCS: 5 nodes, node 3's degree is 3 (to 0, 1, 2), node 4's is 2, so the min
  // cut (2) is not > 2.5 and node 4 is cut off; the rest is a 4-clique.
  EXPECT_EQ(rows[0].fruitlet, 0);
  EXPECT_EQ(rows[4].fruitlet, -1);
  // Now a case where both frame-0 nodes stay in one highly connected cluster:
  // frames 1..4 all within tau of both frame-0 detections.
  nodes = {node(0, 1, 0),      node(0, 2, 0.004),  node(1, 1, 0.002),
           node(2, 1, 0.0021), node(3, 1, 0.0019), node(4, 1, 0.0022)};
  // Frame 0 detection 1 is 4.5 mm from a far frame-5 node; detection 2 is not linked to it.
  nodes.push_back(node(5, 1, -0.0045));
  const std::vector<AssociationRow> two = associate(nodes, options);
  std::set<int> kept_of_frame0;
  for (std::size_t i = 0; i < two.size(); ++i)
    if (two[i].frame == 0 && two[i].fruitlet >= 0) kept_of_frame0.insert(two[i].detection);
  EXPECT_EQ(kept_of_frame0, (std::set<int>{1}));  // detection 1 has the extra edge
}

TEST(Association, RecoversSyntheticFruitletsAfterPerfectRegistration) {
  // Registered centroids (no offsets), 30% missed, spurious >= 2 cm from fruitlets.
  test::SyntheticOptions options;
  options.max_offset = 0;
  options.spurious_clearance = 0.02;
  const test::SyntheticCapture s = test::makeSyntheticCapture(3, options);
  std::vector<AssociationNode> nodes;
  std::vector<int> truth;
  for (std::size_t i = 0; i < s.frames.size(); ++i)
    for (std::size_t c = 0; c < s.frames[i].centroids.size(); ++c) {
      nodes.push_back({s.frames[i].frame, static_cast<int>(c) + 1, s.frames[i].centroids[c]});
      truth.push_back(s.truth_of[i][c]);
    }
  const std::vector<AssociationRow> rows = associate(nodes);
  std::map<int, std::set<int>> truths_of_fruitlet;
  for (std::size_t n = 0; n < rows.size(); ++n) {
    if (truth[n] < 0) {
      EXPECT_EQ(rows[n].fruitlet, -1);  // spurious never associated
    }
    if (rows[n].fruitlet >= 0) truths_of_fruitlet[rows[n].fruitlet].insert(truth[n]);
  }
  EXPECT_EQ(truths_of_fruitlet.size(), s.fruitlets.size());
  for (const auto& [fruitlet, truths] : truths_of_fruitlet) EXPECT_EQ(truths.size(), 1u);
}

}  // namespace
}  // namespace fvp
