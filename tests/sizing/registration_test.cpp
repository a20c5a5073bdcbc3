#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fvp/core/error.hpp>
#include <fvp/sizing/registration.hpp>

#include "synthetic_centroids.hpp"

namespace fvp {
namespace {

// An independent implementation of the same objective: the cost and its
// gradient written out by hand, minimised by projected gradient descent with
// an adaptive step (no Ceres, no trust region).
struct GradientDescent {
  const std::vector<RegistrationFrame>& frames;
  double scale, bound;
  int fixed;

  double cost(const std::vector<Eigen::Vector3d>& t, std::vector<Eigen::Vector3d>* grad) const {
    const double a = scale * scale;
    double total = 0;
    if (grad) grad->assign(frames.size(), Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < frames.size(); ++i)
      for (std::size_t j = i + 1; j < frames.size(); ++j)
        for (const auto& ci : frames[i].centroids)
          for (const auto& cj : frames[j].centroids) {
            const Eigen::Vector3d r =
                ci + frames[i].rotation * t[i] - cj - frames[j].rotation * t[j];
            const double s = r.squaredNorm();
            total += 0.5 * a * std::atan(s / a);
            if (!grad) continue;
            const double w = 1.0 / (1.0 + (s / a) * (s / a));  // d/ds of a atan(s/a)
            (*grad)[i] += w * frames[i].rotation.transpose() * r;
            (*grad)[j] -= w * frames[j].rotation.transpose() * r;
          }
    return total;
  }

  // From `t` (default: zero offsets).
  std::vector<Eigen::Vector3d> solve(std::vector<Eigen::Vector3d> t = {}) const {
    if (t.empty()) t.assign(frames.size(), Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> g, trial;
    double step = 1e-3, f = cost(t, &g);
    for (int iteration = 0; iteration < 20000 && step > 1e-12; ++iteration) {
      trial = t;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (static_cast<int>(i) == fixed) continue;
        trial[i] = (t[i] - step * g[i]).cwiseMax(-bound).cwiseMin(bound);
      }
      std::vector<Eigen::Vector3d> g_trial;
      const double f_trial = cost(trial, &g_trial);
      if (f_trial < f) {
        t.swap(trial);
        g.swap(g_trial);
        f = f_trial;
        step *= 1.3;
      } else {
        step *= 0.5;
      }
    }
    return t;
  }
};

// Error of each frame with at least one true detection (a frame seeing no
// fruitlet has no information about its offset and keeps zero).
std::vector<double> frameErrors(const test::SyntheticCapture& s,
                                const std::vector<Eigen::Vector3d>& offsets) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const auto& truth = s.truth_of[i];
    if (std::none_of(truth.begin(), truth.end(), [](int t) { return t >= 0; })) continue;
    errors.push_back((offsets[i] + s.true_shift[i]).norm());
  }
  return errors;
}

// 5 fruitlets >= 2 cm apart, 12 frames with offsets up to 1 cm, 30% missed
// and 20% spurious detections (the spurious ones are not on a fruitlet: at
// least 2 cm from every centre, anywhere else in a 6 cm Attention Region).
TEST(Registration, RecoversKnownOffsetsWithMissedAndSpuriousDetections) {
  test::SyntheticOptions options;
  options.spurious_clearance = 0.02;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed, options);
    const RegistrationResult result = registerFrames(s.frames);
    EXPECT_EQ(result.fixed_frame, s.frames[s.fixed_index].frame);
    EXPECT_TRUE(result.offsets[s.fixed_index].isZero());
    EXPECT_LT(result.final_cost, result.initial_cost);
    for (double error : frameErrors(s, result.offsets)) EXPECT_LT(error, 0.0005) << "seed " << seed;
  }
}

// Spurious centroids anywhere in the Attention Region, some of them within
// 1-1.5 cm of a fruitlet. At the 7 mm scale alone such a pair keeps a weight
// of ~0.1-0.2 (rho'(s) = 1 / (1 + (s / s0^2)^2)) and pulls a frame with few
// true detections by 1-2 mm (94.6% of frames within 0.5 mm over 40 seeds);
// the 2 mm refinement removes that pull.
TEST(Registration, RecoversKnownOffsetsWhenSpuriousDetectionsLieAnywhere) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed);
    for (double error : frameErrors(s, registerFrames(s.frames).offsets))
      EXPECT_LT(error, 0.0005) << "seed " << seed;
  }
}

// Centroids of real masks scatter by ~0.5 mm (the perception study's median
// error is 0.4 mm): the narrow stage still counts true pairs as inliers.
TEST(Registration, RecoversKnownOffsetsWithHalfMillimetreCentroidNoise) {
  test::SyntheticOptions noisy;
  noisy.noise = 0.0003;  // per axis: ~0.5 mm per centroid
  std::vector<double> errors;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed, noisy);
    for (double error : frameErrors(s, registerFrames(s.frames).offsets)) errors.push_back(error);
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.0005);      // median
  EXPECT_LT(errors[errors.size() * 9 / 10], 0.001);  // 90th percentile
}

// Both stages against a hand-written projected gradient descent of the same
// objective, started the same way: 7 mm from zero, then 2 mm from there.
TEST(Registration, AgreesWithIndependentGradientDescent) {
  test::SyntheticOptions hard;  // packed fruitlets, spurious centroids anywhere
  hard.min_separation = 0.015;
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed, hard);
    const GradientDescent wide{s.frames, 0.007, 0.01, s.fixed_index};
    const GradientDescent narrow{s.frames, 0.002, 0.01, s.fixed_index};
    RegistrationOptions single;
    single.refine_scale = 0;
    const std::vector<std::pair<RegistrationOptions, std::vector<Eigen::Vector3d>>> cases = {
        {single, wide.solve()}, {RegistrationOptions{}, narrow.solve(wide.solve())}};
    for (const auto& [options, reference] : cases) {
      const RegistrationResult ceres = registerFrames(s.frames, options);
      for (std::size_t i = 0; i < reference.size(); ++i)
        EXPECT_LT((ceres.offsets[i] - reference[i]).norm(), 0.0001)
            << "seed " << seed << " frame " << i << " refine " << options.refine_scale;
    }
    // Same objective: the library's cost equals the hand-written one.
    const RegistrationResult ceres = registerFrames(s.frames);
    EXPECT_NEAR(registrationCost(s.frames, ceres.offsets, 0.002),
                narrow.cost(ceres.offsets, nullptr), 1e-15);
    EXPECT_NEAR(registrationCost(s.frames, ceres.offsets, 0.002), ceres.final_cost, 1e-12);
  }
}

TEST(Registration, OffsetsStayWithinTheBound) {
  test::SyntheticOptions options;
  options.max_offset = 0.02;  // some true offsets beyond a 5 mm bound
  const test::SyntheticCapture s = test::makeSyntheticCapture(21, options);
  RegistrationOptions bounded;
  bounded.bound = 0.005;
  const RegistrationResult result = registerFrames(s.frames, bounded);
  for (const auto& t : result.offsets) EXPECT_LE(t.cwiseAbs().maxCoeff(), 0.005 + 1e-12);
}

TEST(Registration, FixedFrameIsTheOneWithMostCentroidsLowestIdOnTies) {
  std::vector<RegistrationFrame> frames(3);
  frames[0].frame = 7;
  frames[0].centroids = {Eigen::Vector3d::Zero()};
  frames[1].frame = 5;
  frames[1].centroids = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  frames[2].frame = 3;
  frames[2].centroids = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  EXPECT_EQ(defaultFixedFrame(frames), 3);
  EXPECT_EQ(defaultFixedFrame({}), -1);
}

TEST(Registration, PureTranslationIsUndoneExactly) {
  // Two frames with the same three points, the second shifted by 4 mm along
  // its camera x: the solution is exactly -4 mm (no outliers, no noise).
  RegistrationFrame a, b;
  a.frame = 0;
  b.frame = 1;
  a.centroids = {{0, 0, 0}, {0.03, 0, 0}, {0, 0.03, 0}};
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  b.rotation = rotation;
  for (const auto& c : a.centroids)
    b.centroids.push_back(c + rotation * Eigen::Vector3d(0.004, 0, 0));
  b.centroids.push_back({0.1, 0.1, 0.1});  // b has most centroids: it is fixed
  const RegistrationResult result = registerFrames({a, b});
  EXPECT_EQ(result.fixed_frame, 1);
  EXPECT_NEAR((a.rotation * result.offsets[0] - rotation * Eigen::Vector3d(0.004, 0, 0)).norm(), 0,
              1e-6);
}

TEST(Registration, RejectsBadOptions) {
  RegistrationOptions options;
  options.scale = 0;
  EXPECT_THROW(registerFrames({}, options), Error);
  options = {};
  options.refine_scale = -1;
  EXPECT_THROW(registerFrames({}, options), Error);
  options = {};
  options.fixed_frame = 99;
  std::vector<RegistrationFrame> frames(1);
  EXPECT_THROW(registerFrames(frames, options), Error);
  EXPECT_TRUE(registerFrames({}).offsets.empty());
}

}  // namespace
}  // namespace fvp

namespace fvp {
namespace {

// Not run by default (the numbers of the report): 40 seeds per configuration,
// the share of frames within 0.5 mm and the worst error.
//   fvp_sizing_tests --gtest_also_run_disabled_tests --gtest_filter='*RegistrationSweep*'
TEST(DISABLED_RegistrationSweep, FramesWithinHalfAMillimetre) {
  struct Case {
    const char* name;
    double separation, clearance, spurious, noise;
  };
  for (const Case& c :
       {Case{"fruitlets >= 2 cm apart, spurious >= 2 cm from them", 0.02, 0.02, 0.2, 0.0001},
        Case{"fruitlets >= 2 cm apart, spurious anywhere", 0.02, 0, 0.2, 0.0001},
        Case{"fruitlets >= 1.5 cm apart, spurious anywhere", 0.015, 0, 0.2, 0.0001},
        Case{"fruitlets >= 2 cm apart, no spurious", 0.02, 0, 0, 0.0001},
        Case{"spurious anywhere, 0.3 mm noise per axis", 0.02, 0, 0.2, 0.0003}}) {
    test::SyntheticOptions options;
    options.min_separation = c.separation;
    options.spurious_clearance = c.clearance;
    options.spurious = c.spurious;
    options.noise = c.noise;
    for (double refine : {0.0, 0.002}) {
      RegistrationOptions registration;
      registration.refine_scale = refine;
      int frames = 0, within = 0;
      double worst = 0;
      for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const test::SyntheticCapture s = test::makeSyntheticCapture(seed, options);
        for (double error : frameErrors(s, registerFrames(s.frames, registration).offsets)) {
          ++frames;
          within += error < 0.0005;
          worst = std::max(worst, error);
        }
      }
      std::printf("%s, refine %.0f mm: %d/%d frames within 0.5 mm, worst %.3f mm\n", c.name,
                  refine * 1e3, within, frames, worst * 1e3);
    }
  }
}

TEST(DISABLED_RegistrationSweep, AgreementWithGradientDescent) {
  for (double separation : {0.02, 0.015}) {
    test::SyntheticOptions options;
    options.min_separation = separation;
    double worst = 0;
    for (std::uint64_t seed = 11; seed <= 30; ++seed) {
      const test::SyntheticCapture s = test::makeSyntheticCapture(seed, options);
      const RegistrationResult ceres = registerFrames(s.frames);
      const GradientDescent wide{s.frames, 0.007, 0.01, s.fixed_index};
      const std::vector<Eigen::Vector3d> reference =
          GradientDescent{s.frames, 0.002, 0.01, s.fixed_index}.solve(wide.solve());
      for (std::size_t i = 0; i < reference.size(); ++i)
        worst = std::max(worst, (ceres.offsets[i] - reference[i]).norm());
    }
    std::printf("fruitlets >= %.1f cm apart: Ceres vs gradient descent, worst %.4f mm (20 seeds)\n",
                separation * 100, worst * 1e3);
  }
}

}  // namespace
}  // namespace fvp
