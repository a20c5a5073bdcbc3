#pragma once
// A closed-loop session in simulation: the UR5 + slider stands in front of
// the tree facing the target cluster (robot side y < 0), the first view that
// is reachable and shows the tag and a cluster starts the session, and then
// the Session of fvp/planning/session.hpp runs with the simulated camera and
// an InstantRobot. Also writes the scene's ground_truth.yaml.

#include <fvp/planning/robot_setup.hpp>
#include <fvp/planning/session.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>

namespace fvp::sim {

struct SessionOptions {
  RenderOptions render;            // wind and noise on by default
  double initial_distance = 0.35;  // first view: this far in front of the target cluster
  RobotPlacement placement;
};

/// The first views tried, in order: in front of the target cluster at
/// `distance`, then farther, then swung sideways and up/down about the
/// cluster (leaves may hide it from straight ahead).
std::vector<Pose> initialViews(const Scene& scene, double distance);

/// The robot's base for `scene`: facing its target cluster from -y.
Pose sessionRobotBase(const Scene& scene, const RobotModel& model, const RobotPlacement& placement);

}  // namespace fvp::sim

namespace fvp {

/// Runs one session on `scene` and writes its output folder, which must not
/// already hold frames. Throws fvp::Error when the robot cannot reach a first
/// view or no target cluster is found from any.
RunResult runSession(const sim::Scene& scene, const SessionConfig& config,
                     const sim::SessionOptions& options = {});

}  // namespace fvp
