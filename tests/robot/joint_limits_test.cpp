// JointLimits: MoveIt's joint_limits.yaml read, applied to the model, and
// trajectories timed at the paper's UR5 speed (analytic trapezoid times).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/robot/joint_limits.hpp>
#include <fvp/robot/trajectory.hpp>
#include <string>

#include "test_support.hpp"

namespace {

using fvp::JointLimits;

const char* const kArmJoints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                  "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

std::string jointEntry(const std::string& name, const std::string& velocity,
                       const std::string& acceleration, bool has_velocity = true) {
  return "  " + name + ":\n    has_velocity_limits: " + (has_velocity ? "true" : "false") +
         "\n    max_velocity: " + velocity +
         "\n    has_acceleration_limits: true\n    max_acceleration: " + acceleration + "\n";
}

/// A complete file with the given slider and arm limits and scalings.
std::string limitsYaml(const std::string& arm_velocity = "1.1", double velocity_scaling = 1.0,
                       double acceleration_scaling = 1.0) {
  std::string yaml =
      "default_velocity_scaling_factor: " + std::to_string(velocity_scaling) +
      "\ndefault_acceleration_scaling_factor: " + std::to_string(acceleration_scaling) +
      "\njoint_limits:\n";
  yaml += jointEntry("slider_joint", "0.15", "0.5");
  for (const char* joint : kArmJoints) yaml += jointEntry(joint, arm_velocity, "0.25");
  return yaml;
}

std::string problemOf(const std::string& yaml) {
  fvp::RobotModel model = fvp::test::robot();
  try {
    JointLimits::parse(yaml, "limits.yaml").applyTo(model);
  } catch (const fvp::Error& e) {
    return e.what();
  }
  return "";
}

TEST(JointLimits, DefaultFileIsThePaperAuthorsUr5) {
  fvp::RobotModel model = fvp::test::robot();
  const auto file = fvp::jointLimitsBeside(fvp::test::urdfPath());
  EXPECT_EQ(file.filename(), "joint_limits.yaml");
  JointLimits::load(file).applyTo(model);
  EXPECT_DOUBLE_EQ(model.velocityLimits()[0], 0.15);
  EXPECT_DOUBLE_EQ(model.accelerationLimits()[0], 0.5);
  for (int i = 1; i < fvp::kRobotDof; ++i) {
    EXPECT_DOUBLE_EQ(model.velocityLimits()[i], 1.1) << i;
    EXPECT_DOUBLE_EQ(model.accelerationLimits()[i], 0.25) << i;
  }
}

TEST(JointLimits, FastFileIsTheUrdfSpeed) {
  fvp::RobotModel model = fvp::test::robot();
  const fvp::JointVector urdf_velocity = model.velocityLimits();
  JointLimits::load(std::string(FVP_SOURCE_DIR) + "/data/robots/joint_limits_fast.yaml")
      .applyTo(model);
  for (int i = 1; i < fvp::kRobotDof; ++i) {
    EXPECT_DOUBLE_EQ(model.velocityLimits()[i], M_PI);
    EXPECT_DOUBLE_EQ(model.velocityLimits()[i], urdf_velocity[i]);
    EXPECT_DOUBLE_EQ(model.accelerationLimits()[i], M_PI);
  }
  EXPECT_DOUBLE_EQ(model.velocityLimits()[0], 0.5);
  EXPECT_DOUBLE_EQ(model.accelerationLimits()[0], 1.0);
}

TEST(JointLimits, TrajectoriesAreTimedAtTheLimits) {
  fvp::RobotModel model = fvp::test::robot();
  JointLimits::parse(limitsYaml(), "limits.yaml").applyTo(model);
  // One rad of shoulder pan at 1.1 rad/s, 0.25 rad/s^2: the ramp to 1.1 rad/s
  // would cover 2.42 rad, so the profile is a triangle of 2 sqrt(1 / 0.25) s.
  fvp::JointVector goal = fvp::JointVector::Zero();
  goal[1] = 1.0;
  const auto short_move = fvp::Trajectory::fromPath(
      {fvp::JointVector::Zero(), goal}, model.velocityLimits(), model.accelerationLimits());
  EXPECT_NEAR(short_move.duration(), 4.0, 1e-9);
  // Six rad: two ramps of 4.4 s cover 4.84 rad, the other 1.16 rad are
  // cruised at 1.1 rad/s, so T = 6 / 1.1 + 1.1 / 0.25.
  goal[1] = 6.0;
  const auto long_move = fvp::Trajectory::fromPath(
      {fvp::JointVector::Zero(), goal}, model.velocityLimits(), model.accelerationLimits());
  EXPECT_NEAR(long_move.duration(), 6.0 / 1.1 + 1.1 / 0.25, 1e-9);
}

TEST(JointLimits, ScalingFactorsScaleTheLimits) {
  fvp::RobotModel model = fvp::test::robot();
  JointLimits::parse(limitsYaml("1.1", 0.5, 0.2), "limits.yaml").applyTo(model);
  EXPECT_DOUBLE_EQ(model.velocityLimits()[2], 0.55);
  EXPECT_DOUBLE_EQ(model.accelerationLimits()[2], 0.05);
  EXPECT_DOUBLE_EQ(model.velocityLimits()[0], 0.075);
}

TEST(JointLimits, NoVelocityLimitKeepsTheUrdfs) {
  fvp::RobotModel model = fvp::test::robot();
  std::string yaml = "joint_limits:\n" + jointEntry("slider_joint", "0.15", "0.5");
  for (const char* joint : kArmJoints) yaml += jointEntry(joint, "9", "0.25", false);
  JointLimits::parse(yaml, "limits.yaml").applyTo(model);
  EXPECT_DOUBLE_EQ(model.velocityLimits()[3], M_PI);  // the URDF's
}

TEST(JointLimits, BadInputNamesTheFileAndTheKey) {
  const auto expectProblem = [](const std::string& yaml, const std::string& part) {
    const std::string problem = problemOf(yaml);
    EXPECT_NE(problem.find("limits.yaml"), std::string::npos) << problem;
    EXPECT_NE(problem.find(part), std::string::npos) << "'" << problem << "' lacks " << part;
  };
  std::string missing = limitsYaml();
  missing.erase(missing.find("  elbow_joint:"), jointEntry("elbow_joint", "1.1", "0.25").size());
  expectProblem(missing, "joint_limits.elbow_joint");
  expectProblem(limitsYaml("0"), "max_velocity");
  expectProblem(limitsYaml("-1"), "max_velocity");
  expectProblem(limitsYaml(".nan"), "max_velocity");
  expectProblem(limitsYaml(".inf"), "max_velocity");
  expectProblem(limitsYaml("1.1", 0.0), "default_velocity_scaling_factor");
  expectProblem(limitsYaml("1.1", 1.5), "default_velocity_scaling_factor");
  expectProblem(limitsYaml("1.1", 1.0, 0.0), "default_acceleration_scaling_factor");
  std::string no_acceleration = limitsYaml();
  no_acceleration.replace(no_acceleration.find("has_acceleration_limits: true"), 29,
                          "has_acceleration_limits: false");
  expectProblem(no_acceleration, "has_acceleration_limits");
  expectProblem("joint_limits: [1, 2]", "joint_limits");
  expectProblem("velocity: 3", "joint_limits");
  expectProblem("joint_limits: {a: [", "invalid YAML");
  EXPECT_TRUE(problemOf(limitsYaml()).empty());
}

TEST(JointLimits, MissingFileIsNamed) {
  try {
    JointLimits::load("/nonexistent/joint_limits.yaml");
    FAIL();
  } catch (const fvp::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/joint_limits.yaml"), std::string::npos);
  }
}

}  // namespace

// Found by fuzz_joint_limits: a joint name that is itself a mapping made
// yaml-cpp throw its own conversion error, which named no file.
TEST(JointLimits, AJointNameThatIsNotAStringIsAnErrorNamingTheFile) {
  const std::string yaml =
      "joint_limits:\n  ? {a: 1}\n  : {has_velocity_limits: true, max_velocity: 1,\n"
      "     has_acceleration_limits: true, max_acceleration: 1}\n";
  try {
    fvp::JointLimits::parse(yaml, "limits.yaml");
    ADD_FAILURE() << "a mapping as a joint name was accepted";
  } catch (const fvp::Error& e) {
    EXPECT_EQ(e.path(), "limits.yaml");
    EXPECT_NE(e.problem().find("joint names"), std::string::npos) << e.what();
  }
}
