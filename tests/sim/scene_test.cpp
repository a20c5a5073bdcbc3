// Scene generation and the scene file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/sim/scene.hpp>
#include <set>

namespace fvp::sim {
namespace {

namespace fs = std::filesystem;

const Topology kTopologies[] = {Topology::Spindle, Topology::CentralLeader, Topology::BiAxis};
const Foliage kFoliages[] = {Foliage::Low, Foliage::Medium, Foliage::High};

fs::path tempFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "fvp_sim_scene_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(SimScene, NamesRoundTripAndUnknownNamesAreErrors) {
  for (Topology t : kTopologies) EXPECT_EQ(parseTopology(toString(t)), t);
  for (Foliage f : kFoliages) EXPECT_EQ(parseFoliage(toString(f)), f);
  EXPECT_THROW(parseTopology("palmette"), Error);
  EXPECT_THROW(parseFoliage("none"), Error);
  EXPECT_EQ(fruitletPalette().size(), 6u);
  EXPECT_EQ(paletteIndex("teal"), 5);
  EXPECT_EQ(fruitletPalette()[2].rgb, (std::array<unsigned char, 3>{255, 140, 67}));
}

// The scene requirements, checked on every topology x foliage.
TEST(SimScene, EveryTopologyAndFoliageMeetsTheSceneRequirements) {
  for (Topology t : kTopologies)
    for (Foliage f : kFoliages) {
      SCOPED_TRACE(toString(t) + " / " + toString(f));
      const Scene scene = generateScene(t, f, 11);
      ASSERT_GE(scene.clusters.size(), 3u);
      const Cluster& target = scene.clusters[scene.target_cluster];
      const Eigen::Vector3d centre = target.center(scene.fruitlets);
      // Target on the robot side (y < 0 of the trunk) at working height.
      EXPECT_LT(centre.y(), 0.0);
      EXPECT_GT(centre.z(), 0.6);
      int neighbours = 0;
      for (const Cluster& c : scene.clusters) {
        EXPECT_GE(c.fruitlets.size(), 3u);
        EXPECT_LE(c.fruitlets.size(), 6u);
        std::set<int> colors;
        for (int id : c.fruitlets) {
          const Fruitlet& fr = scene.fruitlets[id];
          EXPECT_EQ(fr.cluster, c.id);
          EXPECT_GE(fr.diameterMm(), 7.0 - 1e-6);
          EXPECT_LE(fr.diameterMm(), 14.0 + 1e-6);
          // Slightly elongated: long axis at most 25 % longer than the caliper.
          EXPECT_GE(fr.radii.z(), fr.radii.x());
          EXPECT_LE(fr.radii.z(), 1.25 * fr.radii.x());
          colors.insert(fr.color);
        }
        EXPECT_EQ(colors.size(), c.fruitlets.size()) << "colours repeat in cluster " << c.id;
        const double d = (c.center(scene.fruitlets) - centre).norm();
        if (c.id != target.id && d >= 0.05 && d <= 0.30) ++neighbours;
      }
      EXPECT_GE(neighbours, 1);
      // Other clusters keep out of the smallest Attention Region (5 cm) plus
      // its 1 cm margin plus their radius, so a sphere can hold the target alone.
      for (const Fruitlet& fr : scene.fruitlets)
        if (fr.cluster != target.id) {
          EXPECT_GE((fr.center - centre).norm(), 0.06 + fr.radii.maxCoeff());
        }
      // Fruitlets never overlap.
      for (const Fruitlet& a : scene.fruitlets)
        for (const Fruitlet& b : scene.fruitlets)
          if (a.id < b.id) {
            EXPECT_GT((a.center - b.center).norm(), a.radii.x() + b.radii.x());
          }
      for (const Leaf& leaf : scene.leaves) {
        EXPECT_GE(leaf.length, 0.04 - 1e-9);
        EXPECT_LE(leaf.length, 0.09 + 1e-9);
      }
      // The tag marks the target: it is nearer the target's centre than any
      // other cluster's.
      const double to_target = (scene.tag.pose.translation() - centre).norm();
      for (const Cluster& c : scene.clusters)
        if (c.id != target.id) {
          EXPECT_GT((scene.tag.pose.translation() - c.center(scene.fruitlets)).norm(), to_target);
        }
      // The tag hangs within a few cm of the target and faces the robot.
      const Eigen::Vector3d tag_z = scene.tag.pose.linear().col(2);
      EXPECT_LT((scene.tag.pose.translation() - centre).norm(), 0.09);
      EXPECT_GT(tag_z.dot(-Eigen::Vector3d::UnitY()), 0.9);
      EXPECT_EQ(scene.tag.family, "tag36h11");
      EXPECT_DOUBLE_EQ(scene.tag.size_m, 0.02795);
    }
}

TEST(SimScene, FoliageLevelsDifferInLeafCount) {
  for (Topology t : kTopologies) {
    const auto low = generateScene(t, Foliage::Low, 3).leaves.size();
    const auto medium = generateScene(t, Foliage::Medium, 3).leaves.size();
    const auto high = generateScene(t, Foliage::High, 3).leaves.size();
    EXPECT_LT(low, medium) << toString(t);
    EXPECT_LT(medium, high) << toString(t);
  }
}

TEST(SimScene, TopologiesDiffer) {
  // Spindle: one leader; bi-axis: two leaders, so segments at x = +-0.3 near 1.5 m.
  auto leadersAt = [](const Scene& s, double x) {
    int n = 0;
    for (const Segment& seg : s.segments)
      if (seg.radius_a > 0.012 && std::abs(seg.a.z() - 1.5) < 0.15 &&
          std::abs(seg.a.x() - x) < 0.12)
        ++n;
    return n;
  };
  const Scene bi = generateScene(Topology::BiAxis, Foliage::Low, 5);
  const Scene spindle = generateScene(Topology::Spindle, Foliage::Low, 5);
  EXPECT_GT(leadersAt(bi, 0.25), 0);
  EXPECT_GT(leadersAt(bi, -0.25), 0);
  EXPECT_EQ(leadersAt(spindle, 0.25) + leadersAt(spindle, -0.25), 0);
  EXPECT_GT(leadersAt(spindle, 0.0), 0);
}

TEST(SimScene, SameSeedSameTextOtherSeedOtherScene) {
  const std::string a = sceneToYaml(generateScene(Topology::CentralLeader, Foliage::Medium, 42));
  const std::string b = sceneToYaml(generateScene(Topology::CentralLeader, Foliage::Medium, 42));
  const std::string c = sceneToYaml(generateScene(Topology::CentralLeader, Foliage::Medium, 43));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SimScene, FileRoundTripIsExact) {
  const Scene scene = generateScene(Topology::BiAxis, Foliage::High, 8);
  const fs::path file = tempFile("roundtrip.yaml");
  writeScene(file, scene);
  const Scene back = readScene(file);
  EXPECT_EQ(readText(file), sceneToYaml(back));
  ASSERT_EQ(back.leaves.size(), scene.leaves.size());
  ASSERT_EQ(back.fruitlets.size(), scene.fruitlets.size());
  ASSERT_EQ(back.segments.size(), scene.segments.size());
  for (std::size_t i = 0; i < scene.leaves.size(); ++i) {
    EXPECT_EQ(back.leaves[i].base, scene.leaves[i].base);
    EXPECT_EQ(back.leaves[i].group, scene.leaves[i].group);
  }
  for (std::size_t i = 0; i < scene.fruitlets.size(); ++i) {
    EXPECT_EQ(back.fruitlets[i].center, scene.fruitlets[i].center);
    EXPECT_EQ(back.fruitlets[i].radii, scene.fruitlets[i].radii);
    EXPECT_EQ(back.fruitlets[i].orientation.coeffs(), scene.fruitlets[i].orientation.coeffs());
    EXPECT_EQ(back.fruitlets[i].color, scene.fruitlets[i].color);
  }
  EXPECT_TRUE(back.tag.pose.isApprox(scene.tag.pose, 1e-12));
  EXPECT_EQ(back.target_cluster, scene.target_cluster);
  EXPECT_EQ(back.seed, 8u);
}

TEST(SimScene, BadFilesAreErrorsNamingTheFile) {
  const fs::path file = tempFile("bad.yaml");
  writeTextAtomic(file, "format: fvp-sim-scene/1\ntopology: spindle\n");
  try {
    readScene(file);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), file);
    EXPECT_NE(std::string(e.what()).find("missing key"), std::string::npos) << e.what();
  }
  std::string text = sceneToYaml(generateScene(Topology::Spindle, Foliage::Low, 1));
  text.replace(text.find("target_cluster: 0"), 17, "target_cluster: 99");
  writeTextAtomic(file, text);
  EXPECT_THROW(readScene(file), Error);
  EXPECT_THROW(readScene(tempFile("missing.yaml")), Error);
}

TEST(SimScene, GroundTruthIsTheTargetClusterAndTag) {
  const Scene scene = generateScene(Topology::Spindle, Foliage::Medium, 2);
  const GroundTruth truth = groundTruth(scene);
  const Cluster& target = scene.clusters[scene.target_cluster];
  ASSERT_EQ(truth.fruitlets.size(), target.fruitlets.size());
  for (std::size_t i = 0; i < truth.fruitlets.size(); ++i) {
    const Fruitlet& f = scene.fruitlets[target.fruitlets[i]];
    EXPECT_EQ(truth.fruitlets[i].id, f.id);
    EXPECT_EQ(truth.fruitlets[i].center, f.center);
    EXPECT_DOUBLE_EQ(truth.fruitlets[i].diameter_mm, 2000 * std::min(f.radii.x(), f.radii.y()));
    EXPECT_EQ(truth.fruitlets[i].color, fruitletPalette()[f.color].name);
  }
  ASSERT_TRUE(truth.tag.has_value());
  EXPECT_TRUE(truth.tag->pose.isApprox(scene.tag.pose));
}

TEST(SimScene, FrontalViewLooksAlongPlusYAtTheTarget) {
  const Scene scene = generateScene(Topology::Spindle, Foliage::Medium, 2);
  const Pose view = frontalView(scene, 0.4);
  const Eigen::Vector3d target = scene.clusters[scene.target_cluster].center(scene.fruitlets);
  EXPECT_NEAR((view.translation() - target).norm(), 0.4, 1e-12);
  EXPECT_GT(view.linear().col(2).dot(Eigen::Vector3d::UnitY()), 0.999);
  EXPECT_LT((view.inverse() * target).head<2>().norm(), 1e-9);
}

}  // namespace
}  // namespace fvp::sim

namespace fvp::sim {
namespace {

TEST(SimScene, EmbeddedDefaultSceneIsSpindleMediumSeedOne) {
  const std::filesystem::path file = FVP_SOURCE_DIR "/data/scenes/default.yaml";
  const Scene scene = readScene(file);
  EXPECT_EQ(scene.topology, Topology::Spindle);
  EXPECT_EQ(scene.foliage, Foliage::Medium);
  EXPECT_EQ(sceneToYaml(scene), sceneToYaml(generateScene(Topology::Spindle, Foliage::Medium, 1)))
      << "regenerate: fvp-sim-scene --topology spindle --foliage medium --seed 1 -o " << file;
}

}  // namespace
}  // namespace fvp::sim
