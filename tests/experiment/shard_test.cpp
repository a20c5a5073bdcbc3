// Shards, trial locks and staged trial folders: what lets several processes
// (array tasks on several nodes) share one results folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/core/yaml.hpp>
#include <fvp/experiment/experiment.hpp>
#include <fvp/experiment/shard.hpp>
#include <fvp/experiment/staged_folder.hpp>
#include <fvp/experiment/trial_lock.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/tables.hpp>
#include <map>
#include <mutex>

namespace fvp::experiment {
namespace fs = std::filesystem;
namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fvp_shard_test_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(Shard, ParsesIOfNAndRejectsTheRest) {
  const auto shard = parseShard("2/3");
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->index, 2u);
  EXPECT_EQ(shard->count, 3u);
  EXPECT_TRUE(parseShard("0/1"));
  EXPECT_TRUE(parseShard("15/16"));
  for (const char* bad :
       {"3/3", "-1/2", "a/b", "0/0", "1/0", "1/2 ", " 1/2", "+1/2", "1/", "/2", "1/2/3", "1", ""})
    EXPECT_FALSE(parseShard(bad)) << bad;
}

TEST(Shard, HoldsEveryNthPlaceFromI) {
  const Shard shard{1, 3};
  std::vector<std::size_t> held;
  for (std::size_t i = 0; i < 10; ++i)
    if (shard.holds(i)) held.push_back(i);
  EXPECT_EQ(held, (std::vector<std::size_t>{1, 4, 7}));
}

// A trial whose one fruitlet is sized 1 mm over a truth set by its scene seed
// and method, so that every trial's row in trials.csv differs.
void oneFruitletRun(const Trial& trial, const fs::path& folder, const ExperimentOptions&) {
  const double truth_mm = 8.0 + static_cast<double>(trial.scene_seed % 5) + trial.method.size();
  GroundTruth truth;
  truth.fruitlets.push_back({0, Eigen::Vector3d(0, 0, 1), truth_mm, "red"});
  writeGroundTruth(folder / "ground_truth.yaml", truth);
  writeSizes(folder / "sizes.csv", {{0, truth_mm + 1.0, 1, 0, 1, Eigen::Vector3d(0, 0, 1)}});
  YAML::Node session;
  session["views"] = 1;
  writeYamlFile(folder / "session.yaml", session);
  writeMetrics(folder / "metrics.json", Metrics{});
}

ExperimentOptions twoMethods() {
  ExperimentOptions options = preset("quick");
  options.methods = {"fvp", "rs"};
  options.trials = 2;
  return options;  // 2 methods x 3 topologies x 2 trials = 12 trials
}

TEST(Shard, ShardsRunEveryTrialOnceAndTabulateAsOneRun) {
  const fs::path whole = scratch("whole"), sharded = scratch("sharded");
  ExperimentOptions options = twoMethods();
  const std::size_t planned = planTrials(options).size();
  runExperiment(options, whole, oneFruitletRun);

  std::mutex mutex;
  std::map<fs::path, std::vector<std::size_t>> ran_by;  // trial folder -> shards that ran it
  for (std::size_t i = 0; i < 5; ++i) {                 // 5 does not divide 12: uneven shards
    options.shard = {i, 5};
    const ExperimentReport report =
        runExperiment(options, sharded, [&](const Trial& t, const fs::path& f, const auto& o) {
          {
            std::lock_guard<std::mutex> lock(mutex);
            ran_by[t.folder(sharded)].push_back(i);
          }
          oneFruitletRun(t, f, o);
        });
    EXPECT_TRUE(report.failures.empty());
  }
  // Each trial ran once, by the shard of its place in the plan.
  const std::vector<Trial> plan = planTrials(options);
  ASSERT_EQ(ran_by.size(), planned);
  for (std::size_t place = 0; place < plan.size(); ++place)
    EXPECT_EQ(ran_by[plan[place].folder(sharded)], std::vector<std::size_t>{place % 5}) << place;

  const ExperimentReport all = tabulate(options, sharded);
  EXPECT_EQ(all.trials.size(), planned);
  for (const char* file : {"table.md", "table.csv", "trials.csv"})
    EXPECT_EQ(readText(sharded / file), readText(whole / file)) << file;
}

TEST(TrialLock, IsExclusiveUntilReleased) {
  const fs::path folder = scratch("lock") / "trials" / "fvp" / "spindle-00";
  auto first = TrialLock::tryTake(folder);
  ASSERT_TRUE(first);
  EXPECT_TRUE(fs::exists(TrialLock::fileOf(folder)));
  EXPECT_FALSE(TrialLock::tryTake(folder));  // a second open file: another holder
  first.reset();
  EXPECT_TRUE(TrialLock::tryTake(folder));
}

TEST(TrialLock, AKilledHolderDoesNotBlock) {
  const fs::path folder = scratch("killed") / "spindle-00";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // takes the lock, says so, and waits to be killed
    const auto lock = TrialLock::tryTake(folder);
    const char byte = lock ? 'y' : 'n';
    [[maybe_unused]] const ssize_t sent = ::write(ready[1], &byte, 1);
    ::pause();
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ASSERT_EQ(byte, 'y');
  EXPECT_FALSE(TrialLock::tryTake(folder));
  ::kill(child, SIGKILL);  // no destructor runs: only the kernel can release the lock
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_TRUE(TrialLock::tryTake(folder));
}

TEST(TrialLock, ALockedTrialIsLeftToItsHolder) {
  const fs::path results = scratch("busy");
  ExperimentOptions options = twoMethods();
  options.topologies = {"spindle"};
  options.trials = 1;  // fvp and rs on spindle-00
  const Trial busy = planTrials(options)[0];
  const auto held = TrialLock::tryTake(busy.folder(results));
  ASSERT_TRUE(held);
  int calls = 0;
  const ExperimentReport report =
      runExperiment(options, results, [&](const Trial& t, const fs::path& f, const auto& o) {
        ++calls;
        EXPECT_NE(t.method, busy.method);
        oneFruitletRun(t, f, o);
      });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(report.failures.empty());
  EXPECT_FALSE(fs::exists(busy.folder(results)));
}

TEST(StagedFolder, AppearsWholeAndReplacesTheOldOne) {
  const fs::path folder = scratch("staged") / "spindle-00";
  writeTextAtomic(folder / "stale.txt", "from an interrupted run");
  buildStaged(folder, [&](const fs::path& partial) {
    EXPECT_TRUE(fs::is_empty(partial));
    EXPECT_TRUE(fs::exists(folder / "stale.txt"));  // untouched while building
    writeTextAtomic(partial / "a.txt", "a");
    EXPECT_FALSE(fs::exists(folder / "a.txt"));
  });
  EXPECT_EQ(readText(folder / "a.txt"), "a");
  EXPECT_FALSE(fs::exists(folder / "stale.txt"));
  EXPECT_FALSE(fs::exists(partialOf(folder)));
}

TEST(StagedFolder, AFailedBuildKeepsItsPartsAsideAndTheFolderAsItWas) {
  const fs::path folder = scratch("failed") / "spindle-00";
  writeTextAtomic(folder / "old.txt", "old");
  const auto failing = [](const fs::path& partial) {
    writeTextAtomic(partial / "trial.log", "no tag in view");
    throw Error("no tag in view");
  };
  EXPECT_THROW(buildStaged(folder, failing), Error);
  EXPECT_EQ(readText(folder / "old.txt"), "old");
  EXPECT_EQ(readText(partialOf(folder) / "trial.log"), "no tag in view");
  buildStaged(folder, [](const fs::path& partial) { EXPECT_TRUE(fs::is_empty(partial)); });
}

}  // namespace
}  // namespace fvp::experiment
