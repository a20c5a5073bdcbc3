#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/robot_model.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RobotModel, LoadsTheSliderAndSixArmJointsInChainOrder) {
  const RobotModel& model = test::robot();
  ASSERT_EQ(model.joints().size(), 7u);
  const char* names[] = {"slider_joint", "shoulder_pan_joint", "shoulder_lift_joint",
                         "elbow_joint",  "wrist_1_joint",      "wrist_2_joint",
                         "wrist_3_joint"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model.joints()[i].name, names[i]);
  EXPECT_TRUE(model.joints()[0].prismatic);
  EXPECT_NEAR(model.joints()[0].upper - model.joints()[0].lower, 1.0, 1e-12);  // ~1 m of travel
  for (int i = 1; i < 7; ++i) {
    EXPECT_FALSE(model.joints()[i].prismatic);
    EXPECT_DOUBLE_EQ(model.joints()[i].lower, -2 * kPi);
    EXPECT_DOUBLE_EQ(model.joints()[i].upper, 2 * kPi);
    EXPECT_DOUBLE_EQ(model.joints()[i].max_velocity, kPi);  // 180 deg/s
    EXPECT_GT(model.joints()[i].max_acceleration, 0.0);
  }
  EXPECT_EQ(model.links()[model.cameraLink()].name, "camera_left_optical_frame");
  // Parents come before children.
  for (std::size_t i = 0; i < model.links().size(); ++i)
    EXPECT_LT(model.links()[i].parent, static_cast<int>(i));
}

TEST(RobotModel, FlangeMatchesAnIndependentDhTable) {
  const RobotModel& model = test::robot();
  Rng rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointVector q = model.randomConfiguration(rng);
    const Pose flange = model.linkPoseInBase(q, model.armBaseLink()).inverse() *
                        model.linkPoseInBase(q, model.flangeLink());
    const Eigen::Matrix4d dh = test::ur5Dh(q.tail<6>());
    worst = std::max(worst, (flange.matrix() - dh).cwiseAbs().maxCoeff());
  }
  RecordProperty("worst_matrix_entry_error", test::sci(worst));
  EXPECT_LT(worst, 1e-9);
}

TEST(RobotModel, CameraPoseInTheWorldMatchesTheDhChainAndBasePose) {
  RobotModel model = test::robot();
  Pose base = Pose::Identity();
  base.translate(Eigen::Vector3d(1.5, -0.7, 0.4));
  base.rotate(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()));
  model.setBasePose(base);
  Rng rng(8);
  double worst_position = 0.0, worst_rotation = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointVector q = model.randomConfiguration(rng);
    const Pose camera = model.cameraPose(q);
    const Eigen::Matrix4d expected = base.matrix() * test::cameraInBase(q);
    worst_position =
        std::max(worst_position, (camera.translation() - expected.block<3, 1>(0, 3)).norm());
    worst_rotation = std::max(worst_rotation,
                              (camera.linear() - expected.block<3, 3>(0, 0)).cwiseAbs().maxCoeff());
    // linkPoses agrees with cameraPose.
    if (trial % 100 == 0) {
      EXPECT_LT((model.linkPoses(q)[model.cameraLink()].matrix() - camera.matrix()).norm(), 1e-12);
    }
  }
  RecordProperty("worst_position_error_m", test::sci(worst_position));
  RecordProperty("worst_rotation_entry_error", test::sci(worst_rotation));
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
}

TEST(RobotModel, RandomConfigurationsStayWithinLimits) {
  const RobotModel& model = test::robot();
  Rng rng(3);
  JointVector low = model.upperLimits(), high = model.lowerLimits();
  for (int i = 0; i < 5000; ++i) {
    const JointVector q = model.randomConfiguration(rng);
    ASSERT_TRUE(model.withinLimits(q));
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  // Uniform over the range: 5000 samples come within 1 % of both ends.
  const JointVector range = model.upperLimits() - model.lowerLimits();
  EXPECT_LT(((low - model.lowerLimits()).cwiseQuotient(range)).maxCoeff(), 0.01);
  EXPECT_LT(((model.upperLimits() - high).cwiseQuotient(range)).maxCoeff(), 0.01);
  JointVector outside = JointVector::Zero();
  outside[0] = 0.6;
  EXPECT_FALSE(model.withinLimits(outside));
}

TEST(RobotModel, AdjacencyJoinsRigidBodiesAndTheirJointNeighbours) {
  const RobotModel& model = test::robot();
  const auto id = [&](const char* name) { return model.linkIndex(name); };
  EXPECT_TRUE(model.adjacent(id("slider_carriage"), id("base_link")));  // fixed together
  EXPECT_TRUE(model.adjacent(id("wrist_3_link"), id("camera_link")));   // via tool0, fixed
  EXPECT_TRUE(model.adjacent(id("forearm_link"), id("wrist_1_link")));  // one joint apart
  EXPECT_TRUE(model.adjacent(id("slider_base"), id("base_link")));      // slider joint
  EXPECT_FALSE(model.adjacent(id("forearm_link"), id("wrist_2_link")));
  EXPECT_FALSE(model.adjacent(id("slider_base"), id("shoulder_link")));
  EXPECT_FALSE(model.adjacent(id("wrist_1_link"), id("camera_link")));
}

std::string urdfText() {
  std::ifstream in(test::urdfPath());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RobotModel, BadInputThrowsErrorsNamingTheFile) {
  EXPECT_THROW(RobotModel::load("/nonexistent/robot.urdf"), Error);
  EXPECT_THROW(RobotModel::parse("<robot name='x'><link", "broken.urdf"), Error);
  try {
    RobotModel::parse("<robot name='one'><link name='a'/></robot>", "tiny.urdf");
    FAIL() << "a robot without joints was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), "tiny.urdf");
  }
  // A camera frame that does not exist.
  RobotModel::LoadOptions options;
  options.camera_link = "no_such_link";
  EXPECT_THROW(RobotModel::parse(urdfText(), "ur5_slider.urdf", options), Error);
  // A mesh collision is not a primitive.
  std::string text = urdfText();
  const std::string box = "<box size=\"0.22 0.22 0.03\"/>";
  text.replace(text.find(box), box.size(), "<mesh filename=\"carriage.stl\"/>");
  EXPECT_THROW(RobotModel::parse(text, "mesh.urdf"), Error);
  // A name ending in a cut-short UTF-8 sequence (TinyXML would read past the text).
  text = urdfText();
  text.replace(text.find("<joint name=\""), 13, "<joint name=\"s\xE9\xE9");
  try {
    RobotModel::parse(text, "accented.urdf");
    FAIL() << "text that is not UTF-8 was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), "accented.urdf");
    EXPECT_NE(std::string(e.what()).find("not UTF-8"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fvp
