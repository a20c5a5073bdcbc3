#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/experiment/budget_curves.hpp>
#include <fvp/experiment/budget_prefix.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/tables.hpp>
#include <set>

namespace fvp::experiment {
namespace fs = std::filesystem;
namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fvp_experiment_test_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(TrialPlan, EveryMethodRunsOnTheSameScenes) {
  ExperimentOptions options = preset("paper");
  const auto trials = planTrials(options);
  ASSERT_EQ(trials.size(), 8u * 3 * 16);
  std::set<std::pair<std::string, std::uint64_t>> scenes;
  for (const Trial& t : trials) scenes.insert({t.sceneName(), t.scene_seed});
  EXPECT_EQ(scenes.size(), 48u);  // one seed per scene name, shared by the 8 methods
  std::set<std::uint64_t> seeds;
  for (const auto& s : scenes) seeds.insert(s.second);
  EXPECT_EQ(seeds.size(), 48u);
}

TEST(TrialPlan, MoreTrialsKeepTheScenesAlreadyPlanned) {
  ExperimentOptions small = preset("quick"), large = preset("paper");
  const auto a = planTrials(small), b = planTrials(large);
  for (const Trial& t : a) {
    bool found = false;
    for (const Trial& u : b)
      found |=
          u.method == t.method && u.sceneName() == t.sceneName() && u.scene_seed == t.scene_seed;
    EXPECT_TRUE(found) << t.method << " " << t.sceneName();
  }
  EXPECT_THROW(preset("nope"), Error);
}

TEST(TrialPlan, ATopologySubsetKeepsItsScenesAndQuickSeesEveryFoliage) {
  ExperimentOptions all = preset("quick"), one = preset("quick");
  one.topologies = {"bi-axis"};
  const auto a = planTrials(all), b = planTrials(one);
  std::set<std::string> foliage;
  for (const Trial& t : a) foliage.insert(t.foliage);
  EXPECT_EQ(foliage, (std::set<std::string>{"low", "medium", "high"}));
  for (const Trial& u : b) {
    bool found = false;
    for (const Trial& t : a)
      found |= t.method == u.method && t.sceneName() == u.sceneName() &&
               t.scene_seed == u.scene_seed && t.foliage == u.foliage;
    EXPECT_TRUE(found) << u.method << " " << u.sceneName();
  }
  one.topologies = {"weeping"};
  EXPECT_THROW(planTrials(one), Error);
}

// A runner whose sizes are the truth plus a known error: +1 mm on every
// fruitlet for "good", +2 mm for "bad", and "bad" misses the last fruitlet.
void fakeRun(const Trial& trial, const fs::path& folder, const ExperimentOptions&) {
  CaptureFolder capture = CaptureFolder::create(folder, StereoCamera::fieldDefault());
  capture.writePose(0, Pose::Identity());
  capture.writeLeftImage(0, cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 0)));
  GroundTruth truth;
  std::vector<SizeRow> sizes;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d center(0.02 * i, 0, 1);
    truth.fruitlets.push_back({i, center, 8.0 + i, "red"});
    if (trial.method == "bad" && i == 3) continue;
    sizes.push_back({i, 8.0 + i + (trial.method == "good" ? 1.0 : 2.0), 1, 0, i + 1, center});
  }
  writeGroundTruth(folder / "ground_truth.yaml", truth);
  writeSizes(folder / "sizes.csv", sizes);
  writeMetrics(folder / "metrics.json", Metrics{});
}

TEST(Experiment, PoolsPerMethodAndWritesTheTables) {
  const fs::path results = scratch("pool");
  ExperimentOptions options = preset("quick");
  options.methods = {"good", "bad"};
  const ExperimentReport report = runExperiment(options, results, fakeRun);
  ASSERT_EQ(report.columns.size(), 2u);
  EXPECT_TRUE(report.failures.empty());
  const Metrics good = report.columns[0].metrics, bad = report.columns[1].metrics;
  EXPECT_EQ(report.columns[0].trials, 3);
  EXPECT_DOUBLE_EQ(good.mp, 100.0);
  EXPECT_NEAR(good.mae_mm, 1.0, 1e-12);
  EXPECT_NEAR(good.mape, 100.0 / 4 * (1 / 8.0 + 1 / 9.0 + 1 / 10.0 + 1 / 11.0), 1e-9);
  EXPECT_NEAR(bad.mp, 75.0, 1e-12);
  EXPECT_NEAR(bad.mae_mm, 2.0, 1e-12);
  EXPECT_EQ(bad.gt, 12);
  EXPECT_EQ(bad.matched, 9);

  const CsvTable table = CsvTable::read(results / "table.csv");
  EXPECT_EQ(table.header(), (std::vector<std::string>{"metric", "good", "bad"}));
  ASSERT_EQ(table.size(), 5u);
  EXPECT_EQ(table.rows()[0][0], "MP");
  EXPECT_EQ(table.rows()[3][0], "R2");
  EXPECT_EQ(table.rows()[4][0], "MNI");
  EXPECT_DOUBLE_EQ(table.number(4, "good"), 1.0);  // one pose a trial
  EXPECT_DOUBLE_EQ(table.number(2, "bad"), bad.mape);
  EXPECT_EQ(CsvTable::read(results / "trials.csv").size(), 6u);
  EXPECT_TRUE(fs::exists(results / "plots" / "good.svg"));
  EXPECT_NE(readText(results / "table.md").find("| MAE (mm) |"), std::string::npos);
  // Finished trials drop their frames (not --keep-frames) and keep the rest.
  const fs::path trial = planTrials(options)[0].folder(results);
  EXPECT_FALSE(fs::exists(trial / "images"));
  EXPECT_TRUE(fs::exists(trial / "poses"));
  EXPECT_TRUE(fs::exists(trial / "sizes.csv"));
}

TEST(Experiment, KeepFramesKeepsTheImages) {
  const fs::path results = scratch("keep");
  ExperimentOptions options = preset("quick");
  options.methods = {"good"};
  options.topologies = {"spindle"};
  options.keep_frames = true;
  runExperiment(options, results, fakeRun);
  EXPECT_TRUE(
      fs::exists(planTrials(options)[0].folder(results) / "images" / "left" / "000000.png"));
}

TEST(Experiment, ResumesSkippingFinishedAndRedoingInterruptedTrials) {
  const fs::path results = scratch("resume");
  ExperimentOptions options = preset("quick");
  options.methods = {"good"};
  options.jobs = 1;
  std::atomic<int> calls{0};
  const TrialRunner counting = [&](const Trial& t, const fs::path& f, const ExperimentOptions& o) {
    ++calls;
    fakeRun(t, f, o);
  };
  runExperiment(options, results, counting);
  EXPECT_EQ(calls, 3);
  // Interrupt one trial: it lost its metrics.json and has a stray file.
  const Trial victim = planTrials(options)[1];
  fs::remove(victim.folder(results) / "metrics.json");
  writeTextAtomic(victim.folder(results) / "half-written.tmp", "x");
  const ExperimentReport report = runExperiment(options, results, counting);
  EXPECT_EQ(calls, 4);  // only the interrupted one ran again
  EXPECT_FALSE(fs::exists(victim.folder(results) / "half-written.tmp"));
  EXPECT_EQ(report.trials.size(), 3u);
}

TEST(Experiment, AFailingTrialIsReportedAndTheRestContinue) {
  const fs::path results = scratch("fail");
  ExperimentOptions options = preset("quick");
  options.methods = {"good"};
  const TrialRunner flaky = [&](const Trial& t, const fs::path& f, const ExperimentOptions& o) {
    if (t.topology == "bi-axis") throw Error("no tag in view");
    fakeRun(t, f, o);
  };
  const ExperimentReport report = runExperiment(options, results, flaky);
  ASSERT_EQ(report.failures.size(), 1u);
  EXPECT_NE(report.failures[0].find("no tag in view"), std::string::npos);
  EXPECT_EQ(report.trials.size(), 2u);
}

// Like fakeRun at the largest budget, and at each smaller one a prefix that
// sized only the first k fruitlets: k = 1, 2, 3 on spindle, central-leader and
// bi-axis, with k views.
void fakeBudgetRun(const Trial& trial, const fs::path& folder, const ExperimentOptions& options) {
  fakeRun(trial, folder, options);
  const int k = trial.topology == "spindle" ? 1 : trial.topology == "central-leader" ? 2 : 3;
  for (const double budget : scoredBudgets(options)) {
    if (budget == runBudget(options)) continue;
    const fs::path prefix = prefixFolder(folder, budget);
    fs::create_directories(prefix);
    fs::copy_file(folder / "ground_truth.yaml", prefix / "ground_truth.yaml");
    std::vector<SizeRow> sizes = readSizes(folder / "sizes.csv");
    sizes.resize(static_cast<std::size_t>(k));
    writeSizes(prefix / "sizes.csv", sizes);
    writeTextAtomic(prefix / "prefix.yaml", "budget_s: 30\nviews: " + std::to_string(k) + "\n");
  }
}

TEST(Experiment, BudgetsGiveCurvesAndATablePerBudget) {
  const fs::path results = scratch("budgets");
  ExperimentOptions options = preset("quick");
  options.methods = {"good"};
  options.budget_s = 60;
  options.budgets = {30};
  EXPECT_EQ(scoredBudgets(options), (std::vector<double>{30, 60}));
  EXPECT_EQ(runBudget(options), 60);
  const ExperimentReport report = runExperiment(options, results, fakeBudgetRun);
  ASSERT_EQ(report.budgets.size(), 2u);
  // At 30 s the three trials matched 1, 2 and 3 of 4: 25, 50, 75 %.
  EXPECT_DOUBLE_EQ(report.budgets[0].columns[0].metrics.mp, 50.0);
  EXPECT_DOUBLE_EQ(report.budgets[0].columns[0].mni, 2.0);
  EXPECT_DOUBLE_EQ(report.budgets[1].columns[0].metrics.mp, 100.0);
  EXPECT_DOUBLE_EQ(report.columns[0].metrics.mp, 100.0);  // Table I at --budget

  const CsvTable curves = CsvTable::read(results / "curves.csv");
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_DOUBLE_EQ(curves.number(0, "budget_s"), 30);
  EXPECT_DOUBLE_EQ(curves.number(0, "mp"), 50);
  EXPECT_DOUBLE_EQ(curves.number(0, "mp_std"), 25);  // sample std of 25, 50, 75
  EXPECT_DOUBLE_EQ(curves.number(0, "mni_std"), 1);
  EXPECT_DOUBLE_EQ(curves.number(1, "mp_std"), 0);
  EXPECT_DOUBLE_EQ(curves.number(1, "mae_mm"), 1.0);
  for (const char* file : {"tables/table-30s.md", "tables/table-60s.csv", "plots/curves-mp.svg",
                           "plots/curves-mape.svg"})
    EXPECT_TRUE(fs::exists(results / file)) << file;
  const std::string svg = readText(results / "plots" / "curves-mp.svg");
  EXPECT_NE(svg.find("class=\"curve\""), std::string::npos);
  EXPECT_NE(svg.find(">good</text>"), std::string::npos);
  EXPECT_EQ(CsvTable::read(results / "trials.csv").size(), 6u);  // 3 trials x 2 budgets
}

TEST(BudgetCurves, SpreadIsTheSampleStandardDeviationOfFiniteValues) {
  const Spread s = spreadOf({2, 4, 4, 4, 5, 5, 7, 9, NAN});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7), 1e-12);
  EXPECT_EQ(spreadOf({3}).std, 0);
  EXPECT_TRUE(std::isnan(spreadOf({}).mean));
}

TEST(ResultsTable, PaperFiguresAreTableOne) {
  EXPECT_DOUBLE_EQ(*paperMni("fvp"), 7.07);
  EXPECT_DOUBLE_EQ(*paperMni("rs"), 7.65);
  EXPECT_DOUBLE_EQ(*paperMni("eds"), 6.0);
  EXPECT_FALSE(paperMni("nag-fvp"));
  EXPECT_DOUBLE_EQ(paperFigures("fvp")->mape, 6.17);
  EXPECT_DOUBLE_EQ(paperFigures("rvp-hr")->mp, 80.0);
  EXPECT_FALSE(paperFigures("good"));
}

}  // namespace
}  // namespace fvp::experiment
