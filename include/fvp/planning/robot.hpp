#pragma once
// What the closed loop needs of a robot: its joints, and to execute a timed
// joint trajectory. A ROS or vendor-SDK driver implements this; InstantRobot
// (below) is the simulated one, which is at the goal at once and reports the
// trajectory's own duration.

#include <fvp/robot/joints.hpp>
#include <fvp/robot/trajectory.hpp>

namespace fvp {

class Robot {
 public:
  virtual ~Robot() = default;
  /// The current joint positions (JointVector order: slider, then the UR5's six).
  virtual JointVector joints() const = 0;
  /// Moves along `trajectory`, which starts at joints(); returns the seconds
  /// the motion took.
  virtual double execute(const Trajectory& trajectory) = 0;
};

class InstantRobot : public Robot {
 public:
  explicit InstantRobot(const JointVector& joints = JointVector::Zero()) : joints_(joints) {}
  JointVector joints() const override { return joints_; }
  double execute(const Trajectory& trajectory) override {
    if (!trajectory.empty()) joints_ = trajectory.waypoints().back();
    return trajectory.duration();
  }
  /// Puts the robot somewhere without a trajectory (an operator's placement).
  void place(const JointVector& joints) { joints_ = joints; }

 private:
  JointVector joints_;
};

}  // namespace fvp
