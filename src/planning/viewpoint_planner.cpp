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
                                                bool fallback) {
  const SamplingConfig& s = config_.sampling;
  switch (config_.sampler) {
    case SamplerKind::RoiFibonacci:
    case SamplerKind::RoiRandom: {
      std::vector<Eigen::Vector3d> targets;
      if (!fallback) targets = roiFrontierTargets(map);
      round.targets = targets.size();
      if (targets.empty()) {
        round.fallback = true;
        return sampleAroundRegion(attention_, s, robot_side_, rng_);
      }
      return config_.sampler == SamplerKind::RoiFibonacci
                 ? sampleFibonacciAroundTargets(targets, s, robot_side_, rng_)
                 : sampleRandomAroundTargets(targets, s, robot_side_, rng_);
    }
    case SamplerKind::RandomSphere:
      return sampleRandomOnSphere(attention_, s, robot_side_, rng_);
    case SamplerKind::EvenSphere:
      round.exhausted = next_even_ >= even_sphere_.size();
      return {even_sphere_.begin() + static_cast<std::ptrdiff_t>(next_even_), even_sphere_.end()};
  }
  return {};
}

void ViewpointPlanner::score(const DualMap& map, const StereoCamera& camera, const Pose& current,
                             unsigned threads, std::vector<Candidate>& candidates) const {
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
    c.ig = config_.gain_kind == GainKind::Attention ? c.gain.attention : c.gain.unknown;
    setUtility(c, current.translation(), config_.alpha);
  }
}

ProposalRound ViewpointPlanner::propose(const DualMap& map, const StereoCamera& camera,
                                        const Pose& current, const WorkspaceTree* workspace,
                                        unsigned threads, bool fallback) {
  ProposalRound round;
  const CpuStopwatch sampling;
  if (config_.sampler == SamplerKind::EvenSphere && !even_ordered_) orderEvenSphere(current);
  round.candidates = sample(map, round, fallback);
  round.sampled = round.candidates.size();
  if (workspace) keepInWorkspace(round.candidates, *workspace);
  round.sampling_seconds = sampling.seconds();
  const CpuStopwatch gain;
  score(map, camera, current, threads, round.candidates);
  round.gain_seconds = gain.seconds();
  return round;
}

void ViewpointPlanner::orderEvenSphere(const Pose& current) {
  std::vector<Eigen::Vector3d> eyes;
  for (const Candidate& c : even_sphere_) eyes.push_back(c.position());
  std::vector<Candidate> ordered;
  for (const std::size_t i : shortTour(current.translation(), eyes)) {
    ordered.push_back(even_sphere_[i]);
    ordered.back().index = static_cast<int>(ordered.size()) - 1;
  }
  even_sphere_ = std::move(ordered);
  even_ordered_ = true;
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
