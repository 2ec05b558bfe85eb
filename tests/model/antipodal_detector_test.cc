#include "model/antipodal_detector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nasgrasp {
namespace {

FloatImage Table(int w, int h, float depth) {
  return FloatImage{w, h, std::vector<float>(static_cast<std::size_t>(w) * h, depth)};
}

void AddBox(FloatImage* image, int u0, int v0, int u1, int v1, float depth) {
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) image->at(u, v) = depth;
  }
}

TEST(AntipodalDetectorTest, GraspsARectangleAcrossItsNarrowSide) {
  FloatImage depth = Table(200, 160, 0.70f);
  AddBox(&depth, 80, 50, 119, 109, 0.65f);  // 40 px wide (u), 60 px tall (v)
  const auto grasps = DetectAntipodalGrasps(depth);
  ASSERT_FALSE(grasps.empty());
  const PixelGrasp& g = grasps.front();
  EXPECT_NEAR(g.u, 99.5, 2.0);
  EXPECT_NEAR(std::abs(g.angle_rad), 0.0, 0.3);  // closing along u: across the 40 px side
  EXPECT_NEAR(g.opening_px, 40 + 2 * AntipodalConfig{}.jaw_margin_px, 2.0);
}

TEST(AntipodalDetectorTest, TooWideObjectsAndEmptyTablesGiveNothing) {
  FloatImage depth = Table(300, 300, 0.70f);
  EXPECT_TRUE(DetectAntipodalGrasps(depth).empty());
  AddBox(&depth, 50, 50, 249, 249, 0.60f);  // 200 px square: wider than the stroke everywhere
  EXPECT_TRUE(DetectAntipodalGrasps(depth).empty());
}

TEST(AntipodalDetectorTest, RoundObjectGraspThroughItsCentre) {
  FloatImage depth = Table(160, 160, 0.70f);
  for (int v = 0; v < 160; ++v) {
    for (int u = 0; u < 160; ++u) {
      if (std::hypot(u - 70.0, v - 90.0) < 25.0) depth.at(u, v) = 0.66f;
    }
  }
  const auto grasps = DetectAntipodalGrasps(depth);
  ASSERT_FALSE(grasps.empty());
  EXPECT_NEAR(grasps.front().u, 70.0, 3.0);
  EXPECT_NEAR(grasps.front().v, 90.0, 3.0);
}

}  // namespace
}  // namespace nasgrasp
