// The adversarial distractors' hand-picked grasps hold. The thin plate's pads reach
// only its 2-5 mm rim: with Bullet's GJK/EPA contact normal the pads rode over it and pushed it
// into the table; the separating-axis test (WorldConfig::separating_axis_test) fixed it
// (docs/physics.md, setting 8).

#include <gtest/gtest.h>

#include "objects/catalogue.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

TEST(DistractorGraspsTest, HandPickedGraspsHoldTheThinPlateRingAndStar) {
  for (const char* name : {"thin_plate", "ring", "star"}) {
    for (const double yaw : {0.4, 1.5, 2.9}) {
      ObjectPlacement placement;
      placement.yaw = yaw;
      const TrialResult r = RunTrial(TrialConfig{}, ResolveObject(name, 0.0, 0.0), placement, std::nullopt);
      EXPECT_TRUE(r.grasp.success) << name << " at yaw " << yaw << ": " << r.grasp.detail;
    }
  }
}

TEST(DistractorGraspsTest, TheThinPlateIsNotPushedIntoTheTable) {
  ObjectPlacement placement;
  placement.yaw = 1.53;
  const TrialResult r = RunTrial(TrialConfig{}, ResolveObject("thin_plate", 0.0, 0.0), placement, std::nullopt);
  ASSERT_TRUE(r.grasp.success) << r.grasp.detail;
  // Held across its 6 cm width (plus the two 1 mm margins), not with the pads inside it.
  EXPECT_NEAR(r.grasp.final_opening_m, 0.060, 0.003);
}

}  // namespace
}  // namespace nasgrasp
