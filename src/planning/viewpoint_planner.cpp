#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/map/frontiers.hpp>
#include <fvp/planning/budget.hpp>
#include <fvp/planning/tour.hpp>
#include <fvp/planning/utility_heap.hpp>
#include <fvp/planning/viewpoint_planner.hpp>
#include <fvp/robot/workspace_tree.hpp>
#include <limits>

namespace fvp {

ViewpointPlanner::ViewpointPlanner(PlannerConfig config, const AttentionRegion& attention,
                                   const Eigen::Vector3d& robot_side, std::uint64_t seed)
    : config_(std::move(config)), attention_(attention), rng_(seed) {
  if (!(robot_side.norm() > 1e-9)) throw Error("planner: the robot side direction is zero");
  robot_side_ = robot_side.normalized();
  if (config_.sampler == SamplerKind::EvenSphere)
    even_sphere_ = evenSphereViewpoints(attention_, config_.sampling, robot_side_);
}

double ViewpointPlanner::threshold() const {
  return config_.usesGain() ? config_.threshold : -std::numeric_limits<double>::infinity();
}

std::vector<Candidate> ViewpointPlanner::sample(const DualMap& map, ProposalRound& round,
                                                bool fallback, const WholeViewInputs& whole) {
  const SamplingConfig& s = config_.sampling;
  switch (config_.sampler) {
    case SamplerKind::RoiFibonacci:
    case SamplerKind::RoiRandom: {
      std::vector<Eigen::Vector3d> targets;
      if (!fallback) targets = roiFrontierTargets(map);
      round.targets = targets.size();
      std::vector<Candidate> candidates;
      if (targets.empty()) {
        round.fallback = true;
        candidates = sampleAroundRegion(attention_, s, robot_side_, rng_);
      } else {
        candidates = config_.sampler == SamplerKind::RoiFibonacci
                         ? sampleFibonacciAroundTargets(targets, s, robot_side_, rng_)
                         : sampleRandomAroundTargets(targets, s, robot_side_, rng_);
      }
      if (config_.gain_kind == GainKind::WholeView) addFruitletViews(whole, candidates);
      return candidates;
    }
    case SamplerKind::RandomSphere:
      return sampleRandomOnSphere(attention_, s, robot_side_, rng_);
    case SamplerKind::EvenSphere:
      round.exhausted = next_even_ >= even_sphere_.size();
      return {even_sphere_.begin() + static_cast<std::ptrdiff_t>(next_even_), even_sphere_.end()};
  }
  return {};
}

void ViewpointPlanner::addFruitletViews(const WholeViewInputs& whole,
                                        std::vector<Candidate>& candidates) {
  SamplingConfig around = config_.sampling;
  around.max_targets = std::numeric_limits<int>::max();  // every fruitlet not yet seen whole
  const std::vector<Eigen::Vector3d> fruitlets =
      unfinishedFruitlets(whole.tracks, config_.whole_view);
  std::vector<Candidate> added = sampleFibonacciAroundTargets(fruitlets, around, robot_side_, rng_);
  if (config_.whole_view.region_points > 0) {
    around.fallback_points = config_.whole_view.region_points;
    for (Candidate& c : sampleAroundRegion(attention_, around, robot_side_, rng_))
      added.push_back(std::move(c));
  }
  for (Candidate& c : added) {
    c.index = static_cast<int>(candidates.size());
    candidates.push_back(std::move(c));
  }
}

void ViewpointPlanner::scoreWholeView(const DualMap& map, const StereoCamera& camera,
                                      const WholeViewInputs& whole,
                                      std::vector<Candidate>& candidates) const {
  const WholeViewConfig& w = config_.whole_view;
  for (Candidate& c : candidates) {
    c.whole_gain = wholeViewGain(map, camera, c.pose, whole.tracks, w);
    c.seconds = whole.seconds ? whole.seconds(c.pose) : 1.0;
    c.utility = std::isfinite(c.seconds) && c.seconds > 0
                    ? (c.whole_gain + w.lambda * c.ig) / c.seconds
                    : -std::numeric_limits<double>::infinity();  // unreachable
  }
}

void ViewpointPlanner::score(const DualMap& map, const StereoCamera& camera, const Pose& current,
                             unsigned threads, const WholeViewInputs& whole,
                             std::vector<Candidate>& candidates) const {
  if (!config_.usesGain()) {  // naive samplers: tried in sampling order, utility 0
    for (Candidate& c : candidates) c.cost = (c.position() - current.translation()).norm();
    return;
  }
  std::vector<Pose> poses;
  poses.reserve(candidates.size());
  for (const Candidate& c : candidates) poses.push_back(c.pose);
  const std::vector<ViewpointGain> gains =
      evaluateViewpoints(map, camera, poses, config_.gain, threads);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Candidate& c = candidates[i];
    c.gain = gains[i];
    const bool unknown =
        config_.gain_kind == GainKind::Unknown ||
        (config_.gain_kind == GainKind::WholeView && config_.whole_view.unknown_exploration);
    c.ig = unknown ? c.gain.unknown : c.gain.attention;
    setUtility(c, current.translation(), config_.alpha);
  }
  if (config_.gain_kind == GainKind::WholeView) scoreWholeView(map, camera, whole, candidates);
}

ProposalRound ViewpointPlanner::propose(const DualMap& map, const StereoCamera& camera,
                                        const Pose& current, const WorkspaceTree* workspace,
                                        unsigned threads, bool fallback,
                                        const WholeViewInputs& whole) {
  ProposalRound round;
  const CpuStopwatch sampling;
  if (config_.sampler == SamplerKind::EvenSphere && !tour_start_)
    orderEvenSphere(current.translation());
  round.candidates = sample(map, round, fallback, whole);
  round.sampled = round.candidates.size();
  if (workspace) keepInWorkspace(round.candidates, *workspace);
  round.sampling_seconds = sampling.seconds();
  const CpuStopwatch gain;
  score(map, camera, current, threads, whole, round.candidates);
  round.gain_seconds = gain.seconds();
  return round;
}

void ViewpointPlanner::orderEvenSphere(const Eigen::Vector3d& start) {
  std::vector<Eigen::Vector3d> eyes;
  for (const Candidate& c : even_sphere_) eyes.push_back(c.position());
  std::vector<Candidate> ordered;
  for (const std::size_t i : shortTour(start, eyes)) {
    ordered.push_back(even_sphere_[i]);
    ordered.back().index = static_cast<int>(ordered.size()) - 1;
  }
  even_sphere_ = std::move(ordered);
  tour_start_ = start;
}

void ViewpointPlanner::restore(const State& state) {
  rng_ = Rng::fromState(state.rng);
  next_even_ = state.next_even;
  if (config_.sampler == SamplerKind::EvenSphere) {
    even_sphere_ = evenSphereViewpoints(attention_, config_.sampling, robot_side_);
    tour_start_.reset();
    if (state.tour_start) orderEvenSphere(*state.tour_start);
  }
}

void ViewpointPlanner::roundFinished(const std::optional<Candidate>& executed) {
  if (config_.sampler != SamplerKind::EvenSphere) return;
  next_even_ = executed ? static_cast<std::size_t>(executed->index) + 1 : even_sphere_.size();
}

}  // namespace fvp

namespace fvp {

std::vector<Candidate> rankCandidates(std::vector<Candidate> candidates) {
  UtilityHeap heap(std::move(candidates));
  std::vector<Candidate> ranked;
  ranked.reserve(heap.size());
  while (!heap.empty()) ranked.push_back(heap.pop());
  return ranked;
}

void writeViewpointsCsv(const std::filesystem::path& file, const std::vector<Candidate>& ranked) {
  CsvTable table({"rank", "x", "y", "z", "qw", "qx", "qy", "qz", "target_x", "target_y", "target_z",
                  "distance", "ig", "cost", "utility"});
  int rank = 0;
  for (const Candidate& c : ranked) {
    const Eigen::Vector3d p = c.position();
    const Eigen::Quaterniond q(c.pose.linear());
    auto n = [](double v) { return formatNumber(v); };
    table.addRow({std::to_string(rank++), n(p.x()), n(p.y()), n(p.z()), n(q.w()), n(q.x()),
                  n(q.y()), n(q.z()), n(c.target.x()), n(c.target.y()), n(c.target.z()),
                  n(c.sensor_distance), n(c.ig), n(c.cost), n(c.utility)});
  }
  table.write(file);
}

Eigen::Vector3d robotSideOf(const AttentionRegion& attention, const Pose& camera) {
  Eigen::Vector3d side = attention.tag_pose
                             ? Eigen::Vector3d(attention.tag_pose->linear().col(2))
                             : Eigen::Vector3d(camera.translation() - attention.center);
  side.z() = 0;
  if (side.norm() < 1e-6) side = camera.translation() - attention.center;
  if (side.norm() < 1e-9)
    throw Error("planner: cannot tell the robot side (camera at the region centre)");
  return side.normalized();
}

}  // namespace fvp
