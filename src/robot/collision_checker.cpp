#include <fcl/fcl.h>
#include <fcl/geometry/octree/octree.h>
#include <octomap/OcTree.h>

#include <fvp/core/error.hpp>
#include <fvp/robot/collision_checker.hpp>

namespace fvp {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const CollisionShape& shape) {
  switch (shape.type) {
    case CollisionShape::Type::Box:
      return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case CollisionShape::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
    case CollisionShape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(shape.size.x());
  }
  throw Error("unknown collision shape type");
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;  // boolean answer, one contact is enough
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

}  // namespace

struct CollisionChecker::Impl {
  struct Part {  // one collision shape of one link
    int link = 0;
    Pose origin = Pose::Identity();  // link <- shape
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };

  const RobotModel* model = nullptr;
  std::vector<Part> parts;
  std::vector<std::pair<int, int>> link_pairs;                  // self-collision link pairs
  std::vector<std::pair<std::size_t, std::size_t>> part_pairs;  // the same as part indices
  std::vector<std::size_t> ground_parts;                        // parts not on the root rigid body

  std::shared_ptr<const octomap::OcTree> octree;
  double occupied_probability = 0.6;
  std::unique_ptr<fcl::CollisionObjectd> environment;
  std::optional<double> ground = 0.0;
  std::unique_ptr<fcl::CollisionObjectd> ground_object;

  mutable std::vector<Pose> poses;  // scratch: link poses of the last check
  mutable JointVector posed_at;     // configuration `poses` and the parts are at,
  mutable Pose posed_base;          // with this base pose
  mutable bool posed = false;

  explicit Impl(const RobotModel& robot) : model(&robot) {
    const auto& links = robot.links();
    for (std::size_t l = 0; l < links.size(); ++l)
      for (const CollisionShape& shape : links[l].shapes) {
        Part part;
        part.link = static_cast<int>(l);
        part.origin = shape.origin;
        part.geometry = makeGeometry(shape);
        parts.push_back(std::move(part));
      }
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (robot.rigidBody(parts[i].link) != robot.rigidBody(0)) ground_parts.push_back(i);
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        if (robot.adjacent(parts[i].link, parts[j].link)) continue;
        part_pairs.emplace_back(i, j);
        const std::pair<int, int> pair(parts[i].link, parts[j].link);
        if (std::find(link_pairs.begin(), link_pairs.end(), pair) == link_pairs.end())
          link_pairs.push_back(pair);
      }
    }
    makeObjects();
    setGround(ground);
  }

  Impl(const Impl& other)
      : model(other.model),
        parts(),
        link_pairs(other.link_pairs),
        part_pairs(other.part_pairs),
        ground_parts(other.ground_parts) {
    for (const Part& p : other.parts) {
      Part part;
      part.link = p.link;
      part.origin = p.origin;
      part.geometry = p.geometry;  // immutable once built: shared
      parts.push_back(std::move(part));
    }
    makeObjects();
    setEnvironment(other.octree, other.occupied_probability);
    setGround(other.ground);
  }

  void makeObjects() {
    for (Part& part : parts) part.object = std::make_unique<fcl::CollisionObjectd>(part.geometry);
    posed = false;
  }

  void setEnvironment(std::shared_ptr<const octomap::OcTree> tree, double probability) {
    octree = std::move(tree);
    occupied_probability = probability;
    environment.reset();
    if (!octree) return;
    auto geometry = std::make_shared<fcl::OcTreed>(octree);
    geometry->setOccupancyThres(probability);
    // Inner nodes at or below this hold no occupied leaf: FCL skips them.
    geometry->setFreeThres(std::max(1e-6, probability - 1e-6));
    environment = std::make_unique<fcl::CollisionObjectd>(geometry);
    environment->computeAABB();
  }

  void setGround(std::optional<double> height) {
    ground = height;
    ground_object.reset();
    if (!ground) return;
    // Halfspace n.x <= d is solid: everything below z = height.
    auto plane = std::make_shared<fcl::Halfspaced>(Eigen::Vector3d::UnitZ(), *ground);
    ground_object = std::make_unique<fcl::CollisionObjectd>(plane);
    ground_object->computeAABB();
  }

  void pose(const JointVector& q) const {
    if (posed && q == posed_at && model->basePose().matrix() == posed_base.matrix()) return;
    model->linkPoses(q, poses);
    for (const Part& part : parts) {
      part.object->setTransform(poses[static_cast<std::size_t>(part.link)] * part.origin);
      part.object->computeAABB();
    }
    posed_at = q;
    posed_base = model->basePose();
    posed = true;
  }

  // Index into part_pairs of the first colliding pair, or -1.
  long selfContact(const JointVector& q) const {
    pose(q);
    for (std::size_t k = 0; k < part_pairs.size(); ++k) {
      const auto& a = *parts[part_pairs[k].first].object;
      const auto& b = *parts[part_pairs[k].second].object;
      if (!a.getAABB().overlap(b.getAABB())) continue;
      if (collide(a, b)) return static_cast<long>(k);
    }
    return -1;
  }

  long groundContact(const JointVector& q) const {
    if (!ground_object) return -1;
    pose(q);
    for (const std::size_t i : ground_parts)
      if (parts[i].object->getAABB().min_.z() <= *ground &&
          collide(*parts[i].object, *ground_object))
        return static_cast<long>(i);
    return -1;
  }

  long environmentContact(const JointVector& q) const {
    if (!environment) return -1;
    pose(q);
    for (std::size_t i = 0; i < parts.size(); ++i)
      if (parts[i].object->getAABB().overlap(environment->getAABB()) &&
          collide(*parts[i].object, *environment))
        return static_cast<long>(i);
    return -1;
  }
};

CollisionChecker::CollisionChecker(const RobotModel& model)
    : impl_(std::make_unique<Impl>(model)) {}
CollisionChecker::CollisionChecker(const CollisionChecker& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
CollisionChecker& CollisionChecker::operator=(const CollisionChecker& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;
CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::setEnvironment(std::shared_ptr<const octomap::OcTree> octree,
                                      double occupied_probability) {
  if (!(occupied_probability > 0.0 && occupied_probability < 1.0))
    throw Error("occupied probability must be in (0, 1)");
  impl_->setEnvironment(std::move(octree), occupied_probability);
}

bool CollisionChecker::hasEnvironment() const { return impl_->environment != nullptr; }

void CollisionChecker::setGroundPlane(std::optional<double> height) { impl_->setGround(height); }

std::optional<double> CollisionChecker::groundPlane() const { return impl_->ground; }

bool CollisionChecker::selfCollision(const JointVector& q) const {
  return impl_->selfContact(q) >= 0;
}

bool CollisionChecker::environmentCollision(const JointVector& q) const {
  return impl_->groundContact(q) >= 0 || impl_->environmentContact(q) >= 0;
}

std::optional<Contact> CollisionChecker::firstContact(const JointVector& q) const {
  const auto& links = impl_->model->links();
  const auto linkName = [&](std::size_t part) {
    return links[static_cast<std::size_t>(impl_->parts[part].link)].name;
  };
  if (const long k = impl_->selfContact(q); k >= 0) {
    const auto& pair = impl_->part_pairs[static_cast<std::size_t>(k)];
    return Contact{linkName(pair.first), linkName(pair.second)};
  }
  if (const long i = impl_->groundContact(q); i >= 0)
    return Contact{linkName(static_cast<std::size_t>(i)), "ground"};
  if (const long i = impl_->environmentContact(q); i >= 0)
    return Contact{linkName(static_cast<std::size_t>(i)), "environment"};
  return std::nullopt;
}

const std::vector<std::pair<int, int>>& CollisionChecker::selfPairs() const {
  return impl_->link_pairs;
}

const RobotModel& CollisionChecker::model() const { return *impl_->model; }

}  // namespace fvp
