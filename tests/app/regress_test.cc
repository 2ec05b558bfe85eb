// The regression gate (scripts/regress.sh, `make regress`) on a set of its own: it passes against
// an honest baseline, exits 1 naming the experiment when a baseline of the same run holds more
// successes than the run gets, and exits 2 when a baseline is missing; `check --alpha` sets the
// level it tests at.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;
using nasgrasp::testing::RunShell;

// The transparent glass leaves the antipodal detector only holes: 0 of 3, no physics, fast.
class RegressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = nasgrasp::testing::FreshTestFolder("nasgrasp_regress_");
    std::ofstream(dir_ / "glass.yaml") << "name: glass\nseed: 3\ndetector: {baseline: antipodal}\n"
                                       << "objects:\n  - {name: glass, poses: random, count: 3}\n"
                                       << "outputs: {strips: none}\n";
    const auto run = RunNasgrasp("run " + (dir_ / "glass.yaml").string() + " --out " + (dir_ / "base").string());
    ASSERT_EQ(run.exit_code, 0) << run.text;
    std::ifstream(dir_ / "base" / "summary.json") >> summary_;
    ASSERT_EQ(summary_["successes"], 0) << "the glass is meant to defeat the detector";
  }
  CommandOutput Regress(const std::string& baseline) {
    std::ofstream(dir_ / "set.txt") << "# a test set\n" << (dir_ / "glass.yaml").string() << "  " << baseline << "\n";
    return RunShell("cd " + std::string(NASGRASP_SOURCE_ROOT) + " && OUT=" + (dir_ / "regress").string() +
                    " bash scripts/regress.sh " + NASGRASP_BINARY_DIR + " " + (dir_ / "set.txt").string());
  }
  fs::path dir_;
  nlohmann::json summary_;
};

TEST_F(RegressTest, AnHonestBaselinePasses) {
  const auto out = Regress((dir_ / "base" / "summary.json").string());
  EXPECT_EQ(out.exit_code, 0) << out.text;
  EXPECT_THAT(out.text, HasSubstr("glass: ok"));
  EXPECT_THAT(out.text, HasSubstr("regress: no significant drop"));
}

TEST_F(RegressTest, ADropFails) {
  nlohmann::json better = summary_;  // the same experiment and detector, 30 of 30
  better["trials"] = better["successes"] = 30;
  for (auto& [d, det] : better["per_detector"].items()) {
    det["trials"] = det["successes"] = 30;
    for (auto& [o, c] : det["per_object"].items()) c["trials"] = c["successes"] = 30;
  }
  std::ofstream(dir_ / "better.json") << better.dump();
  const auto out = Regress((dir_ / "better.json").string());
  EXPECT_EQ(out.exit_code, 1) << out.text;
  EXPECT_THAT(out.text, HasSubstr("glass: REGRESSED"));
  EXPECT_THAT(out.text, HasSubstr("regress: a significant drop"));
}

// check --alpha is the level the drop is tested at. A baseline of 4 of 4 against the run's 0 of 3:
// Fisher's one-sided p is the chance that all 4 successes of 7 fall on the baseline's 4 trials,
// 1 / C(7,4) = 1/35 = 0.029, so the drop is significant at 0.05 and not at 0.01.
TEST_F(RegressTest, CheckAlphaIsTheLevelOfTheTest) {
  nlohmann::json better = summary_;
  better["trials"] = better["successes"] = 4;
  for (auto& [d, det] : better["per_detector"].items()) {
    det["trials"] = det["successes"] = 4;
    for (auto& [o, c] : det["per_object"].items()) c["trials"] = c["successes"] = 4;
  }
  std::ofstream(dir_ / "four.json") << better.dump();
  auto check = [&](const std::string& alpha) {
    return RunNasgrasp("check " + (dir_ / "base").string() + " --baseline " + (dir_ / "four.json").string() +
                       " --alpha " + alpha);
  };
  const auto at_5 = check("0.05"), at_1 = check("0.01"), at_3 = check("0.03"), at_2 = check("0.028");
  EXPECT_EQ(at_5.exit_code, 1) << at_5.text;
  EXPECT_EQ(at_1.exit_code, 0) << at_1.text;
  EXPECT_EQ(at_3.exit_code, 1) << at_3.text;  // either side of 1/35
  EXPECT_EQ(at_2.exit_code, 0) << at_2.text;
  EXPECT_THAT(at_5.text, HasSubstr("p = 0.0286"));
  for (const char* bad : {"1.5", "0", "-0.1"}) {
    const auto refused = check(bad);
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_THAT(refused.text, HasSubstr("--alpha")) << refused.text;
  }
}

TEST_F(RegressTest, AMissingBaselineIsBadInput) {
  const auto out = Regress((dir_ / "nowhere.json").string());
  EXPECT_EQ(out.exit_code, 2) << out.text;
  EXPECT_THAT(out.text, HasSubstr("nowhere.json"));
}

}  // namespace
}  // namespace nasgrasp
