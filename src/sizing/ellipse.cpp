#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/ellipse.hpp>
#include <opencv2/imgproc.hpp>

namespace fvp {

namespace {

void checkLabels(const cv::Mat& labels) {
  if (labels.type() != CV_16UC1 && labels.type() != CV_8UC1)
    throw Error("ellipse: mask must be CV_16UC1 or CV_8UC1");
}

bool isDetection(const cv::Mat& labels, int row, int col, int detection) {
  if (row < 0 || col < 0 || row >= labels.rows || col >= labels.cols) return false;
  const int label = labels.depth() == CV_16U ? labels.at<std::uint16_t>(row, col)
                                             : labels.at<std::uint8_t>(row, col);
  return label == detection;
}

int pixelCount(const cv::Mat& labels, int detection) {
  int count = 0;
  for (int row = 0; row < labels.rows; ++row)
    for (int col = 0; col < labels.cols; ++col) count += isDetection(labels, row, col, detection);
  return count;
}

// The full axes of the ellipse, the larger first, and the angle of the major
// axis from the image x axis in [0, 180) degrees.
EllipseRow ellipseRow(const cv::RotatedRect& box) {
  EllipseRow row;
  row.cx = box.center.x;
  row.cy = box.center.y;
  const bool width_major = box.size.width >= box.size.height;
  row.major_px = width_major ? box.size.width : box.size.height;
  row.minor_px = width_major ? box.size.height : box.size.width;
  double angle = width_major ? box.angle : box.angle + 90.0;
  angle = std::fmod(angle, 180.0);
  row.angle_deg = angle < 0 ? angle + 180.0 : angle;
  return row;
}

}  // namespace

std::vector<cv::Point2f> maskOutline(const cv::Mat& labels, int detection) {
  checkLabels(labels);
  static const int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<cv::Point2f> points;
  for (int row = 0; row < labels.rows; ++row) {
    for (int col = 0; col < labels.cols; ++col) {
      if (!isDetection(labels, row, col, detection)) continue;
      // Interior pixels never bound the hull, so only boundary pixels are kept.
      for (const auto& step : kSteps) {
        if (isDetection(labels, row + step[1], col + step[0], detection)) continue;
        points.emplace_back(static_cast<float>(col), static_cast<float>(row));
        break;
      }
    }
  }
  return points;
}

double maskDisparity(const cv::Mat& labels, const cv::Mat& disparity, int detection,
                     DisparityStatistic statistic) {
  checkLabels(labels);
  if (disparity.type() != CV_32FC1 || disparity.size() != labels.size())
    throw Error("ellipse: disparity must be CV_32FC1 of the mask's size");
  std::vector<float> values;
  for (int row = 0; row < labels.rows; ++row) {
    const float* d = disparity.ptr<float>(row);
    for (int col = 0; col < labels.cols; ++col)
      if (isDetection(labels, row, col, detection) && std::isfinite(d[col]) && d[col] > 0)
        values.push_back(d[col]);
  }
  if (values.empty()) return 0;
  if (statistic == DisparityStatistic::Maximum)
    return *std::max_element(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

std::optional<EllipseRow> fitDetectionEllipse(const cv::Mat& labels, const cv::Mat& disparity,
                                              int detection, double baseline,
                                              const EllipseOptions& options) {
  options.validate();
  if (!(baseline > 0)) throw Error("ellipse: baseline must be > 0");
  if (detection <= 0) throw Error("ellipse: detection labels start at 1");
  checkLabels(labels);
  if (disparity.type() != CV_32FC1 || disparity.size() != labels.size())
    throw Error("ellipse: disparity must be CV_32FC1 of the mask's size");
  // Work on the detection's bounding box (plus a one-pixel margin, so that
  // the outline sees background on every side).
  cv::Mat is_detection;
  cv::compare(labels, cv::Scalar(detection), is_detection, cv::CMP_EQ);
  const cv::Rect box = cv::boundingRect(is_detection);
  if (box.area() == 0) return std::nullopt;
  const cv::Rect roi =
      (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, labels.cols, labels.rows);
  const cv::Mat crop_labels = labels(roi), crop_disparity = disparity(roi);

  const int pixels = pixelCount(crop_labels, detection);
  if (pixels < std::max(options.min_pixels, 1)) return std::nullopt;
  const double d = maskDisparity(crop_labels, crop_disparity, detection, options.disparity);
  if (d <= 0) return std::nullopt;

  std::vector<cv::Point2f> outline = maskOutline(crop_labels, detection);
  for (cv::Point2f& p : outline)
    p += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  std::vector<cv::Point2f> hull;
  cv::convexHull(outline, hull);
  // fitEllipse needs five points; a hull with fewer (a thin sliver) is fitted
  // on the whole outline instead.
  const std::vector<cv::Point2f>& fit_points = hull.size() >= 5 ? hull : outline;
  if (fit_points.size() < 5) return std::nullopt;
  EllipseRow row = ellipseRow(cv::fitEllipse(fit_points));
  if (!std::isfinite(row.minor_px) || row.minor_px <= 0) return std::nullopt;
  row.major_px += options.edge_px;
  row.minor_px += options.edge_px;
  row.detection = detection;
  row.disparity_px = d;
  row.size_mm = 1000.0 * baseline * row.minor_px / d;
  row.fill = pixels / (M_PI / 4 * row.major_px * row.minor_px);
  const std::optional<PartialFit> partial =
      fitFreeOutline(freeOutline(labels, disparity, detection, d, outline, options.partial),
                     outline.size(), options.partial);
  if (partial) {
    row.partial_mm = 1000.0 * baseline * partial->minor_px / d;
    row.partial_se_mm = 1000.0 * baseline * partial->minor_se_px / d;
  }
  return row;
}

}  // namespace fvp
