#include <gtest/gtest.h>

#include <cmath>
#include <fvp/sizing/ellipse.hpp>
#include <fvp/sizing/final_sizes.hpp>

#include "ray_cast_views.hpp"

namespace fvp {
namespace {

using testing::Ellipsoid;
using testing::Leaf;
using testing::rayCast;
using testing::RayCastView;

// The field camera's focal length and baseline on a small image.
StereoCamera smallCamera() {
  const StereoCamera field = StereoCamera::fieldDefault();
  return StereoCamera(field.fx(), field.fy(), 99.5, 79.5, 200, 160, field.baseline());
}

// An apple fruitlet: diameter `diameter_mm`, 1.15 times as long along an
// axis in the image plane at `tilt` from the image y axis.
Ellipsoid fruitlet(const Eigen::Vector3d& centre, double diameter_mm, double tilt = 0.4) {
  const double r = diameter_mm / 2000.0;
  Ellipsoid e{centre, Eigen::Vector3d(r, r, 1.15 * r)};
  e.axes = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
           Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return e;
}

int pixelsOf(const cv::Mat& labels, int label) {
  cv::Mat is_label;
  cv::compare(labels, cv::Scalar(label), is_label, cv::CMP_EQ);
  return cv::countNonZero(is_label);
}

EllipseRow sizedView(const StereoCamera& camera, const RayCastView& view, int frame) {
  std::optional<EllipseRow> row =
      fitDetectionEllipse(view.labels, view.disparity, 1, camera.baseline());
  EXPECT_TRUE(row);
  row->frame = frame;
  return *row;
}

// A leaf edge of direction `angle` at the fruitlet's front, placed by
// bisection so that it hides `occlusion` of the fruitlet's pixels.
RayCastView occludedView(const StereoCamera& camera, const Ellipsoid& e, double angle,
                         double occlusion) {
  const int whole = pixelsOf(rayCast(camera, {e}).labels, 1);
  Leaf leaf;
  leaf.depth = e.centre.z() - 0.012;
  leaf.normal = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  const double centre = leaf.normal.dot(e.centre.head<2>()) * leaf.depth / e.centre.z();
  double low = centre - 0.01, high = centre + 0.01;  // all hidden .. none hidden
  for (int i = 0; i < 20; ++i) {
    leaf.offset = 0.5 * (low + high);
    const int visible = pixelsOf(rayCast(camera, {e}, leaf).labels, 1);
    (visible < (1 - occlusion) * whole ? low : high) = leaf.offset;
  }
  return rayCast(camera, {e}, leaf);
}

// One whole view of a bigger neighbour joins an 8 mm fruitlet's association
// among its own whole views (and a partial one): the largest view would be
// the neighbour's, 25 % oversize; the size must stay within 3 %.
TEST(RobustSize, AWholeViewOfABiggerNeighbourDoesNotSetTheSize) {
  const StereoCamera camera = smallCamera();
  std::vector<EllipseRow> ellipses;
  const double depths[] = {0.40, 0.43, 0.46, 0.50};
  for (int frame = 0; frame < 4; ++frame) {
    const Eigen::Vector3d centre(0.002 * frame - 0.003, 0.001 * frame - 0.002, depths[frame]);
    ellipses.push_back(
        sizedView(camera, rayCast(camera, {fruitlet(centre, 8.0, 0.3 * frame)}), frame));
  }
  ellipses.push_back(
      sizedView(camera, occludedView(camera, fruitlet({0, 0, 0.45}, 8.0), 0.5, 0.3), 4));
  ellipses.push_back(sizedView(camera, rayCast(camera, {fruitlet({0.001, 0, 0.44}, 10.0)}), 5));
  const auto sizesOf = [&](int own_views, const FinalSizeOptions& options) {
    std::vector<AssociationRow> associations;
    std::vector<EllipseRow> views;
    for (const EllipseRow& e : ellipses)
      if (e.frame >= 4 || e.frame < own_views) {
        associations.push_back({e.frame, 1, 0});
        views.push_back(e);
      }
    return finalSizes(associations,
                      std::vector<Eigen::Vector3d>(associations.size(), Eigen::Vector3d::Zero()),
                      views, options);
  };
  FinalSizeOptions largest;
  largest.outlier_mads = 0;
  EXPECT_GT(sizesOf(4, largest).at(0).size_mm, 1.2 * 8.0);  // the neighbour sets it
  for (int own_views : {2, 3, 4}) {
    const std::vector<SizeRow> sizes = sizesOf(own_views, {});
    ASSERT_EQ(sizes.size(), 1u);
    EXPECT_NEAR(sizes[0].size_mm, 8.0, 0.03 * 8.0) << own_views << " whole views of its own";
    EXPECT_NE(sizes[0].frame, 5);
    EXPECT_FALSE(sizes[0].partial);
    EXPECT_GT(sizes[0].se_mm, 0);
    EXPECT_LT(sizes[0].se_mm, 0.03 * 8.0);
  }
}

// Ellipsoids cut by a straight leaf edge at 20-40 % occlusion, edges of
// several directions: the fit to the outline that is not the leaf's edge
// sizes them within 5 %.
TEST(PartialSize, EllipsoidsCutByALeafEdgeAreSizedWithinFivePercent) {
  const StereoCamera camera = smallCamera();
  int cases = 0, within_two_se = 0;
  for (double diameter_mm : {7.0, 10.0}) {
    for (double occlusion : {0.2, 0.3, 0.4}) {
      std::vector<EllipseRow> views;
      std::vector<AssociationRow> associations;
      for (double angle : {0.0, 1.1, 2.4, 4.0}) {
        const Ellipsoid e = fruitlet({0.003, -0.002, 0.45}, diameter_mm, angle);
        const RayCastView view = occludedView(camera, e, angle + 0.7, occlusion);
        EXPECT_NEAR(1 - pixelsOf(view.labels, 1) / double(pixelsOf(rayCast(camera, {e}).labels, 1)),
                    occlusion, 0.01);
        const EllipseRow row = sizedView(camera, view, static_cast<int>(views.size()));
        ASSERT_TRUE(std::isfinite(row.partial_mm)) << occlusion << " " << angle;
        EXPECT_NEAR(row.partial_mm, diameter_mm, 0.05 * diameter_mm)
            << "hull fit " << row.size_mm << ", se " << row.partial_se_mm << ": " << diameter_mm
            << " mm, " << 100 * occlusion << " % hidden, edge " << angle;
        ++cases;
        within_two_se += std::abs(row.partial_mm - diameter_mm) <= 2 * row.partial_se_mm;
        views.push_back(row);
        associations.push_back({row.frame, 1, 0});
      }
      const std::vector<SizeRow> sizes = finalSizes(
          associations, std::vector<Eigen::Vector3d>(associations.size(), Eigen::Vector3d::Zero()),
          views);
      ASSERT_EQ(sizes.size(), 1u);
      EXPECT_TRUE(sizes[0].partial);
      EXPECT_NEAR(sizes[0].size_mm, diameter_mm, 0.05 * diameter_mm);
      EXPECT_GT(sizes[0].se_mm, 0);
    }
  }
  std::cout << within_two_se << " of " << cases << " partial sizes within 2 SE of the truth\n";
}

// Two fruitlets overlapping in the image: the outline of the far one next to
// the near one is an occlusion edge, the near one's outline is all free.
TEST(PartialFit, OutlineNextToANearerFruitletIsAnOcclusionEdge) {
  const StereoCamera camera = smallCamera();
  const Eigen::Vector3d near_centre(0.004, 0, 0.42), far_centre(-0.003, 0, 0.46);
  const double radius = 0.004;
  const RayCastView view =
      rayCast(camera, {Ellipsoid{far_centre, Eigen::Vector3d::Constant(radius)},
                       Ellipsoid{near_centre, Eigen::Vector3d::Constant(radius)}});
  const cv::Point2d near_px(camera.cx() + camera.fx() * near_centre.x() / near_centre.z(),
                            camera.cy());
  const double near_radius_px = camera.fx() * radius / near_centre.z();
  const std::vector<cv::Point2f> far_outline = maskOutline(view.labels, 1);
  const std::vector<cv::Point2f> far_free = freeOutline(
      view.labels, view.disparity, 1, camera.disparityFromDepth(far_centre.z()), far_outline);
  EXPECT_LT(far_free.size(), far_outline.size());
  for (const cv::Point2f& p : far_outline) {
    const double distance = std::hypot(p.x - near_px.x, p.y - near_px.y);
    const bool free = std::find(far_free.begin(), far_free.end(), p) != far_free.end();
    if (distance < near_radius_px + 1.5) {
      EXPECT_FALSE(free) << p;
    }
    if (distance > near_radius_px + 3.5) {
      EXPECT_TRUE(free) << p;
    }
  }
  const std::vector<cv::Point2f> near_outline = maskOutline(view.labels, 2);
  EXPECT_EQ(freeOutline(view.labels, view.disparity, 2, camera.disparityFromDepth(near_centre.z()),
                        near_outline)
                .size(),
            near_outline.size());
}

}  // namespace
}  // namespace fvp
