#pragma once
// DBSCAN (Ester et al. 1996) on 3D points, with a uniform grid so that it
// stays fast on tens of thousands of points.

#include <Eigen/Core>
#include <vector>

namespace fvp {

constexpr int kDbscanNoise = -1;

/// Cluster labels 0..k-1 (numbered in order of each cluster's first core
/// point), or kDbscanNoise. A point is a core point when at least
/// `min_samples` points, itself included, lie within `eps` of it (the
/// scikit-learn convention the reference code used); clusters are the
/// connected components of core points under the eps-neighbour relation, and
/// a non-core point within eps of a core point joins the cluster of its
/// nearest core point (plain DBSCAN leaves that choice to visiting order).
std::vector<int> dbscan(const std::vector<Eigen::Vector3d>& points, double eps, int min_samples);

}  // namespace fvp
