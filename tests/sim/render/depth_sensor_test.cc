// The structured-light part of the depth-sensor model on hand-made depth images: the projector's
// shadow beside a near block (its width from the baseline and the two depths), depth steps of the
// stated disparity, no holes when filled, the same frame for the same seed.

#include "sim/render/depth_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace nasgrasp {
namespace {

constexpr int kW = 640, kH = 48;
constexpr double kFx = 580.0;

// A table 1.0 m away with a block 0.8 m away over columns [300, 340).
RgbdFrame BlockOnTable() {
  RgbdFrame f;
  f.width = kW;
  f.height = kH;
  f.depth.assign(kW * kH, 1.0f);
  f.mask.assign(kW * kH, 1);
  for (int v = 0; v < kH; ++v) {
    for (int u = 300; u < 340; ++u) f.depth[v * kW + u] = 0.8f;
  }
  return f;
}

TEST(ProjectorShadows, FallBesideTheBlockOnTheSideAwayFromTheProjector) {
  RgbdFrame f = BlockOnTable();
  ApplyProjectorShadows(kFx, 0.075, kW, kH, &f.depth);
  // Expected width: f b (1/0.8 - 1/1.0) = 10.9 px, left of the block (the projector is at +X, right).
  const double width = kFx * 0.075 * (1 / 0.8 - 1 / 1.0);
  for (int v = 0; v < kH; ++v) {
    int holes_left = 0, holes_right = 0, holes_on_block = 0;
    for (int u = 0; u < kW; ++u) {
      if (f.depth[v * kW + u] > 0) continue;
      (u < 300 ? holes_left : u >= 340 ? holes_right : holes_on_block)++;
    }
    EXPECT_NEAR(holes_left, width, 1.0) << "row " << v;
    EXPECT_EQ(holes_right, 0);
    EXPECT_EQ(holes_on_block, 0);
  }
}

TEST(DepthSensor, DepthComesInDisparitySteps) {
  DepthSensorConfig config = DepthSensorConfig::KinectV1(false);
  config.sigma_base_m = config.sigma_per_m2 = 0.0;  // the steps alone
  config.edge_hole_probability = config.invalid_fraction = 0.0;
  RgbdFrame f;
  f.width = kW;
  f.height = 1;
  f.mask.assign(kW, 1);
  for (int u = 0; u < kW; ++u) f.depth.push_back(static_cast<float>(1.15 + 0.1 * u / kW));  // a ramp 1.15-1.25 m
  ApplyDepthSensor(config, 1, {}, &f, kFx);
  std::set<float> levels(f.depth.begin(), f.depth.end());
  const double fb = config.disparity_focal_px * config.projector_baseline_m;
  for (float z : levels) {  // each level is f b / (k step) for a whole k
    const double k = fb / z / config.disparity_step_px;
    EXPECT_NEAR(k, std::round(k), 1e-3) << z;
  }
  // About z^2 step / (f b) = 4.1 mm apart at 1.2 m: some 24 levels over the 10 cm ramp.
  EXPECT_NEAR(static_cast<double>(levels.size()), 0.1 / (1.2 * 1.2 * config.disparity_step_px / fb), 2.0);
}

TEST(DepthSensor, FilledHasNoHolesAndTheSeedDecides) {
  const DepthSensorConfig kinect = DepthSensorConfig::KinectV1(false), filled = DepthSensorConfig::KinectV1(true);
  RgbdFrame a = BlockOnTable(), b = BlockOnTable(), c = BlockOnTable(), d = BlockOnTable();
  ApplyDepthSensor(kinect, 5, {}, &a, kFx);
  ApplyDepthSensor(kinect, 5, {}, &b, kFx);
  ApplyDepthSensor(kinect, 6, {}, &c, kFx);
  ApplyDepthSensor(filled, 5, {}, &d, kFx);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.depth, c.depth);
  int holes = 0, filled_holes = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    holes += !(a.depth[i] > 0);
    filled_holes += !(d.depth[i] > 0);
  }
  EXPECT_GT(holes, 10 * kH);  // the shadow at least
  EXPECT_EQ(filled_holes, 0);
  // Projector shadows need the focal length.
  RgbdFrame e = BlockOnTable();
  EXPECT_THROW(ApplyDepthSensor(kinect, 5, {}, &e), std::invalid_argument);
}

// Surfaces a sensor sees badly: a ramp steeper than the limit loses its returns, a flat table
// keeps them; dark and saturated (highlight) pixels return nothing at probability 1; with the
// probabilities at 0 (the default) the frame is that of before, the random stream included.
TEST(DepthSensor, SteepDarkAndHighlightPixelsBecomeHoles) {
  RgbdFrame f;
  f.width = kW;
  f.height = kH;
  f.depth.assign(kW * kH, 1.0f);
  f.mask.assign(kW * kH, 1);
  f.rgb.assign(kW * kH * 3, 128);
  // Columns 270-369, around the image centre: a ramp whose depth grows 5 mm per pixel, 1.0 to
  // 1.5 m, seen 66-68 degrees from head-on (atan(0.005 x 580 / z) against the ray); columns
  // 100-109 black, 500-509 white.
  for (int v = 0; v < kH; ++v) {
    for (int u = 270; u < 370; ++u) f.depth[v * kW + u] = 1.0f + 0.005f * (u - 270);
    for (int u = 100; u < 110; ++u) std::fill_n(&f.rgb[(v * kW + u) * 3], 3, 5);
    for (int u = 500; u < 510; ++u) std::fill_n(&f.rgb[(v * kW + u) * 3], 3, 255);
  }
  DepthSensorConfig config;
  config.enabled = true;
  config.sigma_base_m = config.sigma_per_m2 = 0.0;
  config.invalid_fraction = 0.0;
  config.edge_hole_probability = 0.0;
  RgbdFrame before = f;
  ApplyDepthSensor(config, 3, {}, &before, kFx);
  config.steep_angle_deg = 60.0;
  config.steep_hole_probability = 1.0;
  config.dark_hole_probability = 1.0;
  config.highlight_hole_probability = 1.0;
  RgbdFrame after = f;
  ApplyDepthSensor(config, 3, {}, &after, kFx);
  auto holes = [&](const RgbdFrame& g, int u0, int u1) {
    int n = 0;
    for (int v = 1; v + 1 < kH; ++v) {
      for (int u = u0; u < u1; ++u) n += !(g.depth[v * kW + u] > 0);
    }
    return n;
  };
  const int rows = kH - 2;
  EXPECT_EQ(holes(after, 272, 368), 96 * rows);  // the ramp, away from its two kinks
  EXPECT_EQ(holes(after, 100, 110), 10 * rows);  // dark
  EXPECT_EQ(holes(after, 500, 510), 10 * rows);  // highlight
  EXPECT_EQ(holes(after, 380, 490), 0);          // the flat grey table
  EXPECT_EQ(holes(before, 0, kW), 0);
  config.steep_angle_deg = 75.0;  // the ramp (at most 68 degrees) is no longer steep enough
  RgbdFrame milder = f;
  ApplyDepthSensor(config, 3, {}, &milder, kFx);
  EXPECT_EQ(holes(milder, 272, 368), 0);
  // The defaults (probabilities 0) draw nothing more: the noisy frame is the same as before.
  DepthSensorConfig noisy;
  noisy.enabled = true;
  RgbdFrame x = f, y = f;
  ApplyDepthSensor(noisy, 9, {}, &x, kFx);
  noisy.steep_angle_deg = 30.0;  // a limit without a probability changes nothing
  ApplyDepthSensor(noisy, 9, {}, &y, kFx);
  EXPECT_EQ(x.depth, y.depth);
}

TEST(DepthSensor, TheSelfFilterRemovesOnlyTheNamedBodies) {
  RgbdFrame f = BlockOnTable();
  for (int v = 0; v < kH; ++v) {
    for (int u = 300; u < 340; ++u) f.mask[v * kW + u] = 7;  // the block: a robot link
  }
  ApplySelfFilter({7}, &f);
  for (int v = 0; v < kH; ++v) {
    EXPECT_EQ(f.depth[v * kW + 320], 0.0f);
    EXPECT_EQ(f.depth[v * kW + 100], 1.0f);
  }
}

}  // namespace
}  // namespace nasgrasp
