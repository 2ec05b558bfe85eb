// Shards merged from two checkouts at different paths give the trials of one run; a missing,
// duplicated, unfinished or mismatched shard is refused, naming it. A resume after the model
// file changed is refused, naming the file (runner/runs/run_provenance.h).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/sha256.h"
#include "runner/runs/experiment_run.h"
#include "runner/runs/run_provenance.h"
#include "tests/support/test_support.h"
#include "tests/support/trial_outcomes.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;
using nasgrasp::testing::Outcomes;

const fs::path& Root() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("nasgrasp_merge_" + std::to_string(getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    return r;
  }();
  return root;
}

// A checkout-like folder with its own copy of a model file and an experiment naming it relatively.
Experiment Checkout(const std::string& name, const std::string& model = "ggcnn.pt") {
  const fs::path dir = Root() / name;
  fs::create_directories(dir);
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "results/models" / model, dir / "ggcnn.pt",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "exp.yaml") << "name: merge\nseed: 8\ndetectors:\n  - {model: ggcnn.pt}\n"
                                  << "objects:\n  - {name: box, poses: random, count: 2}\n"
                                  << "  - {name: can, poses: random, count: 2}\noutputs: {strips: none}\n";
  return LoadExperiment((dir / "exp.yaml").string());
}

std::string RunShard(const Experiment& ex, const std::string& out, int shard, int shards) {
  RunOptions options;
  options.out_dir = (Root() / out).string();
  options.shard = shard;
  options.shards = shards;
  options.progress = false;
  RunExperiment(ex, options);
  return options.out_dir;
}

class RunMergeTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(Root()); }
};

TEST_F(RunMergeTest, ShardsFromTwoCheckoutsMergeToOneRun) {
  const Experiment a = Checkout("checkout_a"), b = Checkout("elsewhere/checkout_b");
  const std::string whole = RunShard(a, "whole", 0, 1);
  const std::string s0 = RunShard(a, "s0", 0, 2), s1 = RunShard(b, "s1", 1, 2);
  const auto merged = MergeRuns({s1, s0}, (Root() / "merged").string());
  ASSERT_EQ(merged.size(), 4u);
  EXPECT_EQ(Outcomes(merged), Outcomes(ReadRunTrials(whole)));
  EXPECT_TRUE(fs::exists(Root() / "merged" / "report.html"));
  EXPECT_EQ(ReadProvenance((Root() / "merged" / "provenance.json").string()).shard_trials, 4);

  // A missing shard, the same shard twice, an unfinished shard.
  EXPECT_THAT(ErrorOf([&] { MergeRuns({s0}, (Root() / "m1").string()); }), HasSubstr("shard 1/2 is missing"));
  fs::copy(s0, Root() / "s0_copy", fs::copy_options::recursive);
  EXPECT_THAT(ErrorOf([&] { MergeRuns({s0, (Root() / "s0_copy").string(), s1}, (Root() / "m2").string()); }),
              HasSubstr("the same shard as " + s0));
  fs::copy(s1, Root() / "s1_short", fs::copy_options::recursive);
  std::vector<TrialRecord> rows = ReadRunTrials(s1);
  rows.pop_back();
  WriteTrialsCsv((Root() / "s1_short" / "trials.csv").string(), rows);
  EXPECT_THAT(ErrorOf([&] { MergeRuns({s0, (Root() / "s1_short").string()}, (Root() / "m3").string()); }),
              HasSubstr("holds 1 of its 2 trials"));
}

TEST_F(RunMergeTest, ShardsOfAnotherModelOrExperimentAreRefused) {
  const Experiment a = Checkout("model_a"), other = Checkout("model_b", "model_ii.pt");
  const std::string s0 = RunShard(a, "ma0", 0, 2), s1 = RunShard(other, "mb1", 1, 2);
  const std::string error = ErrorOf([&] { MergeRuns({s0, s1}, (Root() / "mm").string()); });
  EXPECT_THAT(error, HasSubstr("detector file ggcnn model ggcnn.pt"));
  EXPECT_THAT(error, HasSubstr(s1));

  Experiment more = a;
  more.seed = 9;
  const std::string s1_seed = RunShard(more, "seed1", 1, 2);
  EXPECT_THAT(ErrorOf([&] { MergeRuns({s0, s1_seed}, (Root() / "ms").string()); }), HasSubstr("another experiment"));
}

TEST_F(RunMergeTest, ResumeAfterTheModelFileChangedIsRefused) {
  const Experiment a = Checkout("resume");
  const std::string dir = RunShard(a, "resume_run", 0, 1);
  const fs::path model = Root() / "resume" / "ggcnn.pt";
  const std::string before = Sha256OfFile(model.string());
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "results/models/model_ii.pt", model,
                fs::copy_options::overwrite_existing);
  RunOptions options;
  options.out_dir = dir;
  options.resume = true;
  options.progress = false;
  const std::string error = ErrorOf([&] { RunExperiment(a, options); });
  EXPECT_THAT(error, HasSubstr("made by another build, detector file or shard"));
  EXPECT_THAT(error, HasSubstr("detector file ggcnn model ggcnn.pt: " + before + " -> " + Sha256OfFile(model.string())));
  // The same shard resumed as another is refused as well.
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "results/models/ggcnn.pt", model, fs::copy_options::overwrite_existing);
  options.shard = 1;
  options.shards = 2;
  EXPECT_THAT(ErrorOf([&] { RunExperiment(a, options); }), HasSubstr("shard: 0/1 -> 1/2"));
  options.shard = 0;
  options.shards = 1;
  EXPECT_EQ(ErrorOf([&] { RunExperiment(a, options); }), "");  // the original model again: resumes
}

}  // namespace
}  // namespace nasgrasp
