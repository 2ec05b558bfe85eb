// `nasgrasp search` end to end through the command line, as a user runs it: a tiny dataset made by
// `nasgrasp dataset generate`, then a search with a first stage, a second stage in the pruned space
// and one finalist retrained. The binary links the runner and the model together, which the
// library-level search test does not: two types of one name in those libraries once made every
// such search crash after its first stage.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;
using nasgrasp::testing::RunShell;

const fs::path& Root() {
  static const fs::path root = fs::temp_directory_path() / ("nasgrasp_search_cli_" + std::to_string(getpid()));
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

// Stage one: 4 candidates, stage two: 2, one finalist retrained for one epoch, no reference.
std::string SearchArgs(const fs::path& out) {
  return "search --data sim:" + Dataset().string() + " --split image:3:0 --iterations 4 --second-iterations 2" +
         " --proxy-epochs 1 --proxy-size 64 --proxy-fraction 1 --val-limit 4 --batch 4 --top-k 3" +
         " --final-top 1 --final-epochs 1 --reference '' --seed 11 --out " + out.string();
}

std::vector<nlohmann::json> ReadLog(const fs::path& dir) {
  std::vector<nlohmann::json> lines;
  std::ifstream file(dir / "search_log.jsonl");
  std::string line;
  while (std::getline(file, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// What a log must reproduce: everything but the timings (seconds, latency_ms).
std::vector<std::string> Outcomes(const std::vector<nlohmann::json>& log) {
  std::vector<std::string> out;
  for (const auto& c : log) {
    std::ostringstream s;
    s << c["stage"] << " " << c["index"] << " " << c["genome"] << " " << c["params"] << " "
      << c["proxy_accuracy"] << " " << c["proxy_iou"] << " " << c["proxy_loss"] << " " << c["seed"];
    out.push_back(s.str());
  }
  return out;
}

std::vector<std::string> Cells(const std::string& genome) {
  std::vector<std::string> cells;
  std::stringstream s(genome);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

// The position types of the paper's encoder (fig. 2): normal, attention, reduction.
const char* TypeOf(int position) {
  if (position == 2 || position == 6) return "attention";
  if (position == 3 || position == 7) return "reduction";
  return "normal";
}

// Best score first, ties broken by IoU, in log order otherwise.
std::vector<nlohmann::json> BestFirst(std::vector<nlohmann::json> candidates) {
  std::stable_sort(candidates.begin(), candidates.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    const double sa = a["score"], sb = b["score"];
    return sa != sb ? sa > sb : a["proxy_iou"].get<double>() > b["proxy_iou"].get<double>();
  });
  return candidates;
}

// The top K of stage one.
std::vector<nlohmann::json> TopK(const std::vector<nlohmann::json>& log, std::size_t k) {
  std::vector<nlohmann::json> stage1;
  for (const auto& c : log) {
    if (c["stage"] == 1) stage1.push_back(c);
  }
  stage1 = BestFirst(stage1);
  stage1.resize(std::min(k, stage1.size()));
  return stage1;
}

class SearchCommandTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(Root()); }
};

TEST_F(SearchCommandTest, WritesLogTablesPrunedSpaceFinalistAndPlot) {
  const fs::path out = Root() / "plain";
  const CommandOutput run = RunNasgrasp(SearchArgs(out) + " --workers 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  EXPECT_THAT(run.text, HasSubstr("6 candidates; pruned space: normal"));

  const auto log = ReadLog(out);
  ASSERT_EQ(log.size(), 6u);
  std::set<std::pair<int, int>> keys;
  for (const auto& c : log) {
    keys.insert({c["stage"].get<int>(), c["index"].get<int>()});
    const auto cells = Cells(c["genome"]);
    ASSERT_EQ(cells.size(), 8u) << c.dump();
    EXPECT_GE(c["params"].get<long>(), 1000) << c.dump();
    const double accuracy = c["proxy_accuracy"];
    EXPECT_TRUE(accuracy >= 0.0 && accuracy <= 1.0) << c.dump();
  }
  EXPECT_EQ(keys, (std::set<std::pair<int, int>>{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 0}, {2, 1}}));
  EXPECT_FALSE(fs::exists(out / "parts")) << "the worker parts are merged into the log";

  // The effectiveness table is each cell's share at each position among the top 3 of stage one,
  // for every cell of the position's pool (8 normal, 6 attention, 8 reduction: 60 rows), and the
  // probability of that count or more when the top 3 are any 3 of the 4, counted here over the
  // 4 subsets rather than from the hypergeometric formula.
  const auto top = TopK(log, 3);
  std::vector<nlohmann::json> stage1;
  for (const auto& c : log) {
    if (c["stage"] == 1) stage1.push_back(c);
  }
  std::map<std::pair<int, std::string>, double> expected;
  for (const auto& c : top) {
    const auto cells = Cells(c["genome"]);
    for (int p = 0; p < 8; ++p) expected[{p + 1, cells[p]}] += 1.0 / 3.0;
  }
  auto subset_p = [&](int position, const std::string& cell, int top_count) {
    int as_many = 0;
    for (std::size_t left_out = 0; left_out < stage1.size(); ++left_out) {
      int n = 0;
      for (std::size_t i = 0; i < stage1.size(); ++i) n += i != left_out && Cells(stage1[i]["genome"])[position - 1] == cell;
      as_many += n >= top_count;
    }
    return as_many / 4.0;
  };
  std::ifstream csv(out / "effectiveness.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "position,type,cell,probability,share_all,top_count,all_count,p,p_holm,effective");
  std::map<std::pair<int, std::string>, double> table;
  double min_p = 1.0, min_p_holm = 1.0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 10u) << line;
    const int position = std::stoi(f[0]);
    EXPECT_EQ(f[1], TypeOf(position - 1)) << line;
    table[{position, f[2]}] = std::stod(f[3]);
    const double p = std::stod(f[7]), p_holm = std::stod(f[8]);
    EXPECT_NEAR(p, subset_p(position, f[2], std::stoi(f[5])), 1e-4) << line;
    EXPECT_GE(p_holm, p - 1e-9) << line;
    if (p < min_p) std::tie(min_p, min_p_holm) = std::make_pair(p, p_holm);
    EXPECT_EQ(f[9], "0") << "nothing is significant among 4 candidates: " << line;
  }
  EXPECT_EQ(table.size(), 60u);
  EXPECT_NEAR(min_p_holm, std::min(1.0, 60 * min_p), 1e-4) << "Holm multiplies the smallest p by the 60 tests";
  for (const auto& [key, share] : table) {
    const double want = expected.count(key) ? expected.at(key) : 0.0;
    EXPECT_NEAR(share, want, 1e-4) << key.first << " " << key.second;
  }
  const std::string md = nasgrasp::testing::ReadText(out / "effectiveness.md");
  EXPECT_THAT(md, HasSubstr("among the top 3 candidates"));
  EXPECT_THAT(md, HasSubstr("among all 4"));
  EXPECT_THAT(md, HasSubstr("Holm: adjusted over all 60 tests"));

  // The pruned space: the 4 normal, 3 attention and 4 reduction cells most frequent among the top 3
  // over their type's positions (a kept cell is never rarer than a dropped one: ties may go either
  // way), and stage two drew only from it.
  nlohmann::json pruned;
  std::ifstream(out / "pruned_space.json") >> pruned;
  ASSERT_EQ(pruned["normal"].size(), 4u);
  ASSERT_EQ(pruned["attention"].size(), 3u);
  ASSERT_EQ(pruned["reduction"].size(), 4u);
  auto in_pruned = [&](int p, const std::string& cell) {
    const auto& pool = pruned[TypeOf(p)];
    return std::find(pool.begin(), pool.end(), cell) != pool.end();
  };
  const std::map<std::string, std::vector<std::string>> pools = {
      {"normal", {"A", "B", "C", "D", "E", "F", "G", "H"}},
      {"attention", {"SE", "CBAM", "EMA", "TMHSA", "SC2A", "TKSA"}},  // the paper's six
      {"reduction", {"I", "J", "K", "L", "M", "N", "O", "P"}}};
  for (const auto& [type, pool] : pools) {
    std::map<std::string, double> share;
    for (const auto& [key, value] : expected) {
      if (TypeOf(key.first - 1) == type) share[key.second] += value;
    }
    double rarest_kept = 1e9, commonest_dropped = 0.0;
    for (const auto& cell : pool) {
      const auto& kept = pruned[type];
      if (std::find(kept.begin(), kept.end(), cell) != kept.end()) {
        rarest_kept = std::min(rarest_kept, share[cell]);
      } else {
        commonest_dropped = std::max(commonest_dropped, share[cell]);
      }
    }
    for (const auto& cell : pruned[type]) EXPECT_NE(std::find(pool.begin(), pool.end(), cell), pool.end()) << cell;
    EXPECT_GE(rarest_kept, commonest_dropped - 1e-9) << type;
  }
  for (const auto& c : log) {
    if (c["stage"] != 2) continue;
    const auto cells = Cells(c["genome"]);
    for (int p = 0; p < 8; ++p) EXPECT_TRUE(in_pruned(p, cells[p])) << c["genome"] << " position " << p + 1;
  }

  // One finalist, the best of both stages, retrained at 224 px with its model saved.
  const std::string best = BestFirst(log).front()["genome"];
  std::ifstream final_csv(out / "final.csv");
  std::getline(final_csv, line);
  EXPECT_EQ(line, "genome,stage,proxy_score,accuracy,params,fps");
  std::vector<std::string> finals;
  while (std::getline(final_csv, line)) finals.push_back(line);
  ASSERT_EQ(finals.size(), 1u);
  EXPECT_THAT(finals[0], ::testing::StartsWith("\"" + best + "\","));
  std::string run_name = best;
  std::replace(run_name.begin(), run_name.end(), ',', '_');
  EXPECT_TRUE(fs::exists(out / "final" / run_name / "model.pt"));
  const std::string final_md = nasgrasp::testing::ReadText(out / "final.md");
  EXPECT_THAT(final_md, HasSubstr("| " + best + " |"));
  EXPECT_THAT(run.text, HasSubstr("best after full training: " + best));

  // The plot shows all three series in their colours (BGR): stage 1, stage 2, retrained.
  const cv::Mat plot = cv::imread((out / "accuracy_vs_params.png").string());
  ASSERT_FALSE(plot.empty());
  EXPECT_EQ(plot.cols, 800);
  EXPECT_EQ(plot.rows, 500);
  for (const cv::Vec3b colour : {cv::Vec3b(180, 119, 31), cv::Vec3b(14, 127, 255), cv::Vec3b(40, 39, 214)}) {
    cv::Mat mask;
    cv::inRange(plot, colour, colour, mask);
    EXPECT_GT(cv::countNonZero(mask), 10) << colour;
  }
}

// A search SIGKILLed while stage one is under way, resumed, logs what an uninterrupted one logs.
TEST_F(SearchCommandTest, KilledMidStageThenResumedGivesTheSameLog) {
  const fs::path plain = Root() / "one_worker";
  const CommandOutput run = RunNasgrasp(SearchArgs(plain) + " --workers 1");
  ASSERT_EQ(run.exit_code, 0) << run.text;

  const fs::path killed = Root() / "killed";
  const std::string command = std::string(NASGRASP_BINARY_DIR) + "/nasgrasp " + SearchArgs(killed) + " --workers 1";
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + command + " > /dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto logged = [&] {
    int n = 0;
    if (fs::is_directory(killed / "parts")) {
      for (const auto& e : fs::directory_iterator(killed / "parts")) {
        std::ifstream f(e.path());
        for (std::string l; std::getline(f, l);) ++n;
      }
    }
    return n;
  };
  for (int k = 0; k < 2400 && logged() < 1; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  int status = 0;
  const bool still_running = waitpid(pid, &status, WNOHANG) == 0;
  const int before_kill = logged();
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(still_running) << "the search ended before it could be killed";
  ASSERT_GE(before_kill, 1);
  ASSERT_LT(before_kill, 4) << "the kill must land inside stage one";
  ASSERT_FALSE(fs::exists(killed / "search_log.jsonl"));

  const CommandOutput refused = RunNasgrasp(SearchArgs(killed) + " --workers 1");
  EXPECT_EQ(refused.exit_code, 2) << refused.text;
  EXPECT_THAT(refused.text, HasSubstr("--resume"));
  const CommandOutput resumed = RunNasgrasp(SearchArgs(killed) + " --workers 1 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.text;
  EXPECT_EQ(Outcomes(ReadLog(killed)), Outcomes(ReadLog(plain)));
  EXPECT_TRUE(fs::exists(killed / "final.md"));
}

// --latency-weight and --param-weight: each candidate's score is its accuracy less the penalties,
// recomputed here from what its log line holds; --lr moves every proxy's training (the same
// genomes, other losses after the first of two steps). All three are read back from search_config.json; a negative weight
// and a zero rate are refused.
TEST_F(SearchCommandTest, LrAndTheHardwarePenalties) {
  const std::string args = "search --data sim:" + Dataset().string() +
                           " --split image:3:0 --iterations 3 --second-iterations 0 --proxy-epochs 1 --proxy-size 64"
                           " --proxy-fraction 1 --val-limit 4 --batch 2 --top-k 2 --final-top 0 --reference '' --seed 11";
  const fs::path plain = Root() / "unweighted", weighted = Root() / "weighted";
  ASSERT_EQ(RunNasgrasp(args + " --out " + plain.string()).exit_code, 0);
  const auto run = RunNasgrasp(args + " --lr 0.01 --latency-weight 0.01 --param-weight 0.5 --out " + weighted.string());
  ASSERT_EQ(run.exit_code, 0) << run.text;
  std::ifstream config_file(weighted / "search_config.json");
  const auto config = nlohmann::json::parse(config_file);
  EXPECT_EQ(config["lr"], 0.01);
  EXPECT_EQ(config["latency_weight"], 0.01);
  EXPECT_EQ(config["param_weight"], 0.5);
  const auto a = ReadLog(plain), b = ReadLog(weighted);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["genome"], b[i]["genome"]);
    EXPECT_EQ(a[i]["score"], a[i]["proxy_accuracy"]);
    const double expected = b[i]["proxy_accuracy"].get<double>() - 0.01 * b[i]["latency_ms"].get<double>() -
                            0.5 * b[i]["params"].get<double>() / 1e6;
    EXPECT_NEAR(b[i]["score"].get<double>(), expected, 1e-12) << b[i].dump();
    EXPECT_LT(b[i]["score"].get<double>(), 0.0);
    ASSERT_TRUE(a[i].contains("proxy_loss") && b[i].contains("proxy_loss"));
    EXPECT_NE(a[i]["proxy_loss"], b[i]["proxy_loss"]) << a[i]["genome"];
  }
  for (const char* bad : {"--param-weight -1", "--latency-weight -0.5", "--lr 0"}) {
    const auto refused = RunNasgrasp(args + " " + bad + " --out " + (Root() / "refused").string());
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_THAT(refused.text, HasSubstr(std::string(bad).substr(0, std::string(bad).find(' ')))) << refused.text;
    EXPECT_FALSE(fs::exists(Root() / "refused" / "search_log.jsonl"));
  }
}

TEST_F(SearchCommandTest, MpiRanksGiveTheSameCandidates) {
  if (RunShell("command -v mpirun").exit_code != 0) GTEST_SKIP() << "no mpirun";
  const fs::path plain = Root() / "mpi_reference";
  ASSERT_EQ(RunNasgrasp(SearchArgs(plain) + " --workers 2").exit_code, 0);
  const fs::path ranks = Root() / "mpi";
  const CommandOutput mpi = nasgrasp::testing::RunNasgraspUnderMpirun(2, SearchArgs(ranks));
  ASSERT_EQ(mpi.exit_code, 0) << mpi.text;
  EXPECT_EQ(Outcomes(ReadLog(ranks)), Outcomes(ReadLog(plain)));
  for (const char* file : {"effectiveness.md", "pruned_space.json", "final.md", "accuracy_vs_params.png"}) {
    EXPECT_TRUE(fs::exists(ranks / file)) << file;
  }
}

}  // namespace
}  // namespace nasgrasp
