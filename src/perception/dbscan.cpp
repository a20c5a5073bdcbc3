// Grid DBSCAN: cells of edge eps/sqrt(3) have a diagonal of eps, so all points
// of one cell are neighbours of each other; a cell with min_samples points is
// all core, and clusters connect cell to cell (union-find) instead of point to
// point. Neighbours of a point lie in the 5x5x5 cells around its own.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fvp/core/error.hpp>
#include <fvp/perception/dbscan.hpp>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace fvp {
namespace {

struct Cell {
  std::int64_t key;
  Eigen::Vector3i index;
  int begin, end;  // range in the sorted point order
};

std::int64_t cellKey(const Eigen::Vector3i& c) {
  // 21 bits per axis: +-1 million cells, i.e. +-10 km at eps = 1 cm.
  constexpr std::int64_t kOffset = 1 << 20;
  return ((c.x() + kOffset) << 42) | ((c.y() + kOffset) << 21) | (c.z() + kOffset);
}

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

class Grid {
 public:
  Grid(const std::vector<Eigen::Vector3d>& points, double eps) : points_(points) {
    const double side = eps / std::sqrt(3.0);
    std::vector<std::pair<std::int64_t, int>> keyed(points.size());
    std::vector<Eigen::Vector3i> coords(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      coords[i] = (points[i] / side).array().floor().cast<int>();
      keyed[i] = {cellKey(coords[i]), static_cast<int>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    order_.resize(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      order_[i] = keyed[i].second;
      if (i == 0 || keyed[i].first != keyed[i - 1].first) {
        cells_.push_back({keyed[i].first, coords[keyed[i].second], static_cast<int>(i), 0});
        lookup_[keyed[i].first] = static_cast<int>(cells_.size()) - 1;
      }
      cells_.back().end = static_cast<int>(i) + 1;
    }
    cell_of_.resize(points.size());
    for (std::size_t c = 0; c < cells_.size(); ++c)
      for (int k = cells_[c].begin; k < cells_[c].end; ++k) cell_of_[order_[k]] = c;
    // Offsets whose nearest cell-to-cell distance is within eps.
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -2; dz <= 2; ++dz) {
          const auto gap = [](int d) { return std::max(std::abs(d) - 1, 0); };
          const int g2 = gap(dx) * gap(dx) + gap(dy) * gap(dy) + gap(dz) * gap(dz);
          if (g2 <= 3) offsets_.emplace_back(dx, dy, dz);
        }
  }

  int cellCount() const { return static_cast<int>(cells_.size()); }
  const Cell& cell(int c) const { return cells_[c]; }
  int cellOf(int point) const { return cell_of_[point]; }
  int pointAt(int k) const { return order_[k]; }

  /// Indices of the non-empty cells that may hold neighbours of cell c
  /// (c included).
  std::vector<int> neighbourCells(int c) const {
    std::vector<int> result;
    for (const auto& offset : offsets_) {
      const auto it = lookup_.find(cellKey(cells_[c].index + offset));
      if (it != lookup_.end()) result.push_back(it->second);
    }
    return result;
  }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  std::vector<Cell> cells_;
  std::vector<int> order_;
  std::vector<int> cell_of_;
  std::unordered_map<std::int64_t, int> lookup_;
  std::vector<Eigen::Vector3i> offsets_;
};

}  // namespace

std::vector<int> dbscan(const std::vector<Eigen::Vector3d>& points, double eps, int min_samples) {
  if (!(eps > 0)) throw Error("dbscan: eps must be positive");
  const int n = static_cast<int>(points.size());
  std::vector<int> labels(n, kDbscanNoise);
  if (n == 0) return labels;
  const double eps2 = eps * eps;
  const Grid grid(points, eps);
  const int cells = grid.cellCount();
  std::vector<std::vector<int>> neighbours(cells);
  for (int c = 0; c < cells; ++c) neighbours[c] = grid.neighbourCells(c);

  // Core points.
  std::vector<char> core(n, 0);
  for (int c = 0; c < cells; ++c) {
    const Cell& cell = grid.cell(c);
    const int own = cell.end - cell.begin;
    for (int k = cell.begin; k < cell.end; ++k) {
      const int p = grid.pointAt(k);
      int count = own;
      for (int nc : neighbours[c]) {
        if (count >= min_samples) break;
        if (nc == c) continue;
        const Cell& other = grid.cell(nc);
        for (int m = other.begin; m < other.end && count < min_samples; ++m)
          if ((points[grid.pointAt(m)] - points[p]).squaredNorm() <= eps2) ++count;
      }
      core[p] = count >= min_samples;
    }
  }

  // Cells joined when a core point of one is within eps of a core point of the
  // other (cells holding a core point are joined to themselves trivially).
  DisjointSets sets(cells);
  for (int c = 0; c < cells; ++c) {
    const Cell& cell = grid.cell(c);
    for (int nc : neighbours[c]) {
      if (nc <= c || sets.find(nc) == sets.find(c)) continue;
      const Cell& other = grid.cell(nc);
      bool joined = false;
      for (int k = cell.begin; k < cell.end && !joined; ++k) {
        const int p = grid.pointAt(k);
        if (!core[p]) continue;
        for (int m = other.begin; m < other.end && !joined; ++m) {
          const int q = grid.pointAt(m);
          joined = core[q] && (points[p] - points[q]).squaredNorm() <= eps2;
        }
      }
      if (joined) sets.unite(c, nc);
    }
  }

  // Number clusters by their first core point; border points join their
  // nearest core point's cluster.
  std::unordered_map<int, int> cluster_of_root;
  for (int p = 0; p < n; ++p) {
    if (!core[p]) continue;
    const int root = sets.find(grid.cellOf(p));
    const auto it = cluster_of_root.emplace(root, static_cast<int>(cluster_of_root.size())).first;
    labels[p] = it->second;
  }
  for (int p = 0; p < n; ++p) {
    if (core[p]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int nc : neighbours[grid.cellOf(p)]) {
      const Cell& other = grid.cell(nc);
      for (int m = other.begin; m < other.end; ++m) {
        const int q = grid.pointAt(m);
        const double d2 = (points[p] - points[q]).squaredNorm();
        if (core[q] && d2 <= eps2 && d2 < best) {
          best = d2;
          labels[p] = labels[q];
        }
      }
    }
  }
  return labels;
}

}  // namespace fvp
