// End-to-end tests of the `nasgrasp` binary: the commands as a user types them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <cmath>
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

// --lift and --hold set the sequence's lift and hold; --shake shakes the held box, which moves
// where it ends and, at 40 N, does not lose it.
TEST(GraspCommandTest, LiftHoldAndShakeChangeTheSequence) {
  const auto base = RunJson(kBox + "0.5,0,0.025,0,0.08");
  const auto short_hold = RunJson(kBox + "0.5,0,0.025,0,0.08 --lift 0.1 --hold 0.5");
  EXPECT_EQ(short_hold["outcome"], "success");
  EXPECT_NEAR(short_hold["lift_height_m"].get<double>(), 0.1, 0.01);
  EXPECT_NE(short_hold["detail"].get<std::string>().find("held for 0.50 s"), std::string::npos) << short_hold["detail"];
  // Half a second less holding and 10 cm less lift.
  EXPECT_LT(short_hold["sim_time_s"].get<double>(), base["sim_time_s"].get<double>() - 0.5);
  const auto shaken = RunJson(kBox + "0.5,0,0.025,0,0.08 --shake 0.03");
  EXPECT_EQ(shaken["outcome"], "success");
  const double moved = std::hypot(shaken["object_final_xyz_m"][0].get<double>() - base["object_final_xyz_m"][0].get<double>(),
                                  shaken["object_final_xyz_m"][1].get<double>() - base["object_final_xyz_m"][1].get<double>());
  EXPECT_GT(moved, 5e-4);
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
