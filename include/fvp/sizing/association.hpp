#pragma once
// Association of detections across frames (docs/design.md#association):
// nodes are registered centroids, an edge joins two nodes of
// different frames closer than tau, and each highly connected subgraph is one
// fruitlet.

#include <Eigen/Core>
#include <fvp/core/option_check.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/sizing/hcs.hpp>
#include <vector>

namespace fvp {

struct AssociationNode {
  int frame = 0;
  int detection = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // registered, world frame
};

struct AssociationOptions {
  double tau = 0.007;   // edge when distance < tau, metres
  int min_cluster = 3;  // clusters with fewer nodes (after the one-per-frame rule) are dropped

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void AssociationOptions::validate() const {
  requireOption("AssociationOptions", "tau", tau, Range::positive(1));
  requireOption("AssociationOptions", "min_cluster", min_cluster, Range::closed(1, 100000));
}

/// The graph of the nodes (node i = nodes[i]).
Graph associationGraph(const std::vector<AssociationNode>& nodes, double tau);

/// One row per node, in the order of `nodes`: fruitlet 0, 1, ... for the
/// clusters (numbered by their first node), -1 for dropped nodes. Within a
/// cluster, when several nodes come from one frame only the one with most
/// edges inside the cluster is kept (ties: the one nearest the cluster mean,
/// then the first).
std::vector<AssociationRow> associate(const std::vector<AssociationNode>& nodes,
                                      const AssociationOptions& options = {});

}  // namespace fvp
