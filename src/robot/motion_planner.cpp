#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/motion_planner.hpp>
#include <mutex>
#include <sstream>

namespace fvp {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// OMPL keeps one process-wide seed for the generators it makes itself (here
// only the pivots of its exact nearest-neighbour structure, which do not change
// answers); fixing it keeps runs alike. The samples that grow the trees come
// from fvp::Rng (JointSampler below), seeded per plan, and the shortcutting is
// ours, so a plan depends only on its inputs and seed.
void quietAndSeedOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(20240607);
  });
}

// Uniform, near-uniform and Gaussian joint samples from fvp::Rng.
class JointSampler : public ob::StateSampler {
 public:
  JointSampler(const ob::StateSpace* space, Rng rng) : ob::StateSampler(space), rng_(rng) {
    const auto& bounds = space->as<ob::RealVectorStateSpace>()->getBounds();
    low_ = bounds.low;
    high_ = bounds.high;
  }
  void sampleUniform(ob::State* state) override {
    double* q = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < low_.size(); ++i) q[i] = rng_.uniform(low_[i], high_[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    double* q = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < low_.size(); ++i)
      q[i] = std::clamp(rng_.uniform(c[i] - distance, c[i] + distance), low_[i], high_[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    double* q = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < low_.size(); ++i)
      q[i] = std::clamp(rng_.normal(c[i], stddev), low_[i], high_[i]);
  }

 private:
  Rng rng_;
  std::vector<double> low_, high_;
};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "LBKPIECE1") return std::make_shared<og::LBKPIECE1>(si);
  if (name == "EST") return std::make_shared<og::EST>(si);
  if (name == "SBL") return std::make_shared<og::SBL>(si);
  throw Error("unknown OMPL planner '" + name +
              "' (RRTConnect, RRT, RRTstar, PRM, KPIECE1, BKPIECE1, LBKPIECE1, EST, SBL)");
}

JointVector toJoints(const ob::State* state) {
  const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const JointVector>(values);
}

std::string describe(const JointVector& q) {
  std::ostringstream out;
  out << "[" << q.transpose() << "]";
  return out.str();
}

PlanResult failure(PlanStatus status, const std::string& reason, Clock::time_point start) {
  PlanResult result;
  result.status = status;
  result.reason = reason;
  result.planning_seconds = secondsSince(start);
  return result;
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Ok:
      return "ok";
    case PlanStatus::StartInvalid:
      return "start invalid";
    case PlanStatus::GoalInvalid:
      return "goal outside joint limits";
    case PlanStatus::GoalUnreachable:
      return "goal unreachable";
    case PlanStatus::GoalInCollision:
      return "goal in collision";
    case PlanStatus::NoPath:
      return "no path within the time limit";
  }
  return "unknown";
}

// What every plan shares: the checker, the joint space with the limits as its
// bounds, and the space information that checks states against both. On the
// heap, so the validity check's pointer survives a move of the planner.
struct MotionPlanner::Ompl {
  explicit Ompl(const CollisionChecker& c)
      : checker(c), space(std::make_shared<ob::RealVectorStateSpace>(kRobotDof)) {
    const RobotModel& model = checker.model();
    ob::RealVectorBounds bounds(kRobotDof);
    for (int i = 0; i < kRobotDof; ++i) {
      bounds.setLow(static_cast<unsigned>(i), model.joints()[static_cast<std::size_t>(i)].lower);
      bounds.setHigh(static_cast<unsigned>(i), model.joints()[static_cast<std::size_t>(i)].upper);
    }
    space->setBounds(bounds);
    info = std::make_shared<ob::SpaceInformation>(space);
    info->setStateValidityChecker([this](const ob::State* state) {
      const JointVector q = toJoints(state);
      return checker.model().withinLimits(q) && !checker.inCollision(q);
    });
  }

  CollisionChecker checker;
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr info;
  std::mutex plan_mutex;  // a plan sets the space's sampler seed and the check resolution
};

MotionPlanner::MotionPlanner(const CollisionChecker& checker)
    : ompl_(std::make_unique<Ompl>(checker)), ik_(checker.model()) {
  quietAndSeedOmpl();
}
MotionPlanner::~MotionPlanner() = default;
MotionPlanner::MotionPlanner(MotionPlanner&&) noexcept = default;

CollisionChecker& MotionPlanner::checker() { return ompl_->checker; }
const CollisionChecker& MotionPlanner::checker() const { return ompl_->checker; }

bool MotionPlanner::pathValid(const std::vector<JointVector>& path, double resolution) const {
  if (!(resolution > 0.0)) throw Error("path check resolution must be positive");
  const RobotModel& model = checker().model();
  const auto valid = [&](const JointVector& q) {
    return model.withinLimits(q) && !checker().inCollision(q);
  };
  if (path.empty()) return false;
  if (!valid(path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const JointVector delta = path[i] - path[i - 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / resolution)));
    for (int k = 1; k <= steps; ++k)
      if (!valid(path[i - 1] + delta * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

std::vector<JointVector> MotionPlanner::shortcut(std::vector<JointVector> path, double resolution,
                                                 int attempts, Rng& rng) const {
  const JointVector speed = checker().model().velocityLimits();
  const auto cost = [&](const JointVector& a, const JointVector& b) {
    return travelTime(a, b, speed);
  };
  // Greedy: from each kept waypoint jump to the farthest one in straight reach.
  const auto greedy = [&](const std::vector<JointVector>& in) {
    std::vector<JointVector> out{in.front()};
    std::size_t i = 0;
    while (i + 1 < in.size()) {
      std::size_t j = in.size() - 1;
      while (j > i + 1 && !pathValid({in[i], in[j]}, resolution)) --j;
      out.push_back(in[j]);
      i = j;
    }
    return out;
  };
  if (path.size() < 3) return path;
  path = greedy(path);
  // Random shortcuts between points inside two different segments.
  for (int attempt = 0; attempt < attempts && path.size() >= 3; ++attempt) {
    const auto segments = static_cast<std::int64_t>(path.size() - 1);
    std::int64_t a = rng.integer(0, segments - 1), b = rng.integer(0, segments - 1);
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    const double ta = rng.uniform(), tb = rng.uniform();
    const JointVector pa = path[ia] + ta * (path[ia + 1] - path[ia]);
    const JointVector pb = path[ib] + tb * (path[ib + 1] - path[ib]);
    double before = cost(pa, path[ia + 1]) + cost(path[ib], pb);
    for (std::size_t k = ia + 1; k < ib; ++k) before += cost(path[k], path[k + 1]);
    if (cost(pa, pb) >= before - 1e-9 || !pathValid({pa, pb}, resolution)) continue;
    std::vector<JointVector> shorter(path.begin(), path.begin() + a + 1);
    shorter.push_back(pa);
    shorter.push_back(pb);
    shorter.insert(shorter.end(), path.begin() + b + 1, path.end());
    path = std::move(shorter);
  }
  return greedy(path);
}

std::vector<JointVector> MotionPlanner::search(const JointVector& start, const JointVector& goal,
                                               const PlanOptions& options) const {
  const std::lock_guard<std::mutex> lock(ompl_->plan_mutex);
  const auto& space = ompl_->space;
  // The samples that grow the trees come from this plan's seed.
  auto samplers = std::make_shared<std::uint64_t>(0);
  const Rng rng(options.seed);
  space->setStateSamplerAllocator([rng, samplers](const ob::StateSpace* s) {
    return std::make_shared<JointSampler>(s, rng.fork((*samplers)++));
  });
  // OMPL's resolution is a fraction of the space's extent, measured along
  // the straight line: a Euclidean step <= check_resolution bounds every joint's step.
  ompl_->info->setStateValidityCheckingResolution(options.check_resolution /
                                                  space->getMaximumExtent());
  ompl_->info->setup();  // the space's segment length follows the new resolution
  auto problem = std::make_shared<ob::ProblemDefinition>(ompl_->info);
  ob::ScopedState<> from(space), to(space);
  for (int i = 0; i < kRobotDof; ++i) {
    from[static_cast<unsigned>(i)] = start[i];
    to[static_cast<unsigned>(i)] = goal[i];
  }
  problem->setStartAndGoalStates(from, to);
  const ob::PlannerPtr planner = makePlanner(options.planner, ompl_->info);
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(options.time_limit);
  std::vector<JointVector> waypoints;
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !problem->hasExactSolution()) return waypoints;
  for (const ob::State* state : problem->getSolutionPath()->as<og::PathGeometric>()->getStates())
    waypoints.push_back(toJoints(state));
  return waypoints;
}

PlanResult MotionPlanner::plan(const JointVector& start, const JointVector& goal,
                               const PlanOptions& options) const {
  options.validate();
  const auto began = Clock::now();
  const RobotModel& model = checker().model();
  if (!model.withinLimits(start))
    return failure(PlanStatus::StartInvalid,
                   "start " + describe(start) + " is outside the joint limits", began);
  if (const auto contact = checker().firstContact(start))
    return failure(PlanStatus::StartInvalid,
                   "start is in collision (" + contact->first + " with " + contact->second + ")",
                   began);
  if (!model.withinLimits(goal))
    return failure(PlanStatus::GoalInvalid,
                   "goal " + describe(goal) + " is outside the joint limits", began);
  if (const auto contact = checker().firstContact(goal))
    return failure(PlanStatus::GoalInCollision,
                   "goal is in collision (" + contact->first + " with " + contact->second + ")",
                   began);

  std::vector<JointVector> waypoints;
  if (pathValid({start, goal}, options.check_resolution)) {
    waypoints = {start, goal};  // the straight line is free: nothing to search
  } else {
    waypoints = search(start, goal, options);
    if (waypoints.empty()) {
      std::ostringstream reason;
      reason << options.planner << " found no path within " << options.time_limit << " s";
      return failure(PlanStatus::NoPath, reason.str(), began);
    }
    if (options.simplify) {
      Rng rng = Rng(options.seed).fork(0x5105);
      waypoints = shortcut(waypoints, options.check_resolution, options.simplify_attempts, rng);
    }
    // OMPL checks motions at the same resolution but Euclidean; recheck
    // per joint so the executed straight segments are known to be free.
    if (!pathValid(waypoints, options.check_resolution))
      return failure(PlanStatus::NoPath, "the planned path failed the collision re-check", began);
  }
  PlanResult result;
  result.status = PlanStatus::Ok;
  result.goal = goal;
  result.trajectory =
      Trajectory::fromPath(waypoints, model.velocityLimits(), model.accelerationLimits());
  result.planning_seconds = secondsSince(began);
  return result;
}

PlanResult MotionPlanner::planToPose(const JointVector& start, const Pose& camera_goal,
                                     const PlanOptions& options) const {
  const auto began = Clock::now();
  const IkResult ik = ik_.solve(camera_goal, start, &checker(), options.ik);
  if (!ik.ok())
    return failure(ik.status == IkResult::Status::Unreachable ? PlanStatus::GoalUnreachable
                                                              : PlanStatus::GoalInCollision,
                   ik.reason, began);
  PlanResult result = plan(start, ik.joints, options);
  result.planning_seconds = secondsSince(began);
  return result;
}

}  // namespace fvp
