// The low-stiffness catalogue objects under the UR5's gripper: the sponge compresses under a
// 10 N squeeze and springs back, a squeeze past an object's damage threshold ends as `damaged`
// (by grip force, by compression, by material strain), and a gentle grasp lifts it.

#include <gtest/gtest.h>

#include "objects/catalogue.h"
#include "sim/trial/single_trial.h"
#include "sim/trial/squeeze_check.h"

namespace nasgrasp {
namespace {

ObjectSpec Named(const std::string& name) { return ResolveObject(name, 0.0, 0.0); }

TEST(DeformablesTest, SpongeCompressesUnderTenNewtonsAndRecovers) {
  const SqueezeReport r = SqueezeSoftObject(Named("sponge"), 10.0);
  EXPECT_FALSE(r.damaged) << r.detail;
  EXPECT_NEAR(r.rest_width_m, 0.05, 0.002);
  EXPECT_NEAR(r.peak_grip_force_n, 10.0, 1.0);
  // E = 30 kPa over a 4 x 8 cm face: about 3 mm per 10 N in a uniform squeeze; the pads cover
  // only part of the face, so the measured squeeze is larger.
  EXPECT_GT(r.compression, 0.05);
  EXPECT_LT(r.compression, 0.5);
  EXPECT_LT(r.residual_stretch, 0.02);  // back to its rest shape after the pads open
}

TEST(DeformablesTest, SqueezePastTheThresholdIsDamaged) {
  // bubble_wrap: grip force limit 12 N; paper_core: 30 % compression.
  for (const char* name : {"bubble_wrap", "paper_core"}) {
    const SqueezeReport r = SqueezeSoftObject(Named(name), 30.0);
    EXPECT_TRUE(r.damaged) << name << ": " << r.outcome << ", " << r.detail;
    EXPECT_EQ(r.outcome, "damaged") << name;
  }
}

TEST(DeformablesTest, GentleGraspLiftsAndHardGraspTearsTheSponge) {
  TrialConfig config;
  config.robot.gripper.force_limit_n = 5.0;
  const TrialResult gentle = RunTrial(config, Named("sponge"), ObjectPlacement{}, std::nullopt);
  EXPECT_TRUE(gentle.grasp.success) << gentle.grasp.detail;
  EXPECT_GT(gentle.grasp.lift_height_m, 0.15);
  config.robot.gripper.force_limit_n = 40.0;
  const TrialResult hard = RunTrial(config, Named("sponge"), ObjectPlacement{}, std::nullopt);
  EXPECT_EQ(hard.grasp.reason, FailureReason::kDamaged) << hard.grasp.detail;
  // The material criterion: strain past 0.45 or a tetrahedron turned inside out.
  const bool material = hard.grasp.detail.find("strain") != std::string::npos ||
                        hard.grasp.detail.find("tetrahedron") != std::string::npos;
  EXPECT_TRUE(material) << hard.grasp.detail;
}

}  // namespace
}  // namespace nasgrasp
