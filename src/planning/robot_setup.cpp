#include <Eigen/Geometry>
#include <fvp/core/error.hpp>
#include <fvp/planning/robot_setup.hpp>

namespace fvp {

Pose robotBasePose(const RobotModel& model, const Eigen::Vector3d& target,
                   const Eigen::Vector3d& robot_side, const RobotPlacement& placement) {
  Eigen::Vector3d side(robot_side.x(), robot_side.y(), 0.0);
  if (!(side.norm() > 1e-9)) throw Error("robot placement: the robot side is vertical or zero");
  side.normalize();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Pose base = Pose::Identity();
  base.linear().col(0) = up.cross(side);  // rail axis, horizontal, perpendicular to the side
  base.linear().col(1) = up.cross(base.linear().col(0));
  base.linear().col(2) = up;
  // Where the arm base sits in the slider base frame at slider position 0.
  const Eigen::Vector3d arm_in_base =
      model.linkPoseInBase(JointVector::Zero(), model.armBaseLink()).translation();
  const Eigen::Vector3d arm_world =
      target + placement.standoff * side + placement.height_offset * up;
  base.translation() = arm_world - base.linear() * arm_in_base;
  return base;
}

}  // namespace fvp
