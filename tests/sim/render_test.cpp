// The renderer against analytic truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fvp/sim/renderer.hpp>

#include "sim_test_support.hpp"

namespace fvp::sim {
namespace {

using Eigen::Vector3d;
using test::croppedCamera;

RenderOptions exact() {
  RenderOptions o;
  o.wind = false;
  o.noise = false;
  o.truth = true;
  return o;
}

// For a fruitlet displaced by `offset`: the pixel nearest its projected
// centre must carry its id and the depth of the analytic intersection.
void expectCentreDepth(const StereoFrame& frame, const StereoCamera& camera, const Pose& pose,
                       const Fruitlet& f, const Vector3d& offset, int* checked, double* worst) {
  const Vector3d c = pose.inverse() * (f.center + offset);
  if (c.z() <= 0) return;
  const Eigen::Vector2d uv = camera.project(c);
  const int u = int(std::lround(uv.x())), v = int(std::lround(uv.y()));
  if (u < 0 || v < 0 || u >= camera.width() || v >= camera.height()) return;
  if (frame.instances.at<std::uint16_t>(v, u) != f.id + 1) return;  // occluded there
  const Vector3d ray_camera = camera.ray(u, v);
  const auto t = test::rayEllipsoid(pose.translation(), pose.linear() * ray_camera,
                                    f.center + offset, f.axes(), f.radii);
  ASSERT_TRUE(t.has_value()) << "pixel labelled fruitlet " << f.id << " but the ray misses it";
  const double error = std::abs(frame.depth.at<float>(v, u) - *t * ray_camera.z());
  *worst = std::max(*worst, error);
  EXPECT_LT(error, 1e-4) << "fruitlet " << f.id;
  EXPECT_NEAR(frame.disparity.at<float>(v, u),
              camera.fx() * camera.baseline() / (*t * ray_camera.z()), 1e-3);
  ++*checked;
}

TEST(SimRender, CentreDepthAndInstanceMatchTheAnalyticIntersection) {
  const Vector3d base(0.0, 0.0, 1.2);
  Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 0.5).normalized()));
  const Scene scene = test::bareScene({
      test::makeFruitlet(base, Vector3d(0.004, 0.0042, 0.0047), tilted, 0),
      test::makeFruitlet(base + Vector3d(0.02, 0.01, 0.005), Vector3d(0.006, 0.006, 0.007),
                         Eigen::Quaterniond::Identity(), 1),
      test::makeFruitlet(base + Vector3d(-0.018, -0.01, -0.012), Vector3d(0.0035, 0.0036, 0.004),
                         tilted.inverse(), 2),
  });
  const StereoCamera camera = croppedCamera(320, 240);
  const Pose pose = test::lookingAlongY(base + Vector3d(0.003, -0.32, 0.002));
  Rng rng(1);
  const StereoFrame frame = renderStereo(scene, camera, pose, exact(), rng);
  int checked = 0;
  double worst = 0;
  for (const Fruitlet& f : scene.fruitlets)
    expectCentreDepth(frame, camera, pose, f, Vector3d::Zero(), &checked, &worst);
  EXPECT_EQ(checked, 3);
  std::printf("centre depth: worst error %.2e m over %d fruitlets\n", worst, checked);
  // Every pixel is labelled exactly where some analytic ray hits a fruitlet.
  int mismatches = 0;
  for (int v = 0; v < camera.height(); v += 3)
    for (int u = 0; u < camera.width(); u += 3) {
      const Vector3d d = pose.linear() * camera.ray(u, v);
      int nearest = 0;
      double best = 1e9;
      for (const Fruitlet& f : scene.fruitlets)
        if (const auto t = test::rayEllipsoid(pose.translation(), d, f.center, f.axes(), f.radii))
          if (*t < best) best = *t, nearest = f.id + 1;
      mismatches += frame.instances.at<std::uint16_t>(v, u) != nearest;
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(SimRender, CentreDepthInAGeneratedTreeWithWind) {
  const Scene scene = generateScene(Topology::Spindle, Foliage::Low, 4);
  const StereoCamera camera = test::scaledCamera(0.5);
  const Pose pose = frontalView(scene, 0.35);
  Renderer renderer(scene);
  Rng rng(9);
  RenderOptions options = exact();
  const std::vector<Vector3d> wind = WindModel{}.sample(rng, int(scene.clusters.size()));
  const StereoFrame frame = renderer.render(camera, pose, options, wind, rng);
  ASSERT_EQ(frame.wind.size(), scene.clusters.size());
  int checked = 0;
  double worst = 0;
  for (const Fruitlet& f : scene.fruitlets)
    expectCentreDepth(frame, camera, pose, f, wind[f.cluster], &checked, &worst);
  EXPECT_GE(checked, 3);
  std::printf("centre depth in a tree with wind: worst error %.2e m over %d fruitlets\n", worst,
              checked);
}

// Minor axis of a binary mask from its second moments: a filled ellipse with
// semi-axes a >= b has variance b^2/4 along its minor axis.
double maskMinorAxis(const cv::Mat& instances, int id) {
  double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  for (int v = 0; v < instances.rows; ++v)
    for (int u = 0; u < instances.cols; ++u)
      if (instances.at<std::uint16_t>(v, u) == id) {
        n += 1, su += u, sv += v, suu += double(u) * u, svv += double(v) * v, suv += double(u) * v;
      }
  const double mu = su / n, mv = sv / n;
  const double cuu = suu / n - mu * mu, cvv = svv / n - mv * mv, cuv = suv / n - mu * mv;
  const double lmin = 0.5 * (cuu + cvv) - std::sqrt(0.25 * (cuu - cvv) * (cuu - cvv) + cuv * cuv);
  return 4.0 * std::sqrt(lmin);
}

TEST(SimRender, FaceOnMaskMinorAxisIsFocalTimesDiameterOverDepth) {
  for (double diameter : {0.007, 0.0105, 0.014}) {
    // Long axis along world x: perpendicular to the viewing direction (+y).
    const Eigen::Quaterniond long_along_x(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));
    const Vector3d centre(0.1, 0.2, 1.0);
    const double a = diameter / 2;
    const Scene scene = test::bareScene(
        {test::makeFruitlet(centre, Vector3d(a, a * 1.02, a * 1.15), long_along_x, 3)});
    ASSERT_NEAR(scene.fruitlets[0].diameterMm(), diameter * 1000, 1e-9);
    const StereoCamera camera = croppedCamera(200, 160);
    const double depth = 0.34;
    const Pose pose = test::lookingAlongY(centre - Vector3d(0, depth, 0));
    Rng rng(2);
    const StereoFrame frame = renderStereo(scene, camera, pose, exact(), rng);
    const double expected = camera.fx() * diameter / depth;
    const double measured = maskMinorAxis(frame.instances, 1);
    std::printf("face-on %.1f mm at %.2f m: mask minor axis %.2f px, f*d/z %.2f px\n",
                diameter * 1000, depth, measured, expected);
    EXPECT_NEAR(measured, expected, 1.0) << "diameter " << diameter;
  }
}

TEST(SimRender, BothImagesShareOneFlashAndShiftByTheDisparity) {
  const Vector3d centre(0, 0, 1);
  const Scene scene = test::bareScene({test::makeFruitlet(centre, Vector3d(0.006, 0.006, 0.0065),
                                                          Eigen::Quaterniond::Identity(), 2)});
  const StereoCamera camera = croppedCamera(400, 200);
  const Pose pose = test::lookingAlongY(centre - Vector3d(0.03, 0.35, 0));  // flash in line
  Rng rng(3);
  const StereoFrame frame = renderStereo(scene, camera, pose, exact(), rng);
  const Vector3d c = pose.inverse() * centre;
  const Eigen::Vector2d left = camera.project(c);
  const double disparity = camera.fx() * camera.baseline() / c.z();
  const int v = int(std::lround(left.y()));
  // Brightest column of the fruitlet's row in each image.
  auto brightest = [&](const cv::Mat& image) {
    int best_u = -1, best = -1;
    for (int u = 0; u < image.cols; ++u) {
      const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
      if (p[2] + p[1] + p[0] > best) best = p[2] + p[1] + p[0], best_u = u;
    }
    return best_u;
  };
  // The same surface patch is lit alike in both views: 7x7 window means at
  // corresponding positions (right position interpolated to sub-pixel).
  const int ul = int(std::lround(left.x()));
  const double ur = ul - frame.disparity.at<float>(v, ul);
  auto windowMean = [&](const cv::Mat& image, int u0, int k) {
    double sum = 0;
    for (int dv = -3; dv <= 3; ++dv)
      for (int du = -3; du <= 3; ++du) sum += image.at<cv::Vec3b>(v + dv, u0 + du)[k];
    return sum / 49;
  };
  const int ur0 = int(std::floor(ur));
  const double w = ur - ur0;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(windowMean(frame.left, ul, k),
                (1 - w) * windowMean(frame.right, ur0, k) + w * windowMean(frame.right, ur0 + 1, k),
                2.0);
  // The brightest point faces the flash: the sphere point toward the light,
  // seen by both cameras, shifted by its own disparity.
  const Vector3d light = pose * Vector3d(0.03, 0, 0);
  const Vector3d lit = pose.inverse() * (centre + 0.006 * (light - centre).normalized());
  EXPECT_NEAR(brightest(frame.left) - brightest(frame.right),
              camera.fx() * camera.baseline() / lit.z(), 2.0);
  EXPECT_GT(disparity, 290);
}

// HSV in [0,1]^3 (hue in turns), independent of the renderer.
Vector3d hsv(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  double h = 0;
  if (d > 0) {
    if (mx == r)
      h = std::fmod((g - b) / d + 6, 6);
    else if (mx == g)
      h = (b - r) / d + 2;
    else
      h = (r - g) / d + 4;
  }
  return {h / 6, mx > 0 ? d / mx : 0, mx};
}

double hsvDistance(const Vector3d& a, const Vector3d& b) {
  double dh = std::abs(a.x() - b.x());
  dh = std::min(dh, 1 - dh);
  return std::sqrt(dh * dh + (a - b).tail<2>().squaredNorm());
}

// Segmentation (docs/design.md#segmentation) assigns a pixel to the nearest palette
// colour in HSV within 0.15: every noise-free fruitlet pixel must qualify.
TEST(SimRender, FruitletPixelsStayWithinTheSegmentationThresholdOfTheirColour) {
  std::vector<Fruitlet> fruitlets;
  for (int c = 0; c < 6; ++c)
    fruitlets.push_back(test::makeFruitlet(Vector3d(0.016 * (c - 2.5), 0, 1),
                                           Vector3d(0.006, 0.006, 0.0065),
                                           Eigen::Quaterniond::Identity(), c));
  const Scene scene = test::bareScene(fruitlets);
  const StereoCamera camera = croppedCamera(400, 120);
  for (double distance : {0.3, 0.5}) {
    const Pose pose = test::lookingAlongY(Vector3d(0, -distance, 1));
    Rng rng(4);
    RenderOptions options = exact();
    options.antialias = false;
    const StereoFrame frame = renderStereo(scene, camera, pose, options, rng);
    int pixels = 0;
    for (int v = 0; v < camera.height(); ++v)
      for (int u = 0; u < camera.width(); ++u) {
        const int id = frame.instances.at<std::uint16_t>(v, u);
        if (!id) continue;
        ++pixels;
        const auto& rgb = fruitletPalette()[scene.fruitlets[id - 1].color].rgb;
        const cv::Vec3b p = frame.left.at<cv::Vec3b>(v, u);
        const Vector3d seen = hsv(p[2] / 255.0, p[1] / 255.0, p[0] / 255.0);
        const Vector3d truth = hsv(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
        ASSERT_LT(hsvDistance(seen, truth), 0.15)
            << "colour " << fruitletPalette()[scene.fruitlets[id - 1].color].name;
        double nearest_other = 1e9;
        for (const auto& other : fruitletPalette())
          if (&other.rgb != &rgb)
            nearest_other = std::min(
                nearest_other, hsvDistance(seen, hsv(other.rgb[0] / 255.0, other.rgb[1] / 255.0,
                                                     other.rgb[2] / 255.0)));
        EXPECT_GT(nearest_other, hsvDistance(seen, truth));
      }
    EXPECT_GT(pixels, 6 * 500);
  }
}

TEST(SimRender, SameSeedSameImagesNoiseAndWindFollowTheSeed) {
  const Scene scene = generateScene(Topology::BiAxis, Foliage::Low, 3);
  const StereoCamera camera = test::scaledCamera(0.25);
  const Pose pose = frontalView(scene, 0.4);
  Renderer renderer(scene);
  RenderOptions options;
  Rng a(5), b(5), c(6);
  const StereoFrame fa = renderer.render(camera, pose, options, a);
  const StereoFrame fb = renderer.render(camera, pose, options, b);
  const StereoFrame fc = renderer.render(camera, pose, options, c);
  EXPECT_EQ(cv::norm(fa.left, fb.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(fa.right, fb.right, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(fa.left, fc.left, cv::NORM_L1), 0);
  for (std::size_t k = 0; k < fa.wind.size(); ++k) EXPECT_EQ(fa.wind[k], fb.wind[k]);
  // Thread count does not change the image.
  options.threads = 1;
  Rng d(5);
  EXPECT_EQ(cv::norm(fa.left, renderer.render(camera, pose, options, d).left, cv::NORM_INF), 0);
}

TEST(SimRender, NoiseHasTheRequestedSpread) {
  const Scene scene = test::bareScene({});
  const StereoCamera camera = croppedCamera(200, 100);
  RenderOptions options;
  options.noise_sigma = 4.0;
  options.truth = false;
  Rng rng(1);
  // Nothing in view: background 0, so noise shows only upward: mean of
  // max(0, N(0, 4)) is 4/sqrt(2 pi).
  const StereoFrame f = renderStereo(scene, camera, test::lookingAlongY({0, -1, 1}), options, rng);
  EXPECT_NEAR(cv::mean(f.left)[0], 4.0 / std::sqrt(2 * M_PI), 0.25);
}

TEST(SimWind, OffsetsAreTypicallyThreeToFiveMillimetresAndAtMostOneCentimetre) {
  WindModel wind;
  Rng rng(17);
  double sum = 0, biggest = 0;
  int typical = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const double m = wind.sample(rng).norm();
    sum += m;
    biggest = std::max(biggest, m);
    typical += m >= 0.003 && m <= 0.005;
  }
  EXPECT_NEAR(sum / n, 0.0045, 0.001);
  EXPECT_LE(biggest, 0.010 + 1e-12);
  EXPECT_GT(biggest, 0.008);
  EXPECT_GT(typical, n / 2);
}

TEST(SimRender, WindMovesAClusterRigidly) {
  const Vector3d centre(0, 0, 1);
  const Scene scene = test::bareScene({test::makeFruitlet(centre, Vector3d(0.005, 0.005, 0.0055),
                                                          Eigen::Quaterniond::Identity(), 0)});
  const StereoCamera camera = croppedCamera(240, 200);
  const Pose pose = test::lookingAlongY(centre - Vector3d(0, 0.3, 0));
  Renderer renderer(scene);
  Rng rng(1);
  const Vector3d offset(0.006, 0, -0.004);
  const StereoFrame moved = renderer.render(camera, pose, exact(), {offset}, rng);
  int checked = 0;
  double worst = 0;
  expectCentreDepth(moved, camera, pose, scene.fruitlets[0], offset, &checked, &worst);
  EXPECT_EQ(checked, 1);
  const Eigen::Vector2d rest = camera.project(pose.inverse() * centre);
  EXPECT_EQ(moved.instances.at<std::uint16_t>(int(rest.y()), int(rest.x()) - 22), 0)
      << "left edge of the rest position is empty after moving right";
}

}  // namespace
}  // namespace fvp::sim

namespace fvp::sim {
namespace {

TEST(SimRender, AWindowRendersThePixelsOfTheFullImage) {
  const Scene scene = generateScene(Topology::Spindle, Foliage::Medium, 5);
  const StereoCamera camera = test::scaledCamera(0.25);
  const Pose pose = frontalView(scene, 0.35);
  Renderer renderer(scene);
  RenderOptions options;
  Rng a(8), b(8);
  const StereoFrame full = renderer.render(camera, pose, options, a);
  options.window = cv::Rect(101, 57, 130, 90);
  const StereoFrame part = renderer.render(camera, pose, options, b);
  const cv::Rect inner(102, 58, 128, 88);  // antialiasing may differ on the border
  EXPECT_EQ(cv::norm(full.left(inner), part.left(inner), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(full.right(inner), part.right(inner), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(full.depth(options.window), part.depth(options.window), cv::NORM_INF), 0);
  EXPECT_EQ(part.left.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(part.depth.at<float>(200, 300), 0.0f);
  EXPECT_GT(cv::countNonZero(part.depth(options.window)), 0);
}

}  // namespace
}  // namespace fvp::sim

namespace fvp::sim {
namespace {

TEST(SimRender, RenderingIntoAFrameReusesOnlyUnsharedBuffers) {
  const Scene scene = generateScene(Topology::Spindle, Foliage::Low, 2);
  const StereoCamera camera = test::scaledCamera(0.2);
  Renderer renderer(scene);
  RenderOptions options;
  StereoFrame frame;
  Rng a(3), b(3);
  renderer.render(camera, frontalView(scene, 0.35), options, a, frame);
  const cv::Mat kept = frame.left;  // shared: must not be overwritten
  const cv::Mat copy = kept.clone();
  renderer.render(camera, frontalView(scene, 0.45), options, a, frame);
  EXPECT_EQ(cv::norm(kept, copy, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(kept, frame.left, cv::NORM_L1), 0);
  // Same result as rendering into a fresh frame.
  renderer.render(camera, frontalView(scene, 0.35), options, b);
  const StereoFrame fresh = renderer.render(camera, frontalView(scene, 0.45), options, b);
  EXPECT_EQ(cv::norm(fresh.left, frame.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(fresh.depth, frame.depth, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace fvp::sim
