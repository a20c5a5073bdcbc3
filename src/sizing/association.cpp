#include <algorithm>
#include <fvp/core/error.hpp>
#include <fvp/sizing/association.hpp>
#include <map>

namespace fvp {

namespace {

int edgesWithin(const Graph& graph, int node, const std::vector<int>& cluster) {
  int count = 0;
  for (const auto& [a, b] : graph.edges) {
    const int other = a == node ? b : (b == node ? a : -1);
    if (other >= 0 && std::binary_search(cluster.begin(), cluster.end(), other)) ++count;
  }
  return count;
}

// At most one node per frame: the one with most edges inside the cluster,
// then the one nearest the cluster mean, then the first.
std::vector<int> onePerFrame(const std::vector<AssociationNode>& nodes, const Graph& graph,
                             const std::vector<int>& cluster) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int node : cluster) mean += nodes[node].position;
  mean /= static_cast<double>(cluster.size());
  std::map<int, int> best_of_frame;  // frame -> node
  for (int node : cluster) {
    const auto it = best_of_frame.find(nodes[node].frame);
    if (it == best_of_frame.end()) {
      best_of_frame[nodes[node].frame] = node;
      continue;
    }
    const int kept = it->second;
    const int edges_node = edgesWithin(graph, node, cluster);
    const int edges_kept = edgesWithin(graph, kept, cluster);
    const double d_node = (nodes[node].position - mean).norm();
    const double d_kept = (nodes[kept].position - mean).norm();
    if (edges_node > edges_kept || (edges_node == edges_kept && d_node < d_kept)) it->second = node;
  }
  std::vector<int> kept;
  for (const auto& entry : best_of_frame) kept.push_back(entry.second);
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

Graph associationGraph(const std::vector<AssociationNode>& nodes, double tau) {
  Graph graph;
  graph.node_count = static_cast<int>(nodes.size());
  const double tau2 = tau * tau;
  for (int i = 0; i < graph.node_count; ++i)
    for (int j = i + 1; j < graph.node_count; ++j)
      if (nodes[i].frame != nodes[j].frame &&
          (nodes[i].position - nodes[j].position).squaredNorm() < tau2)
        graph.edges.emplace_back(i, j);
  return graph;
}

std::vector<AssociationRow> associate(const std::vector<AssociationNode>& nodes,
                                      const AssociationOptions& options) {
  options.validate();
  std::vector<AssociationRow> rows;
  rows.reserve(nodes.size());
  for (const AssociationNode& node : nodes) rows.push_back({node.frame, node.detection, -1});

  const Graph graph = associationGraph(nodes, options.tau);
  int fruitlet = 0;
  for (const std::vector<int>& cluster : highlyConnectedSubgraphs(graph)) {
    const std::vector<int> kept = onePerFrame(nodes, graph, cluster);
    if (static_cast<int>(kept.size()) < options.min_cluster) continue;
    for (int node : kept) rows[node].fruitlet = fruitlet;
    ++fruitlet;
  }
  return rows;
}

}  // namespace fvp
