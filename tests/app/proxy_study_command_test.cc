// `nasgrasp proxy-study` end to end through the command line, as a user runs it: a tiny dataset
// made by `nasgrasp dataset generate`, three architectures (model II and two uniform draws), a
// reference budget at two seeds for two of them, a cheaper budget and the zero-cost scores; then
// the same study on one worker, grown by a budget, and the refusals.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;

const fs::path& Root() {
  static const fs::path root = fs::temp_directory_path() / ("nasgrasp_proxy_study_" + std::to_string(getpid()));
  return root;
}

const fs::path& Dataset() {
  static const fs::path dir = [] {
    const fs::path d = Root() / "ds";
    fs::remove_all(Root());
    fs::create_directories(Root());
    EXPECT_EQ(nasgrasp::testing::GenerateTinyDataset(d.string()), "");
    return d;
  }();
  return dir;
}

const char* const kBudgets =
    " --budget reference:fraction=1,epochs=2,size=64,seeds=2,seed_archs=2 --budget short:fraction=0.5,epochs=1,size=32";

std::string StudyArgs(const fs::path& out, const std::string& budgets = kBudgets) {
  return "proxy-study --data sim:" + Dataset().string() + " --split image:3:0 --archs 2" + budgets +
         " --val-limit 4 --batch 4 --zero-cost-batch 3 --seed 3 --out " + out.string();
}

using Key = std::tuple<int, std::string, int>;

// Every record but its time, by (architecture, budget, seed).
std::map<Key, nlohmann::json> ReadLog(const fs::path& dir) {
  std::map<Key, nlohmann::json> out;
  std::ifstream file(dir / "study_log.jsonl");
  for (std::string line; std::getline(file, line);) {
    nlohmann::json j = nlohmann::json::parse(line);
    out[Key{j["arch"], j["budget"], j["replicate"]}] = j;
  }
  return out;
}

nlohmann::json WithoutTime(nlohmann::json j) {
  j.erase("seconds");
  return j;
}

class ProxyStudyCommandTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(Root()); }
};

TEST_F(ProxyStudyCommandTest, RunsEveryJobWritesTheTablesAndIsIndependentOfWorkers) {
  const fs::path two = Root() / "two", one = Root() / "one";
  const CommandOutput run = RunNasgrasp(StudyArgs(two) + " --workers 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  EXPECT_THAT(run.text, HasSubstr("11 jobs in"));
  EXPECT_THAT(run.text, HasSubstr("Chosen: **"));  // proxy_validation.md, as written

  // 3 zero-cost scores, 3 + 3 trainings at the first seed, the reference's second seed for 2.
  const auto log = ReadLog(two);
  std::set<Key> keys;
  for (const auto& [key, j] : log) keys.insert(key);
  const std::set<Key> expected{{0, "zero_cost", 0}, {1, "zero_cost", 0}, {2, "zero_cost", 0}, {0, "reference", 0},
                               {1, "reference", 0}, {2, "reference", 0}, {0, "short", 0},     {1, "short", 0},
                               {2, "short", 0},     {0, "reference", 1}, {1, "reference", 1}};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(log.at(Key{0, "reference", 0})["genome"], "B,H,SE,L,A,H,SE,K");
  EXPECT_EQ(log.at(Key{0, "reference", 0})["params"], log.at(Key{0, "zero_cost", 0})["params"])
      << "the zero-cost scores see the network that trains";
  EXPECT_NE(log.at(Key{1, "zero_cost", 0})["genome"], log.at(Key{2, "zero_cost", 0})["genome"]);
  for (const auto& [key, j] : log) {
    if (std::get<1>(key) == "zero_cost") {
      EXPECT_TRUE(std::isfinite(j["log10_synflow"].get<double>()) && j["grad_norm"].get<double>() > 0) << j.dump();
      EXPECT_GT(j["flops"].get<double>(), 1e6) << j.dump();
    } else {
      const double accuracy = j["accuracy"];
      EXPECT_TRUE(accuracy >= 0 && accuracy <= 1) << j.dump();
    }
  }
  EXPECT_FALSE(fs::exists(two / "parts")) << "the worker parts are merged into the log";

  // A row per proxy, the ceiling first, each over the architectures both scored.
  std::ifstream csv(two / "proxy_validation.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "proxy,n,spearman,spearman_low,spearman_high,kendall,kendall_low,kendall_high,top_overlap,seconds,trained");
  std::map<std::string, int> n;
  std::vector<std::string> order;
  while (std::getline(csv, line)) {
    const std::string name = line.substr(0, line.find(','));
    order.push_back(name);
    n[name] = std::stoi(line.substr(name.size() + 1));
  }
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order.front(), "ceiling");
  EXPECT_EQ(n, (std::map<std::string, int>{{"ceiling", 2}, {"short", 3}, {"grad_norm", 3}, {"log10_synflow", 3},
                                            {"jacob_cov", 3}, {"params", 3}, {"flops", 3}}));
  const cv::Mat plot = cv::imread((two / "proxy_vs_reference.png").string());
  ASSERT_FALSE(plot.empty());
  EXPECT_GT(cv::countNonZero(cv::Mat(plot.reshape(1) < 128)), 500) << "axes, labels and points drawn";

  // One worker: the same records.
  const CommandOutput single = RunNasgrasp(StudyArgs(one) + " --workers 1");
  ASSERT_EQ(single.exit_code, 0) << single.text;
  const auto log1 = ReadLog(one);
  ASSERT_EQ(log1.size(), log.size());
  for (const auto& [key, j] : log) EXPECT_EQ(WithoutTime(log1.at(key)), WithoutTime(j)) << j.dump();

  // Grown by a budget for the first architecture: only that job runs, the others are kept.
  const CommandOutput grown =
      RunNasgrasp(StudyArgs(one, std::string(kBudgets) + " --budget extra:fraction=0.5,epochs=1,size=32,archs=1") +
                  " --resume");
  ASSERT_EQ(grown.exit_code, 0) << grown.text;
  EXPECT_THAT(grown.text, HasSubstr("12 jobs in"));
  const auto log2 = ReadLog(one);
  EXPECT_EQ(log2.size(), 12u);
  EXPECT_TRUE(log2.count(Key{0, "extra", 0}));
  for (const auto& [key, j] : log1) EXPECT_EQ(log2.at(key), j) << "a finished job is not rerun: " << j.dump();
}

TEST_F(ProxyStudyCommandTest, RefusesAChangedBudgetAFullFolderAndBadBudgets) {
  const fs::path out = Root() / "refuse";
  ASSERT_EQ(RunNasgrasp(StudyArgs(out, " --budget reference:fraction=1,epochs=1,size=32")).exit_code, 0);
  const auto before = ReadLog(out);
  ASSERT_EQ(before.size(), 6u);

  const CommandOutput changed = RunNasgrasp(StudyArgs(out, " --budget reference:fraction=1,epochs=2,size=32") + " --resume");
  EXPECT_NE(changed.exit_code, 0);
  EXPECT_THAT(changed.text, HasSubstr("budget reference was reference:fraction=1,epochs=1,size=32"));
  const CommandOutput again = RunNasgrasp(StudyArgs(out, " --budget reference:fraction=1,epochs=1,size=32"));
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.text, HasSubstr("holds a proxy study: use --resume"));
  EXPECT_EQ(ReadLog(out), before) << "a refused run leaves the log as it was";

  const CommandOutput bad = RunNasgrasp(StudyArgs(Root() / "bad", " --budget reference:fraction=1,epoch=1"));
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_THAT(bad.text, HasSubstr("bad field 'epoch=1'"));
  const CommandOutput no_reference = RunNasgrasp(StudyArgs(Root() / "bad", " --budget short:epochs=1"));
  EXPECT_EQ(no_reference.exit_code, 2) << no_reference.text;
  EXPECT_THAT(no_reference.text, HasSubstr("--reference reference names no --budget"));
  EXPECT_FALSE(fs::exists(Root() / "bad" / "study_log.jsonl"));
}

// --reference-genome is architecture 0 (model II by default); --lr is every training's rate: the
// same architectures train to other losses, and a study made at one rate refuses to grow at
// another.
TEST_F(ProxyStudyCommandTest, ReferenceGenomeAndLr) {
  const std::string args = "proxy-study --data sim:" + Dataset().string() +
                           " --split image:3:0 --archs 1 --reference-genome A,A,SE,I,A,A,SE,I"
                           " --budget reference:fraction=1,epochs=1,size=32 --val-limit 4 --batch 2"
                           " --zero-cost-batch 3 --seed 3";
  const fs::path slow = Root() / "lr_default", fast = Root() / "lr_fast";
  ASSERT_EQ(RunNasgrasp(args + " --out " + slow.string()).exit_code, 0);
  const CommandOutput run = RunNasgrasp(args + " --lr 0.01 --out " + fast.string());
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const auto a = ReadLog(slow), b = ReadLog(fast);
  ASSERT_EQ(a.size(), 4u) << "2 architectures, trained and scored";
  EXPECT_EQ(a.at(Key{0, "reference", 0})["genome"], "A,A,SE,I,A,A,SE,I");
  for (int arch : {0, 1}) {
    const auto& x = a.at(Key{arch, "reference", 0});
    const auto& y = b.at(Key{arch, "reference", 0});
    EXPECT_EQ(x["genome"], y["genome"]);
    ASSERT_TRUE(x.contains("loss") && y.contains("loss"));
    EXPECT_NE(x["loss"], y["loss"]) << x["genome"];
    EXPECT_EQ(WithoutTime(a.at(Key{arch, "zero_cost", 0})), WithoutTime(b.at(Key{arch, "zero_cost", 0})))
        << "the untrained scores do not train";
  }
  const CommandOutput refused = RunNasgrasp(args + " --lr 0.01 --out " + slow.string() + " --resume");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.text, HasSubstr("another lr (0.001, now 0.01)"));
  EXPECT_EQ(ReadLog(slow), a);
  const CommandOutput bad = RunNasgrasp(args + " --reference-genome A,A --out " + (Root() / "bad_ref").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_FALSE(fs::exists(Root() / "bad_ref" / "study_log.jsonl"));
}

TEST_F(ProxyStudyCommandTest, GivenGenomesComeFirstAndGetTheAblationTable) {
  const fs::path out = Root() / "ablation";
  const std::string args = "proxy-study --data sim:" + Dataset().string() +
                           " --split image:3:0 --archs 0 --genome A,H,SE,L,A,H,SE,K --genome B,H,CBAM,L,A,H,SE,K"
                           " --budget reference:fraction=1,epochs=1,size=32,seeds=2 --val-limit 4 --batch 4"
                           " --zero-cost-batch 3 --seed 3 --out " + out.string();
  const CommandOutput run = RunNasgrasp(args);
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const auto log = ReadLog(out);
  EXPECT_EQ(log.size(), 9u) << "3 zero-cost scores and 3 architectures at 2 seeds";
  EXPECT_EQ(log.at(Key{1, "reference", 1})["genome"], "A,H,SE,L,A,H,SE,K");
  EXPECT_EQ(log.at(Key{2, "reference", 0})["genome"], "B,H,CBAM,L,A,H,SE,K");
  std::ifstream csv(out / "ablations.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1].substr(0, 22), "\"A,H,SE,L,A,H,SE,K\",2,");
  EXPECT_EQ(lines[2].substr(0, 24), "\"B,H,CBAM,L,A,H,SE,K\",2,");

  const CommandOutput bad = RunNasgrasp(args + "_bad --genome B,H");
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_THAT(bad.text, HasSubstr("--genome B,H: "));
}

}  // namespace
}  // namespace nasgrasp
