#include <fvp/core/error.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/image_io.hpp>
#include <fvp/robot/collision_checker.hpp>
#include <fvp/robot/inverse_kinematics.hpp>
#include <fvp/sim/capture.hpp>
#include <fvp/sim/sim_camera.hpp>
#include <fvp/sim/sim_session.hpp>

namespace fvp::sim {

std::vector<Pose> initialViews(const Scene& scene, double distance) {
  const Cluster& cluster = scene.clusters.at(static_cast<std::size_t>(scene.target_cluster));
  const Eigen::Vector3d target = cluster.center(scene.fruitlets);
  std::vector<Pose> views;
  for (double d : {distance, distance + 0.07, distance + 0.14})
    views.push_back(frontalView(scene, d));
  const double kSwing = 0.4;  // radians
  const std::pair<double, double> kSwings[] = {
      {kSwing, 0},      {-kSwing, 0},      {0, kSwing},       {0, -kSwing},
      {kSwing, kSwing}, {-kSwing, kSwing}, {kSwing, -kSwing}, {-kSwing, -kSwing}};
  for (double d : {distance, distance + 0.1})
    for (const auto& [yaw, pitch] : kSwings) {
      const Eigen::Vector3d dir(std::sin(yaw) * std::cos(pitch), -std::cos(yaw) * std::cos(pitch),
                                std::sin(pitch));
      views.push_back(lookAt(target + d * dir, target));
    }
  return views;
}

Pose sessionRobotBase(const Scene& scene, const RobotModel& model,
                      const RobotPlacement& placement) {
  const Cluster& cluster = scene.clusters.at(static_cast<std::size_t>(scene.target_cluster));
  return robotBasePose(model, cluster.center(scene.fruitlets), -Eigen::Vector3d::UnitY(),
                       placement);
}

}  // namespace fvp::sim

namespace fvp {

RunResult runSession(const sim::Scene& scene, const SessionConfig& config,
                     const sim::SessionOptions& options) {
  if (scene.clusters.empty()) throw Error("session: the scene has no clusters");
  RobotModel model = loadSessionRobot(config);
  model.setBasePose(sim::sessionRobotBase(scene, model, options.placement));
  Session session(config, std::move(model));
  writeGroundTruth(config.output / "ground_truth.yaml", sim::groundTruth(scene));
  sim::SimCamera camera(scene, config.camera, options.render, sim::sessionCaptureSeed(config.seed));
  InstantRobot robot;

  // The operator's placement: reaching and trying the first views is not
  // charged; the first that is reachable and shows the tag and a cluster is used.
  const InverseKinematics ik(session.robot());
  CollisionChecker checker(session.robot());
  checker.setGroundPlane(0.0);
  const std::filesystem::path failed = config.output / "initial_view_failed.png";
  std::string why = "no initial view is reachable";
  for (const Pose& view : sim::initialViews(scene, options.initial_distance)) {
    const IkResult reached = ik.solve(view, JointVector::Zero(), &checker);
    if (!reached.ok()) continue;
    robot.place(reached.joints);
    camera.setNextFrame(0);  // every try is a candidate frame 0
    CameraFrame frame = camera.capture(session.robot().cameraPose(reached.joints));
    const cv::Mat left = frame.left;
    try {
      session.begin(std::move(frame), reached.joints);
      std::filesystem::remove(failed);
      return runLoop(session, camera, robot);
    } catch (const Error& e) {
      if (session.frames() > 0) throw;  // not the first view's fault
      why = e.problem();
      writeImage(failed, left);
    }
  }
  throw Error("session: initial view: " + why);
}

}  // namespace fvp
