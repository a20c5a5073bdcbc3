#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/one_bit_color_map.hpp>
#include <boost/graph/stoer_wagner_min_cut.hpp>
#include <fvp/core/error.hpp>
#include <fvp/sizing/hcs.hpp>
#include <set>
#include <string>

namespace fvp {

namespace {

using BoostGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, int>>;

// The simple graph (no loops, no duplicate edges) as sorted adjacency sets.
std::vector<std::set<int>> adjacency(const Graph& graph) {
  std::vector<std::set<int>> neighbours(graph.node_count);
  for (const auto& [a, b] : graph.edges) {
    if (a < 0 || b < 0 || a >= graph.node_count || b >= graph.node_count)
      throw Error("HCS: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                  ") names a node outside the graph of " + std::to_string(graph.node_count));
    if (a == b) continue;
    neighbours[a].insert(b);
    neighbours[b].insert(a);
  }
  return neighbours;
}

// The subgraph induced by `nodes` (ascending ids into `neighbours`), renumbered 0..n-1.
Graph induced(const std::vector<std::set<int>>& neighbours, const std::vector<int>& nodes) {
  Graph sub;
  sub.node_count = static_cast<int>(nodes.size());
  for (int i = 0; i < sub.node_count; ++i) {
    for (int other : neighbours[nodes[i]]) {
      const auto it = std::lower_bound(nodes.begin(), nodes.end(), other);
      if (it == nodes.end() || *it != other) continue;
      const int j = static_cast<int>(it - nodes.begin());
      if (i < j) sub.edges.emplace_back(i, j);
    }
  }
  return sub;
}

std::vector<std::vector<int>> components(const std::vector<std::set<int>>& neighbours) {
  const int n = static_cast<int>(neighbours.size());
  std::vector<int> component(n, -1);
  std::vector<std::vector<int>> result;
  for (int start = 0; start < n; ++start) {
    if (component[start] >= 0) continue;
    std::vector<int> members{start}, stack{start};
    component[start] = static_cast<int>(result.size());
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      for (int next : neighbours[node]) {
        if (component[next] >= 0) continue;
        component[next] = component[start];
        members.push_back(next);
        stack.push_back(next);
      }
    }
    std::sort(members.begin(), members.end());
    result.push_back(std::move(members));
  }
  return result;
}

// HCS on a connected graph; clusters are appended as ids of `graph`.
void clusterConnected(const Graph& graph, std::vector<std::vector<int>>& clusters);

// HCS on any graph: each component on its own (a component of one or two
// nodes can never be highly connected: its cut has at most n/2 edges).
void clusterAny(const Graph& graph, std::vector<std::vector<int>>& clusters) {
  const std::vector<std::set<int>> neighbours = adjacency(graph);
  for (const std::vector<int>& members : components(neighbours)) {
    if (members.size() < 3) continue;
    std::vector<std::vector<int>> sub_clusters;
    clusterConnected(induced(neighbours, members), sub_clusters);
    for (std::vector<int>& cluster : sub_clusters) {
      for (int& node : cluster) node = members[node];
      clusters.push_back(std::move(cluster));
    }
  }
}

void clusterConnected(const Graph& graph, std::vector<std::vector<int>>& clusters) {
  const auto [cut, side] = minimumCut(graph);
  if (2 * cut > graph.node_count) {  // highly connected: cut > n/2
    std::vector<int> all(graph.node_count);
    for (int i = 0; i < graph.node_count; ++i) all[i] = i;
    clusters.push_back(std::move(all));
    return;
  }
  // Remove the cut and cluster both sides (clusterAny re-splits them into
  // components, so a side need not be connected).
  std::vector<bool> in_side(graph.node_count, false);
  for (int node : side) in_side[node] = true;
  Graph uncut{graph.node_count, {}};
  for (const auto& [a, b] : graph.edges)
    if (in_side[a] == in_side[b]) uncut.edges.emplace_back(a, b);
  clusterAny(uncut, clusters);
}

}  // namespace

std::pair<int, std::vector<int>> minimumCut(const Graph& graph) {
  if (graph.node_count < 2) throw Error("HCS: a minimum cut needs at least two nodes");
  const std::vector<std::set<int>> neighbours = adjacency(graph);
  BoostGraph g(graph.node_count);
  for (int a = 0; a < graph.node_count; ++a)
    for (int b : neighbours[a])
      if (a < b) boost::add_edge(a, b, 1, g);
  auto parity =
      boost::make_one_bit_color_map(boost::num_vertices(g), boost::get(boost::vertex_index, g));
  const int cut =
      boost::stoer_wagner_min_cut(g, boost::get(boost::edge_weight, g), boost::parity_map(parity));
  std::vector<int> side;
  for (int v = 0; v < graph.node_count; ++v)
    if (boost::get(parity, v)) side.push_back(v);
  return {cut, side};
}

std::vector<std::vector<int>> highlyConnectedSubgraphs(const Graph& graph) {
  std::vector<std::vector<int>> clusters;
  clusterAny(graph, clusters);
  for (std::vector<int>& cluster : clusters) std::sort(cluster.begin(), cluster.end());
  std::sort(
      clusters.begin(), clusters.end(),
      [](const std::vector<int>& a, const std::vector<int>& b) { return a.front() < b.front(); });
  return clusters;
}

}  // namespace fvp
