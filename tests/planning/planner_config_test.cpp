#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/error.hpp>
#include <fvp/planning/planner_config.hpp>

namespace {

fvp::PlannerConfig variant(const std::string& name) {
  return fvp::loadPlannerConfig(std::filesystem::path(FVP_SOURCE_DIR) / "data/configs" /
                                (name + ".yaml"));
}

TEST(PlannerConfig, EveryTableOneVariantLoadsAndIsFoundByName) {
  for (const std::string& name : fvp::tableOneVariants()) {
    const fvp::PlannerConfig c = variant(name);
    EXPECT_EQ(c.name, name);
    EXPECT_FALSE(c.description.empty()) << name;
    EXPECT_EQ(fvp::findPlannerConfig(name).filename(), name + ".yaml");
  }
}

TEST(PlannerConfig, VariantsDifferAsTableOneSays) {
  using fvp::GainKind;
  using fvp::MapMode;
  using fvp::SamplerKind;
  struct Expect {
    const char* name;
    SamplerKind sampler;
    GainKind gain;
    MapMode mode;
  };
  const Expect table[] = {
      {"fvp", SamplerKind::RoiFibonacci, GainKind::Attention, MapMode::Dual},
      {"nag-fvp", SamplerKind::RoiFibonacci, GainKind::Unknown, MapMode::Dual},
      {"sm-fvp-lr", SamplerKind::RoiFibonacci, GainKind::Attention, MapMode::SingleCoarse},
      {"sm-fvp-hr", SamplerKind::RoiFibonacci, GainKind::Attention, MapMode::SingleFine},
      {"rvp-lr", SamplerKind::RoiRandom, GainKind::Unknown, MapMode::SingleCoarse},
      {"rvp-hr", SamplerKind::RoiRandom, GainKind::Unknown, MapMode::SingleFine},
      {"rs", SamplerKind::RandomSphere, GainKind::None, MapMode::Dual},
      {"eds", SamplerKind::EvenSphere, GainKind::None, MapMode::Dual},
  };
  for (const Expect& e : table) {
    const fvp::PlannerConfig c = variant(e.name);
    EXPECT_EQ(c.sampler, e.sampler) << e.name;
    EXPECT_EQ(c.gain_kind, e.gain) << e.name;
    EXPECT_EQ(c.map.mode, e.mode) << e.name;
    EXPECT_DOUBLE_EQ(c.map.coarse_resolution, 0.01) << e.name;
    EXPECT_DOUBLE_EQ(c.map.fine_resolution, 0.003) << e.name;
    // Every planned view sees the target at a depth SGBM can match, or the
    // session raises the disparity count (RVP's 0.3 m).
    EXPECT_GE(c.sampling.sensor_distance, 0.33) << e.name;
    EXPECT_GE(c.sampling.sphere_distance, 0.33) << e.name;
  }
  const fvp::PlannerConfig rvp = variant("rvp-lr");
  EXPECT_DOUBLE_EQ(rvp.alpha, 0.2);
  EXPECT_DOUBLE_EQ(rvp.sampling.min_distance, 0.3);
  EXPECT_DOUBLE_EQ(rvp.sampling.max_distance, 0.5);
}

TEST(PlannerConfig, YamlRoundTrip) {
  fvp::PlannerConfig c = variant("rvp-hr");
  c.sampling.cap_half_angle = 0.9;
  c.gain.rays_x = 7;
  c.threshold = -0.25;
  const fvp::PlannerConfig back = fvp::parsePlannerConfig(fvp::plannerConfigToYaml(c), "x");
  EXPECT_EQ(back.name, c.name);
  EXPECT_EQ(back.sampler, c.sampler);
  EXPECT_EQ(back.gain_kind, c.gain_kind);
  EXPECT_EQ(back.map.mode, c.map.mode);
  EXPECT_NEAR(back.sampling.cap_half_angle, 0.9, 1e-12);
  EXPECT_EQ(back.gain.rays_x, 7);
  EXPECT_DOUBLE_EQ(back.threshold, -0.25);
  EXPECT_DOUBLE_EQ(back.sampling.max_distance, c.sampling.max_distance);
}

TEST(PlannerConfig, WholeViewConfigLoadsAndRoundTrips) {
  fvp::PlannerConfig c = variant("fvp-whole");
  EXPECT_EQ(c.gain_kind, fvp::GainKind::WholeView);
  EXPECT_EQ(c.whole_view.min_views, 3);
  EXPECT_DOUBLE_EQ(c.whole_view.whole_threshold, 0.9);
  EXPECT_DOUBLE_EQ(c.whole_view.visibility.max_range, c.gain.max_range);
  c.whole_view.lambda = 0.25;
  c.whole_view.unknown_exploration = true;
  c.whole_view.visibility.unknown_free_path = 0.07;
  c.whole_view.visibility.unknown_depth = 0.12;
  c.whole_view.detect_pixels = 150;
  c.whole_view.region_points = 12;
  c.whole_view.missed_view_spread = 0.25;
  const fvp::PlannerConfig back = fvp::parsePlannerConfig(fvp::plannerConfigToYaml(c), "x");
  EXPECT_DOUBLE_EQ(back.whole_view.lambda, 0.25);
  EXPECT_TRUE(back.whole_view.unknown_exploration);
  EXPECT_DOUBLE_EQ(back.whole_view.visibility.unknown_free_path, 0.07);
  EXPECT_DOUBLE_EQ(back.whole_view.visibility.unknown_depth, 0.12);
  EXPECT_DOUBLE_EQ(back.whole_view.detect_pixels, 150);
  EXPECT_EQ(back.whole_view.region_points, 12);
  EXPECT_NEAR(back.whole_view.missed_view_spread, 0.25, 1e-12);
  EXPECT_EQ(back.whole_view.visibility.surface_samples, c.whole_view.visibility.surface_samples);
  // whole_view keys belong to the whole-view planner, and are checked.
  EXPECT_THROW(fvp::parsePlannerConfig("name: x\nsampler: roi_fibonacci\nwhole_view: {lambda: 1}\n",
                                       "x.yaml"),
               fvp::Error);
  EXPECT_THROW(fvp::parsePlannerConfig("name: x\nsampler: roi_fibonacci\ninformation_gain: "
                                       "whole_view\nwhole_view: {exploration: sideways}\n",
                                       "x.yaml"),
               fvp::Error);
  EXPECT_THROW(fvp::parsePlannerConfig("name: x\nsampler: roi_fibonacci\ninformation_gain: "
                                       "whole_view\nwhole_view: {whole_threshold: 1.5}\n",
                                       "x.yaml"),
               fvp::Error);
}

TEST(PlannerConfig, DefaultsFillMissingKeys) {
  const fvp::PlannerConfig c =
      fvp::parsePlannerConfig("name: tiny\nsampler: roi_fibonacci\n", "tiny.yaml");
  EXPECT_EQ(c.gain_kind, fvp::GainKind::Attention);
  EXPECT_EQ(c.map.mode, fvp::MapMode::Dual);
  EXPECT_NEAR(c.sampling.cap_half_angle, M_PI / 3, 1e-12);
}

TEST(PlannerConfig, BadContentNamesTheFile) {
  auto message = [](const std::string& yaml) {
    try {
      fvp::parsePlannerConfig(yaml, "bad.yaml");
    } catch (const fvp::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("sampler: roi_fibonacci\n").find("bad.yaml: missing key 'name'"),
            std::string::npos);
  EXPECT_NE(message("name: x\nsampler: zigzag\n").find("unknown sampler"), std::string::npos);
  EXPECT_NE(message("name: x\nsampler: rs\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(message("name: x\nsampler: roi_random\ninformation_gain: none\n")
                .find("needs an information_gain"),
            std::string::npos);
  EXPECT_NE(message("name: x\nsampler: random_sphere\nmap: {mode: triple}\n").find("bad.yaml"),
            std::string::npos);
  EXPECT_NE(message("name: x\nsampler: random_sphere\nsampling: {min_distance: 0.5, "
                    "max_distance: 0.3}\n")
                .find("max_distance"),
            std::string::npos);
  EXPECT_NE(message("name: [x\n").find("invalid YAML"), std::string::npos);
}

TEST(PlannerConfig, UnknownNameOrMissingPath) {
  EXPECT_THROW(fvp::findPlannerConfig("no-such-variant"), fvp::Error);
  EXPECT_THROW(fvp::findPlannerConfig("/nonexistent/fvp.yaml"), fvp::Error);
  const auto path = fvp::findPlannerConfig(
      (std::filesystem::path(FVP_SOURCE_DIR) / "data/configs/eds.yaml").string());
  EXPECT_EQ(path.filename(), "eds.yaml");
}

}  // namespace

// Found by fuzz_planner_config: a section that is a scalar or a list made
// yaml-cpp throw its own exception, which named no file.
TEST(PlannerConfig, ASectionThatIsNotAMappingIsAnErrorNamingIt) {
  for (const std::string section : {"map", "sampling", "gain", "utility", "motion"}) {
    for (const std::string value : {"mo", "[1, 2]"}) {
      const std::string yaml = "name: x\nsampler: roi_fibonacci\ninformation_gain: attention\n" +
                               section + ": " + value + "\n";
      try {
        fvp::parsePlannerConfig(yaml, "bad.yaml");
        ADD_FAILURE() << section << ": " << value << " was accepted";
      } catch (const fvp::Error& e) {
        EXPECT_EQ(e.path(), "bad.yaml");
        EXPECT_NE(e.problem().find("'" + section + "'"), std::string::npos) << e.what();
      }
    }
  }
}
