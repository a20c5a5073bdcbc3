#include <gtest/gtest.h>

#include <fvp/core/error.hpp>
#include <fvp/sizing/hcs.hpp>

namespace fvp {
namespace {

using Clusters = std::vector<std::vector<int>>;

void addClique(Graph& g, int first, int size) {
  for (int i = first; i < first + size; ++i)
    for (int j = i + 1; j < first + size; ++j) g.edges.emplace_back(i, j);
}

TEST(Hcs, TwoCliquesJoinedByOneEdgeAreTwoClusters) {
  Graph g{10, {}};
  addClique(g, 0, 5);
  addClique(g, 5, 5);
  g.edges.emplace_back(4, 5);
  EXPECT_EQ(highlyConnectedSubgraphs(g), (Clusters{{0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}}));
}

TEST(Hcs, APathHasNoCluster) {
  Graph g{6, {}};
  for (int i = 0; i + 1 < 6; ++i) g.edges.emplace_back(i, i + 1);
  EXPECT_TRUE(highlyConnectedSubgraphs(g).empty());
}

TEST(Hcs, IsolatedAndLooselyAttachedNodesAreDropped) {
  // A 5-clique (0..4), isolated nodes 5 and 6, node 7 hanging off node 0,
  // and a separate triangle 8-9-10 (a cluster of its own component).
  Graph g{11, {}};
  addClique(g, 0, 5);
  g.edges.emplace_back(0, 7);
  addClique(g, 8, 3);
  EXPECT_EQ(highlyConnectedSubgraphs(g), (Clusters{{0, 1, 2, 3, 4}, {8, 9, 10}}));
}

TEST(Hcs, CliqueIsHighlyConnectedButACycleIsNot) {
  Graph triangle{3, {{0, 1}, {1, 2}, {2, 0}}};
  EXPECT_EQ(highlyConnectedSubgraphs(triangle), (Clusters{{0, 1, 2}}));
  // A 4-cycle: min cut 2, not > 4/2; its halves are single edges.
  Graph square{4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}};
  EXPECT_TRUE(highlyConnectedSubgraphs(square).empty());
}

TEST(Hcs, ExactlyHalfIsNotEnough) {
  // K_{3,3}: 6 nodes, min cut 3 = n/2, so not highly connected; every split
  // leaves a forest of stars and paths, which holds no cluster either.
  Graph g{6, {}};
  for (int a = 0; a < 3; ++a)
    for (int b = 3; b < 6; ++b) g.edges.emplace_back(a, b);
  EXPECT_TRUE(highlyConnectedSubgraphs(g).empty());
  // Adding one edge on each side (K_{3,3} plus 0-1 and 3-4) still leaves
  // node 2 with degree 3 = n/2.
  g.edges.emplace_back(0, 1);
  g.edges.emplace_back(3, 4);
  EXPECT_EQ(minimumCut(g).first, 3);
}

TEST(Hcs, MinimumCutOfTwoCliquesIsTheBridge) {
  Graph g{8, {}};
  addClique(g, 0, 4);
  addClique(g, 4, 4);
  g.edges.emplace_back(3, 4);
  const auto [cut, side] = minimumCut(g);
  EXPECT_EQ(cut, 1);
  const bool first = side == std::vector<int>{0, 1, 2, 3};
  const bool second = side == std::vector<int>{4, 5, 6, 7};
  EXPECT_TRUE(first || second);
}

TEST(Hcs, DuplicateEdgesAndLoopsAreIgnored) {
  Graph g{3, {{0, 1}, {1, 0}, {0, 1}, {1, 2}, {2, 0}, {2, 2}}};
  EXPECT_EQ(minimumCut(g).first, 2);
  EXPECT_EQ(highlyConnectedSubgraphs(g), (Clusters{{0, 1, 2}}));
}

TEST(Hcs, RejectsEdgesOutsideTheGraph) {
  EXPECT_THROW(highlyConnectedSubgraphs(Graph{2, {{0, 2}}}), Error);
  EXPECT_THROW(minimumCut(Graph{1, {}}), Error);
  EXPECT_TRUE(highlyConnectedSubgraphs(Graph{}).empty());
}

}  // namespace
}  // namespace fvp
