// End-to-end tests of the `nasgrasp` binary: the commands as a user types them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using ::testing::HasSubstr;

using Output = nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;

nlohmann::json RunJson(const std::string& args) {
  const Output out = RunNasgrasp(args);
  EXPECT_EQ(out.exit_code, 0) << out.text;
  return nlohmann::json::parse(out.text);
}

const std::string kBox = "grasp --object box --object-pose 0.5,0,0 --json --grasp ";

TEST(GraspCommandTest, CentredGraspSucceedsWithAllKeys) {
  const auto j = RunJson(kBox + "0.5,0,0.025,0,0.08");
  EXPECT_EQ(j["outcome"], "success");
  EXPECT_EQ(j["reason"], "none");
  for (const char* key : {"lift_height_m", "max_grip_force_n", "sim_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["lift_height_m"].get<double>(), 0.15);
}

TEST(GraspCommandTest, OffsetGraspMisses) {
  const auto j = RunJson(kBox + "0.5,0.12,0.025,0,0.08");
  EXPECT_EQ(j["outcome"], "failure");
  EXPECT_EQ(j["reason"], "missed");
}

TEST(GraspCommandTest, FarGraspIsUnreachable) {
  const auto j = RunJson(kBox + "1.6,0,0.025,0,0.08");
  EXPECT_EQ(j["outcome"], "failure");
  EXPECT_EQ(j["reason"], "unreachable");
}

TEST(GraspCommandTest, SameCommandTwicePrintsTheSameJson) {
  const std::string args = kBox + "0.5,0.01,0.025,0.3,0.08 --seed 5 --pose-noise 0.003,0.05";
  const Output a = RunNasgrasp(args);
  const Output b = RunNasgrasp(args);
  EXPECT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.text, b.text);
}

TEST(GraspCommandTest, MalformedGraspIsRejectedNamingTheFlag) {
  const Output out = RunNasgrasp(kBox + "0.5,0,zero,0,0.08");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_THAT(out.text, HasSubstr("--grasp expects X,Y,Z,YAW,WIDTH"));
  EXPECT_THAT(out.text, HasSubstr("'zero' is not a number"));
}

TEST(GraspCommandTest, UnknownObjectListsTheValidOnes) {
  const Output out = RunNasgrasp("grasp --object teapot --grasp 0.5,0,0.025,0,0.08");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_THAT(out.text, HasSubstr("valid: box, cylinder, sphere"));
}

TEST(GraspCommandTest, ForceOutOfRangeIsRejected) {
  const Output out = RunNasgrasp(kBox + "0.5,0,0.025,0,0.08 --force 900");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_THAT(out.text, HasSubstr("force_limit_n must be in (0, 250]"));
}

TEST(InfoCommandTest, PrintsLibraryVersions) {
  const auto j = RunJson("info --json");
  EXPECT_EQ(j["bullet"], "3.24");
  EXPECT_TRUE(j.contains("eigen"));
  EXPECT_TRUE(j.contains("assimp"));
}

}  // namespace
