#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fvp/core/rng.hpp>
#include <fvp/robot/collision_checker.hpp>

#include "test_support.hpp"

namespace fvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A straight "ready" pose: upper arm up, forearm forward, camera looking forward.
JointVector ready() {
  JointVector q;
  q << 0.0, 0.0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0.0;
  return q;
}

// An octree with a solid axis-aligned box of occupied voxels.
std::shared_ptr<octomap::OcTree> boxTree(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                         double resolution = 0.02) {
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  for (double x = lo.x(); x <= hi.x(); x += resolution)
    for (double y = lo.y(); y <= hi.y(); y += resolution)
      for (double z = lo.z(); z <= hi.z(); z += resolution) tree->updateNode(x, y, z, true);
  tree->updateInnerOccupancy();
  return tree;
}

TEST(CollisionChecker, ReadyPoseIsFree) {
  const CollisionChecker checker(test::robot());
  EXPECT_FALSE(checker.inCollision(ready()));
  EXPECT_FALSE(checker.firstContact(ready()).has_value());
}

TEST(CollisionChecker, SelfPairsAreExactlyTheNonAdjacentLinksWithGeometry) {
  const RobotModel& model = test::robot();
  const CollisionChecker checker(model);
  std::size_t expected = 0;
  for (std::size_t a = 0; a < model.links().size(); ++a)
    for (std::size_t b = a + 1; b < model.links().size(); ++b)
      if (!model.links()[a].shapes.empty() && !model.links()[b].shapes.empty() &&
          !model.adjacent(static_cast<int>(a), static_cast<int>(b)))
        ++expected;
  EXPECT_EQ(checker.selfPairs().size(), expected);
  for (const auto& [a, b] : checker.selfPairs()) EXPECT_FALSE(model.adjacent(a, b));
}

TEST(CollisionChecker, FoldedElbowCollidesWithItself) {
  const CollisionChecker checker(test::robot());
  JointVector folded = ready();
  folded[3] = kPi;  // forearm folded back onto the upper arm
  const auto contact = checker.firstContact(folded);
  ASSERT_TRUE(contact.has_value());
  EXPECT_TRUE(checker.selfCollision(folded));
  EXPECT_NE(contact->second, "ground");
  EXPECT_NE(contact->second, "environment");
}

TEST(CollisionChecker, UpperArmDownIntoTheRailCollides) {
  const CollisionChecker checker(test::robot());
  JointVector down = ready();
  down[2] = kPi / 2;  // upper arm pointing straight down, through the rail
  const auto contact = checker.firstContact(down);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->first, "slider_base");
}

TEST(CollisionChecker, GroundPlaneFollowsTheBasePose) {
  RobotModel model = test::robot();
  CollisionChecker checker(model);
  JointVector reach_down = ready();
  reach_down[2] = -0.2;  // shoulder tipped forward: the camera ends up near the floor
  reach_down[3] = 0.6;
  const double lowest_camera_z = model.cameraPose(reach_down).translation().z();
  ASSERT_FALSE(checker.selfCollision(reach_down));
  // Ground well below: free. Ground at the camera's height: collision.
  checker.setGroundPlane(lowest_camera_z - 0.3);
  EXPECT_FALSE(checker.environmentCollision(reach_down));
  checker.setGroundPlane(lowest_camera_z + 0.01);
  EXPECT_TRUE(checker.environmentCollision(reach_down));
  // The slider rail stands on the ground; it is exempt. Raising the whole
  // robot lifts everything off the same plane.
  Pose raised = Pose::Identity();
  raised.translation().z() = 1.0;
  model.setBasePose(raised);
  EXPECT_FALSE(checker.environmentCollision(reach_down));
  checker.setGroundPlane(std::nullopt);
  model.setBasePose(Pose::Identity());
  EXPECT_FALSE(checker.environmentCollision(reach_down));
}

TEST(CollisionChecker, OccupiedVoxelsAreObstaclesUnknownAndFreeAreNot) {
  const RobotModel& model = test::robot();
  CollisionChecker checker(model);
  const Eigen::Vector3d camera = model.cameraPose(ready()).translation();
  auto tree =
      boxTree(camera - Eigen::Vector3d::Constant(0.05), camera + Eigen::Vector3d::Constant(0.05));
  checker.setEnvironment(tree);
  ASSERT_TRUE(checker.hasEnvironment());
  const auto contact = checker.firstContact(ready());
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->second, "environment");
  // A box 1.2 m above the camera, out of the arm's way: free.
  checker.setEnvironment(
      boxTree(camera + Eigen::Vector3d(0, 0, 1.2), camera + Eigen::Vector3d(0.1, 0.1, 1.3)));
  EXPECT_FALSE(checker.inCollision(ready()));
  // Voxels at p = 0.55 (unknown for planning) are not obstacles, p = 0.7 are.
  auto uncertain = std::make_shared<octomap::OcTree>(0.02);
  uncertain->setNodeValue(camera.x(), camera.y(), camera.z(), octomap::logodds(0.55));
  checker.setEnvironment(uncertain);
  EXPECT_FALSE(checker.environmentCollision(ready()));
  uncertain->setNodeValue(camera.x(), camera.y(), camera.z(), octomap::logodds(0.7));
  checker.setEnvironment(uncertain);
  EXPECT_TRUE(checker.environmentCollision(ready()));
  checker.setEnvironment(nullptr);
  EXPECT_FALSE(checker.inCollision(ready()));
}

// Distance from a point to a collision primitive (0 inside), analytically.
double distanceToShape(const Eigen::Vector3d& point, const CollisionShape& shape,
                       const Pose& link) {
  const Eigen::Vector3d p = (link * shape.origin).inverse() * point;
  switch (shape.type) {
    case CollisionShape::Type::Box:
      return (p.cwiseAbs() - 0.5 * shape.size).cwiseMax(0.0).norm();
    case CollisionShape::Type::Cylinder:
      return std::hypot(std::max(std::hypot(p.x(), p.y()) - shape.size.x(), 0.0),
                        std::max(std::abs(p.z()) - 0.5 * shape.size.y(), 0.0));
    case CollisionShape::Type::Sphere:
      return std::max(p.norm() - shape.size.x(), 0.0);
  }
  return INFINITY;
}

TEST(CollisionChecker, SingleVoxelAgreesWithAnalyticPointDistances) {
  const RobotModel& model = test::robot();
  CollisionChecker checker(model);
  checker.setGroundPlane(std::nullopt);
  const double resolution = 0.02;
  const double half_diagonal = 0.5 * resolution * std::sqrt(3.0);
  Rng rng(21);
  int inside = 0, clear = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const JointVector q = model.randomConfiguration(rng);
    const std::vector<Pose> poses = model.linkPoses(q);
    // A voxel near a random link: either inside it or a little way off.
    const std::size_t link =
        static_cast<std::size_t>(rng.integer(1, static_cast<std::int64_t>(poses.size()) - 1));
    const Eigen::Vector3d point =
        poses[link].translation() + rng.unitVector() * rng.uniform(0.0, 0.15);
    auto tree = std::make_shared<octomap::OcTree>(resolution);
    tree->updateNode(point.x(), point.y(), point.z(), true);
    const octomap::point3d centre =
        tree->keyToCoord(tree->coordToKey(point.x(), point.y(), point.z()));
    const Eigen::Vector3d c(centre.x(), centre.y(), centre.z());
    double nearest = INFINITY;
    for (std::size_t l = 0; l < poses.size(); ++l)
      for (const CollisionShape& shape : model.links()[l].shapes)
        nearest = std::min(nearest, distanceToShape(c, shape, poses[l]));
    checker.setEnvironment(tree);
    if (nearest == 0.0) {
      ++inside;
      EXPECT_TRUE(checker.environmentCollision(q)) << "voxel centre inside a link, trial " << trial;
    } else if (nearest > half_diagonal) {
      ++clear;
      EXPECT_FALSE(checker.environmentCollision(q)) << "voxel clear of every link, trial " << trial;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(clear, 50);
}

TEST(CollisionChecker, CopiesAreIndependent) {
  const RobotModel& model = test::robot();
  CollisionChecker original(model);
  const Eigen::Vector3d camera = model.cameraPose(ready()).translation();
  original.setEnvironment(
      boxTree(camera - Eigen::Vector3d::Constant(0.04), camera + Eigen::Vector3d::Constant(0.04)));
  CollisionChecker copy(original);
  EXPECT_TRUE(copy.environmentCollision(ready()));
  copy.setEnvironment(nullptr);
  EXPECT_FALSE(copy.environmentCollision(ready()));
  EXPECT_TRUE(original.environmentCollision(ready()));
}

TEST(CollisionChecker, AFairShareOfRandomConfigurationsIsFree) {
  // Not a truth test but a guard on the geometry: uniformly random joints of
  // a rail-mounted arm often put it into the rail or fold it, but most of
  // joint space must stay usable.
  const RobotModel& model = test::robot();
  CollisionChecker checker(model);
  checker.setGroundPlane(std::nullopt);
  Rng rng(5);
  int free = 0;
  for (int i = 0; i < 4000; ++i) free += !checker.selfCollision(model.randomConfiguration(rng));
  EXPECT_GT(free, 1200);
  EXPECT_LT(free, 3800);
}

}  // namespace
}  // namespace fvp
