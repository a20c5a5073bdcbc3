#pragma once
// Minimum-cost assignment (Kuhn-Munkres with potentials, O(n^2 m)).

#include <Eigen/Core>
#include <vector>

namespace fvp {

/// For a rows x cols cost matrix, the column assigned to each row (-1 for the
/// rows left over when rows > cols) such that every column is used at most
/// once, min(rows, cols) rows are assigned, and the total cost is minimal.
/// Costs must be finite (fvp::Error otherwise).
std::vector<int> minimumCostAssignment(const Eigen::MatrixXd& cost);

}  // namespace fvp
