// A robot program that links fvp::planning alone: loads the robot with its
// joint limits and times a move, with no simulator (and so no Embree) loaded.
#include <fvp/planning/session.hpp>
#include <iostream>

int main() {
  const fvp::RobotModel robot = fvp::loadSessionRobot(fvp::SessionConfig{});
  fvp::JointVector goal = fvp::JointVector::Zero();
  goal[1] = 1.0;
  const fvp::Trajectory move = fvp::Trajectory::fromPath(
      {fvp::JointVector::Zero(), goal}, robot.velocityLimits(), robot.accelerationLimits());
  std::cout << "planning consumer: 1 rad of shoulder pan takes " << move.duration() << " s\n";
  return move.duration() > 0 ? 0 : 1;
}
