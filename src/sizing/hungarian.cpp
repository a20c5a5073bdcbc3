#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/hungarian.hpp>
#include <limits>

namespace fvp {

namespace {

// Kuhn-Munkres with row/column potentials and shortest augmenting paths, for
// n <= m (rows <= columns): O(n^2 m). Returns the column of each row.
std::vector<int> assignRows(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based with a virtual column 0, as in the classic formulation.
  std::vector<double> u(n + 1, 0), v(m + 1, 0);
  std::vector<int> row_of(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> min_to(m + 1, inf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = row_of[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_to[j]) {
          min_to[j] = reduced;
          way[j] = j0;
        }
        if (min_to[j] < delta) {
          delta = min_to[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          min_to[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {  // augment along the path back to the virtual column
      const int j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column_of(n, -1);
  for (int j = 1; j <= m; ++j)
    if (row_of[j] > 0) column_of[row_of[j] - 1] = j - 1;
  return column_of;
}

}  // namespace

std::vector<int> minimumCostAssignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw Error("assignment: costs must be finite");
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  if (cost.rows() <= cost.cols()) return assignRows(cost);
  // More rows than columns: assign the columns to rows on the transpose.
  const std::vector<int> row_of_column = assignRows(cost.transpose());
  std::vector<int> column_of(cost.rows(), -1);
  for (std::size_t j = 0; j < row_of_column.size(); ++j)
    column_of[row_of_column[j]] = static_cast<int>(j);
  return column_of;
}

}  // namespace fvp
