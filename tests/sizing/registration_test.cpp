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
// fruitlet has no information about its offset), relative to the fixed
// frame as the truth is: the same in the fixed and the mean frame.
std::vector<double> frameErrors(const test::SyntheticCapture& s,
                                const std::vector<Eigen::Vector3d>& offsets) {
  const Eigen::Vector3d fixed_shift = s.frames[s.fixed_index].rotation * offsets[s.fixed_index];
  std::vector<double> errors;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const auto& truth = s.truth_of[i];
    if (std::none_of(truth.begin(), truth.end(), [](int t) { return t >= 0; })) continue;
    const Eigen::Vector3d relative = offsets[i] - s.frames[i].rotation.transpose() * fixed_shift;
    errors.push_back((relative + s.true_shift[i]).norm());
  }
  return errors;
}

// The solver's own frame: the fixed frame's offset is zero.
RegistrationOptions fixedFrame() {
  RegistrationOptions options;
  options.mean_frame = false;
  return options;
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
    EXPECT_TRUE(registerFrames(s.frames, fixedFrame()).offsets[s.fixed_index].isZero());
    EXPECT_LT(result.final_cost, result.initial_cost);
    for (double error : frameErrors(s, result.offsets)) EXPECT_LT(error, 0.0005) << "seed " << seed;
  }
}

// Spurious centroids anywhere in the Attention Region, some of them within
// 1-1.5 cm of a fruitlet. At the 7 mm scale alone such a pair keeps a weight
// of ~0.1-0.2 (rho'(s) = 1 / (1 + (s / s0^2)^2)) and pulls a frame with few
// true detections by 1-3 mm (94.6% of frames within 0.5 mm over 40 seeds);
// the narrow refinement removes that pull.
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

// Centroids scattered by ~1.7 mm (1 mm per axis): a fixed 2 mm refinement
// would down-weight true pairs and lose accuracy; the automatic scale widens
// and the result is no worse than the single 7 mm stage.
TEST(Registration, NoisyCentroidsWidenTheRefinement) {
  test::SyntheticOptions noisy;
  noisy.noise = 0.001;
  RegistrationOptions single;
  single.refine = false;
  std::vector<double> refined, wide;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed, noisy);
    const RegistrationResult result = registerFrames(s.frames);
    EXPECT_GT(result.refine_scale, 0.004) << "seed " << seed;
    for (double e : frameErrors(s, result.offsets)) refined.push_back(e);
    for (double e : frameErrors(s, registerFrames(s.frames, single).offsets)) wide.push_back(e);
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LE(median(refined), 1.05 * median(wide));
}

// The refinement scale by its definition, brute force: 3x the median distance
// from each centroid to its nearest in every other frame (below 7 mm only),
// clamped to [2 mm, 7 mm].
double referenceRefineScale(const std::vector<RegistrationFrame>& frames,
                            const std::vector<Eigen::Vector3d>& t) {
  std::vector<double> nearest;
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = 0; j < frames.size(); ++j) {
      if (i == j || frames[j].centroids.empty()) continue;
      for (const auto& ci : frames[i].centroids) {
        std::vector<double> d;
        for (const auto& cj : frames[j].centroids)
          d.push_back((ci + frames[i].rotation * t[i] - cj - frames[j].rotation * t[j]).norm());
        const double closest = *std::min_element(d.begin(), d.end());
        if (closest < 0.007) nearest.push_back(closest);
      }
    }
  std::sort(nearest.begin(), nearest.end());
  return std::clamp(3 * nearest[nearest.size() / 2], 0.002, 0.007);
}

// Every stage setting against a hand-written projected gradient descent of
// the same objective, started the same way: 7 mm from zero, then the narrow
// scale from there.
TEST(Registration, AgreesWithIndependentGradientDescent) {
  test::SyntheticOptions hard;  // packed fruitlets, spurious centroids anywhere
  hard.min_separation = 0.015;
  for (double noise : {0.0001, 0.0008}) {
    hard.noise = noise;
    for (std::uint64_t seed = 11; seed <= 13; ++seed) {
      const test::SyntheticCapture s = test::makeSyntheticCapture(seed, hard);
      const GradientDescent wide{s.frames, 0.007, 0.01, s.fixed_index};
      const std::vector<Eigen::Vector3d> first = wide.solve();
      const double automatic = referenceRefineScale(s.frames, first);
      RegistrationOptions single = fixedFrame(), fixed = fixedFrame(), defaults = fixedFrame();
      single.refine = false;
      fixed.refine_scale = 0.003;
      const std::vector<std::pair<RegistrationOptions, double>> cases = {
          {single, 0.007}, {fixed, 0.003}, {defaults, automatic}};
      for (const auto& [options, scale] : cases) {
        const GradientDescent narrow{s.frames, scale, 0.01, s.fixed_index};
        const std::vector<Eigen::Vector3d> reference = options.refine ? narrow.solve(first) : first;
        const RegistrationResult ceres = registerFrames(s.frames, options);
        EXPECT_NEAR(ceres.refine_scale, options.refine ? scale : 0, 1e-5) << "seed " << seed;
        for (std::size_t i = 0; i < reference.size(); ++i)
          EXPECT_LT((ceres.offsets[i] - reference[i]).norm(), 0.0001)
              << "seed " << seed << " frame " << i << " scale " << scale;
        // Same objective: the library's cost equals the hand-written one (at
        // the library's own scale, which may differ from `scale` by 1e-5).
        const double used = options.refine ? ceres.refine_scale : 0.007;
        const GradientDescent same{s.frames, used, 0.01, s.fixed_index};
        EXPECT_NEAR(registrationCost(s.frames, ceres.offsets, used),
                    same.cost(ceres.offsets, nullptr), 1e-15);
        EXPECT_NEAR(registrationCost(s.frames, ceres.offsets, used), ceres.final_cost, 1e-12);
      }
    }
  }
}

// Known answers: three fruitlets seen by two frames, matched pairs 1 mm apart
// (median 1 mm: 3 mm), 0.1 mm apart (2 mm, the floor), nothing within 7 mm.
TEST(Registration, RefinementScaleFollowsTheMatchedDistances) {
  const auto pair = [](double gap) {
    RegistrationFrame a, b;
    a.centroids = {{0, 0, 0}, {0.03, 0, 0}, {0, 0.03, 0}};
    for (const auto& c : a.centroids) b.centroids.push_back(c + Eigen::Vector3d(0, 0, gap));
    return std::vector<RegistrationFrame>{a, b};
  };
  const std::vector<Eigen::Vector3d> zero(2, Eigen::Vector3d::Zero());
  EXPECT_NEAR(refinementScale(pair(0.001), zero, 0.007), 0.003, 1e-12);
  EXPECT_NEAR(refinementScale(pair(0.0001), zero, 0.007), 0.002, 1e-12);
  EXPECT_NEAR(refinementScale(pair(0.008), zero, 0.007), 0.007, 1e-12);
  // A 1 mm offset of the second frame's camera, undone: the pairs coincide.
  std::vector<Eigen::Vector3d> undo = zero;
  undo[1] = Eigen::Vector3d(0, 0, -0.001);
  EXPECT_NEAR(refinementScale(pair(0.001), undo, 0.007), 0.002, 1e-12);
}

TEST(Registration, OffsetsStayWithinTheBound) {
  test::SyntheticOptions options;
  options.max_offset = 0.02;  // some true offsets beyond a 5 mm bound
  const test::SyntheticCapture s = test::makeSyntheticCapture(21, options);
  RegistrationOptions bounded = fixedFrame();  // the bound holds in the solve's frame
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
  const Eigen::Vector3d relative = a.rotation * result.offsets[0] - rotation * result.offsets[1];
  EXPECT_NEAR((relative - rotation * Eigen::Vector3d(0.004, 0, 0)).norm(), 0, 1e-6);
}

// Known answer: without noise or spurious detections, a registered true
// centroid in the mean frame is its fruitlet plus the mean of the frames'
// displacements R_i e_i, weighted by their centroid counts.
TEST(Registration, MeanFrameHoldsTheCentroidWeightedMeanDisplacement) {
  test::SyntheticOptions clean;
  clean.spurious = 0;
  clean.noise = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const test::SyntheticCapture s = test::makeSyntheticCapture(seed, clean);
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
    double centroids = 0;
    for (std::size_t i = 0; i < s.frames.size(); ++i) {
      displacement += s.frames[i].centroids.size() * (s.frames[i].rotation * s.true_shift[i]);
      centroids += s.frames[i].centroids.size();
    }
    displacement /= centroids;
    const RegistrationResult result = registerFrames(s.frames);
    for (std::size_t i = 0; i < s.frames.size(); ++i)
      for (std::size_t c = 0; c < s.frames[i].centroids.size(); ++c) {
        const Eigen::Vector3d registered =
            s.frames[i].centroids[c] + s.frames[i].rotation * result.offsets[i];
        const Eigen::Vector3d expected = s.fruitlets[s.truth_of[i][c]] + displacement;
        EXPECT_LT((registered - expected).norm(), 1e-5) << "seed " << seed << " frame " << i;
      }
  }
}

TEST(Registration, RejectsBadOptions) {
  RegistrationOptions options;
  options.scale = 0;
  EXPECT_THROW(registerFrames({}, options), Error);
  options = {};
  options.refine_scale = 0;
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
        Case{"spurious anywhere, 0.3 mm noise per axis", 0.02, 0, 0.2, 0.0003},
        Case{"spurious anywhere, 0.6 mm noise per axis", 0.02, 0, 0.2, 0.0006},
        Case{"spurious anywhere, 1 mm noise per axis", 0.02, 0, 0.2, 0.001}}) {
    test::SyntheticOptions options;
    options.min_separation = c.separation;
    options.spurious_clearance = c.clearance;
    options.spurious = c.spurious;
    options.noise = c.noise;
    struct Stage {
      const char* name;
      bool refine;
      std::optional<double> scale;
    };
    for (const Stage& stage : {Stage{"7 mm only", false, {}}, Stage{"then 2 mm", true, 0.002},
                               Stage{"then auto", true, {}}}) {
      RegistrationOptions registration;
      registration.refine = stage.refine;
      registration.refine_scale = stage.scale;
      std::vector<double> errors;
      for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const test::SyntheticCapture s = test::makeSyntheticCapture(seed, options);
        for (double error : frameErrors(s, registerFrames(s.frames, registration).offsets))
          errors.push_back(error);
      }
      std::sort(errors.begin(), errors.end());
      const auto within =
          std::count_if(errors.begin(), errors.end(), [](double e) { return e < 0.0005; });
      std::printf("%s, %s: %ld/%zu frames within 0.5 mm; median %.3f, 90%% %.3f, worst %.3f mm\n",
                  c.name, stage.name, static_cast<long>(within), errors.size(),
                  errors[errors.size() / 2] * 1e3, errors[errors.size() * 9 / 10] * 1e3,
                  errors.back() * 1e3);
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
      const RegistrationResult ceres = registerFrames(s.frames, fixedFrame());
      const std::vector<Eigen::Vector3d> first =
          GradientDescent{s.frames, 0.007, 0.01, s.fixed_index}.solve();
      const double narrow = referenceRefineScale(s.frames, first);
      const std::vector<Eigen::Vector3d> reference =
          GradientDescent{s.frames, narrow, 0.01, s.fixed_index}.solve(first);
      for (std::size_t i = 0; i < reference.size(); ++i)
        worst = std::max(worst, (ceres.offsets[i] - reference[i]).norm());
    }
    std::printf("fruitlets >= %.1f cm apart: Ceres vs gradient descent, worst %.4f mm (20 seeds)\n",
                separation * 100, worst * 1e3);
  }
}

}  // namespace
}  // namespace fvp
