#pragma once
// Highly Connected Subgraph clustering (Hartuv & Shamir 2000): a graph is a
// cluster when its minimum cut has more than n/2 edges; otherwise the minimum
// cut (Stoer-Wagner) splits it and each side is clustered in turn.
// Disconnected graphs are split into their components first.

#include <utility>
#include <vector>

namespace fvp {

/// Undirected, unweighted graph on nodes 0..node_count-1.
struct Graph {
  int node_count = 0;
  std::vector<std::pair<int, int>> edges;  // duplicates and self-loops are ignored
};

/// The highly connected subgraphs of `graph`, each sorted ascending, ordered
/// by their smallest node. Nodes in no cluster (at least every component of
/// one or two nodes) are left out. Throws fvp::Error for an edge naming a node
/// outside the graph.
std::vector<std::vector<int>> highlyConnectedSubgraphs(const Graph& graph);

/// Size of a minimum edge cut of a connected graph on >= 2 nodes, and one side
/// of it (the nodes of one part, ascending), by Boost.Graph's Stoer-Wagner.
std::pair<int, std::vector<int>> minimumCut(const Graph& graph);

}  // namespace fvp
