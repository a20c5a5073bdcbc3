#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fvp/sizing/partial_fit.hpp>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace fvp {

namespace {

int labelAt(const cv::Mat& labels, int row, int col) {
  return labels.depth() == CV_16U ? labels.at<std::uint16_t>(row, col)
                                  : labels.at<std::uint8_t>(row, col);
}

bool validDisparity(float d) { return std::isfinite(d) && d > 0; }

// Whether pixel (row, col), near outline point of disparity `own`, hides
// the fruitlet there.
bool occludes(const cv::Mat& labels, const cv::Mat& disparity, int detection, int row, int col,
              double own, double nearer_fraction) {
  if (row < 0 || col < 0 || row >= labels.rows || col >= labels.cols)
    return true;  // cut by the frame
  const int label = labelAt(labels, row, col);
  if (label == detection) return false;
  const float d = disparity.at<float>(row, col);
  if (validDisparity(d) && d > own * (1 + nearer_fraction)) return true;
  // Another fruitlet's mask hides this one unless it is clearly behind.
  return label != 0 && !(validDisparity(d) && d < own * (1 - nearer_fraction));
}

// Centre x, y, the semi-axes along the box's width and height, and the
// box's angle in radians.
using Parameters = Eigen::Matrix<double, 5, 1>;

// Distance from a point to the ellipse along the ray from its centre.
double radialResidual(const Parameters& p, const cv::Point2f& point) {
  const double c = std::cos(p[4]), s = std::sin(p[4]);
  const double dx = point.x - p[0], dy = point.y - p[1];
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  const double q = std::sqrt((u / p[2]) * (u / p[2]) + (v / p[3]) * (v / p[3]));
  return q > 0 ? std::hypot(u, v) * (1 - 1 / q) : -std::min(p[2], p[3]);
}

struct Linearised {
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;  // by central differences
};

Linearised linearise(const Parameters& p, const std::vector<cv::Point2f>& points) {
  const int n = static_cast<int>(points.size());
  Linearised l{Eigen::VectorXd(n), Eigen::MatrixXd(n, 5)};
  for (int i = 0; i < n; ++i) {
    l.residuals[i] = radialResidual(p, points[i]);
    for (int k = 0; k < 5; ++k) {
      const double h = k == 4 ? 1e-5 : 1e-4;
      Parameters plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      l.jacobian(i, k) =
          (radialResidual(plus, points[i]) - radialResidual(minus, points[i])) / (2 * h);
    }
  }
  return l;
}

// The geometric fit from the direct (algebraic) one: on an arc an algebraic
// fit comes out small (a 7 mm fruitlet 40 % hidden, 6-8 % under), the least
// squares of the radial distances does not. Levenberg-Marquardt.
Parameters refineGeometric(Parameters p, const std::vector<cv::Point2f>& points) {
  double damping = 1e-3;
  Linearised l = linearise(p, points);
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, 5, 5> normal = l.jacobian.transpose() * l.jacobian;
    normal.diagonal() *= 1 + damping;
    const Parameters step = normal.ldlt().solve(-l.jacobian.transpose() * l.residuals);
    const Parameters next = p + step;
    if (!(next[2] > 0 && next[3] > 0)) {
      damping *= 10;
      continue;
    }
    const Linearised at_next = linearise(next, points);
    if (at_next.residuals.squaredNorm() < l.residuals.squaredNorm()) {
      p = next;
      l = at_next;
      damping /= 10;
      if (step.norm() < 1e-6) break;
    } else {
      damping *= 10;
    }
  }
  return p;
}

// Standard error of the full minor axis: sigma^2 (J^T J)^-1 of the radial
// residuals. Infinite when the points do not fix the ellipse.
double minorAxisError(const Parameters& p, const std::vector<cv::Point2f>& points) {
  const int n = static_cast<int>(points.size());
  if (n <= 5) return std::numeric_limits<double>::infinity();
  const Linearised l = linearise(p, points);
  const double sigma2 = l.residuals.squaredNorm() / (n - 5);
  const Eigen::Matrix<double, 5, 5> normal = l.jacobian.transpose() * l.jacobian;
  Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(normal);
  if (!lu.isInvertible()) return std::numeric_limits<double>::infinity();
  const int minor = p[2] <= p[3] ? 2 : 3;
  return 2 * std::sqrt(sigma2 * lu.inverse()(minor, minor));
}

}  // namespace

std::vector<cv::Point2f> freeOutline(const cv::Mat& labels, const cv::Mat& disparity, int detection,
                                     double mask_disparity, const std::vector<cv::Point2f>& outline,
                                     const PartialFitOptions& options) {
  options.validate();
  const int radius = options.occlusion_radius_px;
  std::vector<cv::Point2f> free;
  for (const cv::Point2f& point : outline) {
    const int row = static_cast<int>(std::lround(point.y)),
              col = static_cast<int>(std::lround(point.x));
    const float d = disparity.at<float>(row, col);
    const double own = validDisparity(d) ? d : mask_disparity;
    bool hidden = false;
    for (int dr = -radius; dr <= radius && !hidden; ++dr)
      for (int dc = -radius; dc <= radius && !hidden; ++dc)
        if (dr * dr + dc * dc <= radius * radius)
          hidden = occludes(labels, disparity, detection, row + dr, col + dc, own,
                            options.nearer_fraction);
    if (!hidden) free.push_back(point);
  }
  return free;
}

std::optional<PartialFit> fitFreeOutline(const std::vector<cv::Point2f>& free_points,
                                         std::size_t outline_points,
                                         const PartialFitOptions& options) {
  if (free_points.size() < 5 ||
      static_cast<double>(free_points.size()) < options.min_free * outline_points)
    return std::nullopt;
  // On every free boundary point, not their hull: the hull of an arc's
  // pixel centres keeps few points, and its fit wanders with where they fall
  // (a 7 mm fruitlet 40 % hidden: -6 to -8 %, against -2 to -6 % before the
  // edge correction).
  const cv::RotatedRect box = cv::fitEllipseDirect(free_points);
  if (!(box.size.width > 0 && box.size.height > 0)) return std::nullopt;
  Parameters p;
  p << box.center.x, box.center.y, box.size.width / 2.0, box.size.height / 2.0,
      box.angle * M_PI / 180.0;
  p = refineGeometric(p, free_points);
  PartialFit fit;
  fit.major_px = 2 * std::max(p[2], p[3]) + options.edge_px;
  fit.minor_px = 2 * std::min(p[2], p[3]) + options.edge_px;
  fit.minor_se_px = minorAxisError(p, free_points);
  fit.free_points = static_cast<int>(free_points.size());
  if (!std::isfinite(fit.minor_px) || !std::isfinite(fit.minor_se_px)) return std::nullopt;
  return fit;
}

}  // namespace fvp
