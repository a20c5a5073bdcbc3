#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/sizing/registration.hpp>
#include <limits>
#include <memory>
#include <string>

namespace fvp {

namespace {

// The automatic refinement scale: this many times the median distance between
// matched centroids, and no narrower than kMinRefineScale. With centroid noise
// sigma per axis, that median is ~2.2 sigma, so true pairs keep weights above
// 0.9 at the narrow scale.
constexpr double kRefineSpread = 3.0;
constexpr double kMinRefineScale = 0.002;

// Ceres stores Jacobians row-major.
using RowMajor3Map = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

// r = (c_a + R_a t_a) - (c_b + R_b t_b); the Jacobians are R_a and -R_b.
class PairResidual final : public ceres::SizedCostFunction<3, 3, 3> {
 public:
  PairResidual(const Eigen::Vector3d& a, const Eigen::Matrix3d& rotation_a,
               const Eigen::Vector3d& b, const Eigen::Matrix3d& rotation_b)
      : a_(a), b_(b), rotation_a_(rotation_a), rotation_b_(rotation_b) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> t_a(parameters[0]);
    const Eigen::Map<const Eigen::Vector3d> t_b(parameters[1]);
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = (a_ + rotation_a_ * t_a) - (b_ + rotation_b_ * t_b);
    if (jacobians) {
      if (jacobians[0]) RowMajor3Map{jacobians[0]} = rotation_a_;
      if (jacobians[1]) RowMajor3Map{jacobians[1]} = -rotation_b_;
    }
    return true;
  }

 private:
  Eigen::Vector3d a_, b_;
  Eigen::Matrix3d rotation_a_, rotation_b_;
};

// The same pair when frame b is the fixed one (its offset is zero): one
// parameter block keeps Ceres from holding an offset it must not move.
class FixedPairResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  FixedPairResidual(const Eigen::Vector3d& a, const Eigen::Matrix3d& rotation_a,
                    const Eigen::Vector3d& b)
      : a_(a), b_(b), rotation_a_(rotation_a) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> t_a(parameters[0]);
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = a_ + rotation_a_ * t_a - b_;
    if (jacobians && jacobians[0]) RowMajor3Map{jacobians[0]} = rotation_a_;
    return true;
  }

 private:
  Eigen::Vector3d a_, b_;
  Eigen::Matrix3d rotation_a_;
};

int fixedIndex(const std::vector<RegistrationFrame>& frames, const RegistrationOptions& options) {
  const int fixed_frame = options.fixed_frame ? *options.fixed_frame : defaultFixedFrame(frames);
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].frame == fixed_frame) return static_cast<int>(i);
  if (options.fixed_frame)
    throw Error("registration: fixed frame " + std::to_string(fixed_frame) +
                " is not an input frame");
  return -1;
}

void addFramePair(ceres::Problem& problem, ceres::LossFunction* loss, const RegistrationFrame& a,
                  double* t_a, const RegistrationFrame& b, double* t_b, bool b_fixed) {
  for (const Eigen::Vector3d& c_a : a.centroids) {
    for (const Eigen::Vector3d& c_b : b.centroids) {
      if (b_fixed)
        problem.AddResidualBlock(new FixedPairResidual(c_a, a.rotation, c_b), loss, t_a);
      else
        problem.AddResidualBlock(new PairResidual(c_a, a.rotation, c_b, b.rotation), loss, t_a,
                                 t_b);
    }
  }
}

ceres::Solver::Options solverOptions(const RegistrationOptions& options) {
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;  // the only Ceres minimiser with bounds
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Every pair of frames shares residuals, but each residual touches only two
  // offsets: J is very tall and sparse, J^T J small. Sparse normal Cholesky is
  // ~10x faster than dense QR at 30 frames.
  const bool sparse = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
                      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE);
  solver.linear_solver_type = sparse ? ceres::SPARSE_NORMAL_CHOLESKY : ceres::DENSE_NORMAL_CHOLESKY;
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) && sparse)
    solver.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-12;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  return solver;
}

void solve(ceres::Problem& problem, const RegistrationOptions& options,
           ceres::Solver::Summary& summary, RegistrationResult& result) {
  ceres::Solve(solverOptions(options), &problem, &summary);
  if (summary.termination_type == ceres::FAILURE)
    throw Error("registration: Ceres failed: " + summary.message);
  result.iterations += static_cast<int>(summary.iterations.size());
}

// Each frame's offset in the world frame, R_i t_i, checking there is one
// offset per frame.
std::vector<Eigen::Vector3d> worldShifts(const std::vector<RegistrationFrame>& frames,
                                         const std::vector<Eigen::Vector3d>& offsets) {
  if (offsets.size() != frames.size()) throw Error("registration: one offset per frame expected");
  std::vector<Eigen::Vector3d> shifts(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) shifts[i] = frames[i].rotation * offsets[i];
  return shifts;
}

}  // namespace

int defaultFixedFrame(const std::vector<RegistrationFrame>& frames) {
  int best = -1;
  std::size_t most = 0;
  for (const RegistrationFrame& f : frames) {
    const bool more = f.centroids.size() > most;
    const bool tie_lower = f.centroids.size() == most && most > 0 && f.frame < best;
    if (more || tie_lower) {
      best = f.frame;
      most = f.centroids.size();
    }
  }
  return best;
}

RegistrationResult registerFrames(const std::vector<RegistrationFrame>& frames,
                                  const RegistrationOptions& options) {
  options.validate();
  RegistrationResult result;
  result.offsets.assign(frames.size(), Eigen::Vector3d::Zero());
  const int fixed = fixedIndex(frames, options);
  if (fixed < 0) return result;
  result.fixed_frame = frames[fixed].frame;

  // Ceres's ArctanLoss(a) is rho(s) = a atan(s / a) on the squared norm s, so
  // a = scale^2 puts the scale on the distance (scipy's f_scale). The wrapper
  // lets the refinement swap the scale without rebuilding the problem.
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::LossFunctionWrapper loss(new ceres::ArctanLoss(options.scale * options.scale),
                                  ceres::TAKE_OWNERSHIP);

  std::vector<Eigen::Vector3d>& t = result.offsets;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    for (std::size_t j = i + 1; j < frames.size(); ++j) {
      if (static_cast<int>(i) == fixed)
        addFramePair(problem, &loss, frames[j], t[j].data(), frames[i], t[i].data(), true);
      else
        addFramePair(problem, &loss, frames[i], t[i].data(), frames[j], t[j].data(),
                     static_cast<int>(j) == fixed);
    }
  }
  int parameters = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (static_cast<int>(i) == fixed || !problem.HasParameterBlock(t[i].data())) continue;
    parameters += 3;
    for (int k = 0; k < 3; ++k) {
      problem.SetParameterLowerBound(t[i].data(), k, -options.bound);
      problem.SetParameterUpperBound(t[i].data(), k, options.bound);
    }
  }
  if (parameters == 0) return result;

  ceres::Solver::Summary summary;
  solve(problem, options, summary, result);
  // The refinement narrows the loss: at 7 mm a spurious centroid 1 cm from a
  // fruitlet still has weight rho'(s) ~ 0.2 and drags a frame with few true
  // detections by 1-3 mm; once the wide scale has found the basin, a narrow
  // one keeps only the pairs that already agree.
  if (options.refine) {
    const double narrow = options.refine_scale.value_or(refinementScale(frames, t, options.scale));
    if (narrow < options.scale) {
      loss.Reset(new ceres::ArctanLoss(narrow * narrow), ceres::TAKE_OWNERSHIP);
      solve(problem, options, summary, result);
      result.refine_scale = narrow;
    }
  }
  const double last_scale = result.refine_scale > 0 ? result.refine_scale : options.scale;
  result.initial_cost = registrationCost(
      frames, std::vector<Eigen::Vector3d>(frames.size(), Eigen::Vector3d::Zero()), last_scale);
  result.final_cost = summary.final_cost;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  if (options.mean_frame) result.offsets = meanFrameOffsets(frames, result.offsets);
  return result;
}

std::vector<Eigen::Vector3d> meanFrameOffsets(const std::vector<RegistrationFrame>& frames,
                                              const std::vector<Eigen::Vector3d>& offsets) {
  const std::vector<Eigen::Vector3d> shifts = worldShifts(frames, offsets);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  std::size_t centroids = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    weighted += static_cast<double>(frames[i].centroids.size()) * shifts[i];
    centroids += frames[i].centroids.size();
  }
  if (centroids == 0) return offsets;
  const Eigen::Vector3d mean_shift = weighted / static_cast<double>(centroids);
  std::vector<Eigen::Vector3d> moved(offsets.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    moved[i] = offsets[i] - frames[i].rotation.transpose() * mean_shift;
  return moved;
}

double refinementScale(const std::vector<RegistrationFrame>& frames,
                       const std::vector<Eigen::Vector3d>& offsets, double scale) {
  const std::vector<Eigen::Vector3d> shifts = worldShifts(frames, offsets);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = 0; j < frames.size(); ++j) {
      if (i == j || frames[j].centroids.empty()) continue;
      for (const Eigen::Vector3d& c_i : frames[i].centroids) {
        double best = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d& c_j : frames[j].centroids)
          best = std::min(best, ((c_i + shifts[i]) - (c_j + shifts[j])).norm());
        if (best < scale) nearest.push_back(best);
      }
    }
  if (nearest.empty()) return scale;
  const auto middle = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), middle, nearest.end());
  return std::clamp(kRefineSpread * *middle, kMinRefineScale, scale);
}

double registrationCost(const std::vector<RegistrationFrame>& frames,
                        const std::vector<Eigen::Vector3d>& offsets, double scale) {
  const std::vector<Eigen::Vector3d> shifts = worldShifts(frames, offsets);
  const double a = scale * scale;
  double cost = 0;
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t j = i + 1; j < frames.size(); ++j)
      for (const Eigen::Vector3d& c_i : frames[i].centroids)
        for (const Eigen::Vector3d& c_j : frames[j].centroids)
          cost += a * std::atan(((c_i + shifts[i]) - (c_j + shifts[j])).squaredNorm() / a);
  return 0.5 * cost;
}

}  // namespace fvp
