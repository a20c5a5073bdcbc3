#pragma once
// The robot's kinematic tree and collision geometry, loaded from a URDF
// (data/robots/ur5_slider.urdf): a prismatic slider carrying a UR5 with a
// stereo camera at the flange. Forward kinematics to every link and to the
// camera's left optical frame (x right, y down, z forward).
//
// The robot is placed in the world by its base pose (world <- slider base
// link), so the same model serves any placement in front of a tree.

#include <filesystem>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/robot/joints.hpp>
#include <string>
#include <vector>

namespace fvp {

/// One actuated joint (the order of JointVector).
struct RobotJoint {
  std::string name;
  bool prismatic = false;
  double lower = 0.0, upper = 0.0;  // position limits, m or rad
  double max_velocity = 0.0;        // m/s or rad/s (URDF <limit velocity>)
  double max_acceleration = 0.0;    // m/s^2 or rad/s^2 (URDF has none: see LoadOptions)
};

/// A collision primitive in its link's frame.
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere };
  Type type = Type::Box;
  /// Box: edge lengths x, y, z. Cylinder: radius, length (along its z), 0.
  /// Sphere: radius, 0, 0.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose origin = Pose::Identity();  // link <- shape
};

/// A link of the kinematic tree. Links are stored parents first.
struct RobotLink {
  std::string name;
  int parent = -1;                       // index into links(), -1 for the root
  Pose joint_origin = Pose::Identity();  // parent link <- joint frame at zero position
  int joint = -1;                        // index into joints() moving this link, -1 = fixed
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // joint axis in the joint frame
  std::vector<CollisionShape> shapes;               // collision geometry in this link's frame
};

class RobotModel {
 public:
  /// Link names the model looks for, and what URDF does not hold.
  struct LoadOptions {
    std::string camera_link = "camera_left_optical_frame";
    std::string arm_base_link = "base_link";           // UR5 DH frame 0
    std::string flange_link = "tool0";                 // UR5 DH frame 6
    double revolute_acceleration = 3.141592653589793;  // rad/s^2 for every revolute joint
    double prismatic_acceleration = 1.0;               // m/s^2 for the slider
  };

  /// Parses a URDF file. The chain from the root to the camera link must hold
  /// exactly one prismatic joint followed by six revolute joints (the actuated
  /// joints, in that order); every joint off that chain must be fixed.
  /// Throws fvp::Error(path, what is wrong).
  static RobotModel load(const std::filesystem::path& urdf, const LoadOptions& options);
  static RobotModel load(const std::filesystem::path& urdf);
  /// The same from URDF text; `what` names it in errors.
  static RobotModel parse(const std::string& urdf_xml, const std::string& what,
                          const LoadOptions& options);
  static RobotModel parse(const std::string& urdf_xml, const std::string& what);

  const std::string& name() const { return name_; }
  const std::filesystem::path& source() const { return source_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  const std::vector<RobotLink>& links() const { return links_; }
  /// Index of the link called `name`, or -1.
  int linkIndex(const std::string& name) const;
  int cameraLink() const { return camera_link_; }
  int armBaseLink() const { return arm_base_link_; }
  int flangeLink() const { return flange_link_; }

  /// world <- root (slider base) link. Identity by default.
  void setBasePose(const Pose& world_from_base) { base_pose_ = world_from_base; }
  const Pose& basePose() const { return base_pose_; }

  /// world <- link for every link (same order as links()).
  std::vector<Pose> linkPoses(const JointVector& q) const;
  /// Same, written into `poses` (resized) to avoid allocation in hot loops.
  void linkPoses(const JointVector& q, std::vector<Pose>& poses) const;
  /// world <- camera left optical frame.
  Pose cameraPose(const JointVector& q) const;
  /// root <- link of one link (no base pose).
  Pose linkPoseInBase(const JointVector& q, int link) const;

  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  JointVector velocityLimits() const;
  JointVector accelerationLimits() const;
  void setAccelerationLimits(const JointVector& limits);
  /// Replaces the URDF's velocity limits (e.g. from a JointLimits file); all positive.
  void setVelocityLimits(const JointVector& limits);
  /// Every joint within [lower - tolerance, upper + tolerance].
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  /// Uniform within the position limits.
  JointVector randomConfiguration(Rng& rng) const;

  /// True when links a and b may touch by construction: the same rigid body
  /// (joined by fixed joints only) or rigid bodies joined by one moving joint.
  /// Self-collision ignores such pairs.
  bool adjacent(int link_a, int link_b) const;
  /// Index of the rigid body (set of links joined by fixed joints) of a link.
  int rigidBody(int link) const { return rigid_body_[static_cast<std::size_t>(link)]; }

 private:
  RobotModel() = default;
  std::string name_;
  std::filesystem::path source_;
  std::vector<RobotJoint> joints_;
  std::vector<RobotLink> links_;
  std::vector<int> rigid_body_;         // per link
  std::vector<int> rigid_body_parent_;  // per rigid body, -1 for the root body
  int camera_link_ = -1, arm_base_link_ = -1, flange_link_ = -1;
  Pose base_pose_ = Pose::Identity();

  friend class RobotModelBuilder;
};

}  // namespace fvp
