#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/core/utf8.hpp>
#include <fvp/robot/robot_model.hpp>
#include <map>
#include <numeric>
#include <sstream>

namespace fvp {
namespace {

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  double w = 0, x = 0, y = 0, z = 0;
  p.rotation.getQuaternion(x, y, z, w);
  pose.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  return pose;
}

// A URDF <geometry> as an fvp collision primitive; meshes are not supported
// (the model is meant to carry simple primitives only).
CollisionShape toShape(const urdf::Collision& collision, const std::string& link,
                       const std::string& what) {
  CollisionShape shape;
  shape.origin = toPose(collision.origin);
  const urdf::Geometry* geometry = collision.geometry.get();
  if (geometry == nullptr)
    throw Error(what, "link '" + link + "' has a collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.type = CollisionShape::Type::Box;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      shape.type = CollisionShape::Type::Cylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      shape.type = CollisionShape::Type::Sphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      break;
    }
    default:
      throw Error(what,
                  "link '" + link + "': only box, cylinder and sphere collisions are supported");
  }
  if (!(shape.size.maxCoeff() > 0.0) || shape.size.minCoeff() < 0.0)
    throw Error(what, "link '" + link + "' has a collision shape of non-positive size");
  return shape;
}

}  // namespace

// Turns a parsed urdf::ModelInterface into the flat arrays of RobotModel.
class RobotModelBuilder {
 public:
  static RobotModel build(const urdf::ModelInterface& urdf, const std::string& what,
                          const RobotModel::LoadOptions& options) {
    RobotModel model;
    model.name_ = urdf.getName();
    // addLinks recurses per link: bound the tree so no file can exhaust the stack.
    if (urdf.links_.size() > 10000) throw Error(what, "more than 10000 links");
    addLinks(model, *urdf.getRoot(), -1, what);
    model.camera_link_ = requireLink(model, options.camera_link, what);
    model.arm_base_link_ = requireLink(model, options.arm_base_link, what);
    model.flange_link_ = requireLink(model, options.flange_link, what);
    orderJoints(model, options, what);
    buildRigidBodies(model);
    return model;
  }

 private:
  // Depth-first from the root, so that parents come before children.
  static void addLinks(RobotModel& model, const urdf::Link& link, int parent,
                       const std::string& what) {
    RobotLink out;
    out.name = link.name;
    out.parent = parent;
    if (const urdf::Joint* joint = link.parent_joint.get()) {
      out.joint_origin = toPose(joint->parent_to_joint_origin_transform);
      out.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC) {
        if (!joint->limits) throw Error(what, "joint '" + joint->name + "' has no <limit>");
        if (!out.axis.allFinite() || !out.joint_origin.matrix().allFinite())
          throw Error(what, "joint '" + joint->name + "' has a non-finite origin or axis");
        if (out.axis.norm() < 1e-12)
          throw Error(what, "joint '" + joint->name + "' has a zero axis");
        out.axis.normalize();
        RobotJoint actuated;
        actuated.name = joint->name;
        actuated.prismatic = joint->type == urdf::Joint::PRISMATIC;
        actuated.lower = joint->limits->lower;
        actuated.upper = joint->limits->upper;
        actuated.max_velocity = joint->limits->velocity;
        if (!(actuated.upper > actuated.lower) || !std::isfinite(actuated.upper - actuated.lower))
          throw Error(what, "joint '" + joint->name + "' has an empty or infinite position range");
        if (!(actuated.max_velocity > 0.0) || !std::isfinite(actuated.max_velocity))
          throw Error(what, "joint '" + joint->name + "' has no positive velocity limit");
        out.joint = static_cast<int>(model.joints_.size());
        model.joints_.push_back(actuated);
      } else if (joint->type != urdf::Joint::FIXED) {
        throw Error(what, "joint '" + joint->name +
                              "': only revolute, prismatic and fixed joints are supported");
      }
    }
    for (const auto& collision : link.collision_array)
      out.shapes.push_back(toShape(*collision, link.name, what));
    const int index = static_cast<int>(model.links_.size());
    model.links_.push_back(out);
    for (const auto& child : link.child_links) addLinks(model, *child, index, what);
  }

  static int requireLink(const RobotModel& model, const std::string& name,
                         const std::string& what) {
    const int index = model.linkIndex(name);
    if (index < 0) throw Error(what, "no link named '" + name + "'");
    return index;
  }

  // The actuated joints must be exactly the chain root -> camera, one
  // prismatic then six revolute; JointVector follows that order.
  static void orderJoints(RobotModel& model, const RobotModel::LoadOptions& options,
                          const std::string& what) {
    std::vector<int> chain;  // old joint indices, camera -> root
    for (int link = model.camera_link_; link >= 0; link = model.links_[link].parent)
      if (model.links_[link].joint >= 0) chain.push_back(model.links_[link].joint);
    std::reverse(chain.begin(), chain.end());
    if (chain.size() != static_cast<std::size_t>(kRobotDof) || model.joints_.size() != chain.size())
      throw Error(what, "expected exactly " + std::to_string(kRobotDof) +
                            " moving joints, all on the chain to '" + options.camera_link +
                            "' (found " + std::to_string(chain.size()) + " on it, " +
                            std::to_string(model.joints_.size()) + " in all)");
    for (int i = 0; i < kRobotDof; ++i) {
      const bool prismatic = model.joints_[static_cast<std::size_t>(chain[i])].prismatic;
      if (prismatic != (i == 0))
        throw Error(what, "the chain must be one prismatic joint (the slider) then six revolute");
    }
    std::vector<RobotJoint> ordered;
    std::vector<int> new_index(model.joints_.size());
    for (int i = 0; i < kRobotDof; ++i) {
      RobotJoint joint = model.joints_[static_cast<std::size_t>(chain[i])];
      joint.max_acceleration =
          joint.prismatic ? options.prismatic_acceleration : options.revolute_acceleration;
      ordered.push_back(joint);
      new_index[static_cast<std::size_t>(chain[i])] = i;
    }
    for (auto& link : model.links_)
      if (link.joint >= 0) link.joint = new_index[static_cast<std::size_t>(link.joint)];
    model.joints_ = ordered;
  }

  static void buildRigidBodies(RobotModel& model) {
    model.rigid_body_.assign(model.links_.size(), -1);
    for (std::size_t i = 0; i < model.links_.size(); ++i) {
      const RobotLink& link = model.links_[i];
      if (link.parent >= 0 && link.joint < 0) {
        model.rigid_body_[i] = model.rigid_body_[static_cast<std::size_t>(link.parent)];
        continue;
      }
      model.rigid_body_[i] = static_cast<int>(model.rigid_body_parent_.size());
      model.rigid_body_parent_.push_back(
          link.parent >= 0 ? model.rigid_body_[static_cast<std::size_t>(link.parent)] : -1);
    }
  }
};

RobotModel RobotModel::load(const std::filesystem::path& urdf) { return load(urdf, LoadOptions()); }

RobotModel RobotModel::load(const std::filesystem::path& urdf, const LoadOptions& options) {
  std::ifstream in(urdf);
  if (!in) throw Error(urdf, "cannot open the URDF");
  std::stringstream text;
  text << in.rdbuf();
  RobotModel model = parse(text.str(), urdf.string(), options);
  model.source_ = urdf;
  return model;
}

RobotModel RobotModel::parse(const std::string& urdf_xml, const std::string& what) {
  return parse(urdf_xml, what, LoadOptions());
}

RobotModel RobotModel::parse(const std::string& urdf_xml, const std::string& what,
                             const LoadOptions& options) {
  if (const auto bad = firstInvalidUtf8(urdf_xml))
    throw Error(what, "not UTF-8 text (byte " + std::to_string(*bad) + ")");
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf || !urdf->getRoot()) throw Error(what, "not a valid URDF robot");
  RobotModel model = RobotModelBuilder::build(*urdf, what, options);
  model.source_ = what;
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

void RobotModel::linkPoses(const JointVector& q, std::vector<Pose>& poses) const {
  poses.resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const RobotLink& link = links_[i];
    Pose pose = link.parent < 0 ? base_pose_
                                : poses[static_cast<std::size_t>(link.parent)] * link.joint_origin;
    if (link.joint >= 0) {
      const double value = q[link.joint];
      if (joints_[static_cast<std::size_t>(link.joint)].prismatic)
        pose.translate(link.axis * value);
      else
        pose.rotate(Eigen::AngleAxisd(value, link.axis));
    }
    poses[i] = pose;
  }
}

std::vector<Pose> RobotModel::linkPoses(const JointVector& q) const {
  std::vector<Pose> poses;
  linkPoses(q, poses);
  return poses;
}

Pose RobotModel::linkPoseInBase(const JointVector& q, int link) const {
  // Walk up to the root, then compose downwards.
  std::vector<int> chain;
  for (int i = link; i >= 0; i = links_[static_cast<std::size_t>(i)].parent) chain.push_back(i);
  Pose pose = Pose::Identity();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const RobotLink& l = links_[static_cast<std::size_t>(*it)];
    if (l.parent >= 0) pose = pose * l.joint_origin;
    if (l.joint >= 0) {
      if (joints_[static_cast<std::size_t>(l.joint)].prismatic)
        pose.translate(l.axis * q[l.joint]);
      else
        pose.rotate(Eigen::AngleAxisd(q[l.joint], l.axis));
    }
  }
  return pose;
}

Pose RobotModel::cameraPose(const JointVector& q) const {
  return base_pose_ * linkPoseInBase(q, camera_link_);
}

JointVector RobotModel::lowerLimits() const {
  JointVector v;
  for (int i = 0; i < kRobotDof; ++i) v[i] = joints_[static_cast<std::size_t>(i)].lower;
  return v;
}

JointVector RobotModel::upperLimits() const {
  JointVector v;
  for (int i = 0; i < kRobotDof; ++i) v[i] = joints_[static_cast<std::size_t>(i)].upper;
  return v;
}

JointVector RobotModel::velocityLimits() const {
  JointVector v;
  for (int i = 0; i < kRobotDof; ++i) v[i] = joints_[static_cast<std::size_t>(i)].max_velocity;
  return v;
}

JointVector RobotModel::accelerationLimits() const {
  JointVector v;
  for (int i = 0; i < kRobotDof; ++i) v[i] = joints_[static_cast<std::size_t>(i)].max_acceleration;
  return v;
}

void RobotModel::setAccelerationLimits(const JointVector& limits) {
  if (!(limits.minCoeff() > 0.0)) throw Error("acceleration limits must be positive");
  for (int i = 0; i < kRobotDof; ++i)
    joints_[static_cast<std::size_t>(i)].max_acceleration = limits[i];
}

void RobotModel::setVelocityLimits(const JointVector& limits) {
  if (!(limits.minCoeff() > 0.0) || !limits.allFinite())
    throw Error("velocity limits must be positive");
  for (int i = 0; i < kRobotDof; ++i) joints_[static_cast<std::size_t>(i)].max_velocity = limits[i];
}

bool RobotModel::withinLimits(const JointVector& q, double tolerance) const {
  for (int i = 0; i < kRobotDof; ++i) {
    const RobotJoint& joint = joints_[static_cast<std::size_t>(i)];
    if (!(q[i] >= joint.lower - tolerance && q[i] <= joint.upper + tolerance)) return false;
  }
  return true;
}

JointVector RobotModel::randomConfiguration(Rng& rng) const {
  JointVector q;
  for (int i = 0; i < kRobotDof; ++i) {
    const RobotJoint& joint = joints_[static_cast<std::size_t>(i)];
    q[i] = rng.uniform(joint.lower, joint.upper);
  }
  return q;
}

bool RobotModel::adjacent(int link_a, int link_b) const {
  const int a = rigidBody(link_a), b = rigidBody(link_b);
  return a == b || rigid_body_parent_[static_cast<std::size_t>(a)] == b ||
         rigid_body_parent_[static_cast<std::size_t>(b)] == a;
}

}  // namespace fvp
