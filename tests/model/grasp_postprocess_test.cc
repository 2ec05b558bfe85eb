#include "model/grasp_postprocess.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nasgrasp {
namespace {

struct Maps {
  FloatImage quality, cos2, sin2, width;
};

// A quality blob at (u0, v0) and constant angle and width maps, as a perfect network would give.
Maps Synthetic(int w, int h, double u0, double v0, double angle, double opening_px, double scale) {
  Maps m;
  for (FloatImage* image : {&m.quality, &m.cos2, &m.sin2, &m.width}) {
    image->width = w;
    image->height = h;
    image->data.assign(static_cast<std::size_t>(w) * h, 0.0f);
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double d2 = (u - u0) * (u - u0) + (v - v0) * (v - v0);
      m.quality.at(u, v) = static_cast<float>(std::exp(-d2 / (2 * 4.0 * 4.0)));
      m.cos2.at(u, v) = static_cast<float>(std::cos(2 * angle));
      m.sin2.at(u, v) = static_cast<float>(std::sin(2 * angle));
      m.width.at(u, v) = static_cast<float>(opening_px / scale);
    }
  }
  return m;
}

double AngleDifferenceDeg(double a, double b) {
  double d = std::remainder(a - b, M_PI);  // grasps are symmetric: modulo 180 degrees
  return std::abs(d) * 180.0 / M_PI;
}

TEST(GraspPostprocessTest, RecoversAKnownGraspIncludingNearNinetyDegrees) {
  PostprocessConfig config;
  for (double angle_deg : {0.0, 30.0, -45.0, 89.0, -89.0, 90.0}) {
    const double angle = angle_deg * M_PI / 180.0;
    const Maps m = Synthetic(224, 224, 101.0, 87.0, angle, 40.0, config.width_scale_px);
    const auto grasps = ExtractGrasps(m.quality, m.cos2, m.sin2, m.width, config);
    ASSERT_FALSE(grasps.empty());
    const PixelGrasp& g = grasps.front();
    EXPECT_NEAR(g.u, 101.0, 1.0) << angle_deg;
    EXPECT_NEAR(g.v, 87.0, 1.0) << angle_deg;
    EXPECT_LT(AngleDifferenceDeg(g.angle_rad, angle), 1.0) << angle_deg << " got " << g.angle_rad * 180 / M_PI;
    EXPECT_NEAR(g.opening_px, 40.0, 1.0);
    EXPECT_GT(g.angle_rad, -M_PI / 2 - 1e-9);
    EXPECT_LE(g.angle_rad, M_PI / 2 + 1e-9);
  }
}

TEST(GraspPostprocessTest, AngleSmoothingDoesNotBreakAtTheWrap) {
  // Left half at +89 degrees, right half at -89: across the seam the grasp is still ~90 degrees
  // (their cos/sin of 2 theta are nearly equal), never ~0 as averaging raw angles would give.
  PostprocessConfig config;
  Maps m = Synthetic(64, 64, 32.0, 32.0, 0.0, 30.0, config.width_scale_px);
  for (int v = 0; v < 64; ++v) {
    for (int u = 0; u < 64; ++u) {
      const double a = (u < 32 ? 89.0 : -89.0) * M_PI / 180.0;
      m.cos2.at(u, v) = static_cast<float>(std::cos(2 * a));
      m.sin2.at(u, v) = static_cast<float>(std::sin(2 * a));
    }
  }
  const auto grasps = ExtractGrasps(m.quality, m.cos2, m.sin2, m.width, config);
  ASSERT_FALSE(grasps.empty());
  EXPECT_LT(AngleDifferenceDeg(grasps[0].angle_rad, M_PI / 2), 1.5);
}

TEST(GraspPostprocessTest, PeaksRespectDistanceThresholdAndOrder) {
  PostprocessConfig config;
  config.min_peak_distance_px = 10;
  config.quality_threshold = 0.3;
  Maps m = Synthetic(100, 100, 20.0, 20.0, 0.0, 30.0, config.width_scale_px);
  Maps second = Synthetic(100, 100, 70.0, 60.0, 0.0, 30.0, config.width_scale_px);
  for (std::size_t i = 0; i < m.quality.data.size(); ++i) {
    m.quality.data[i] = std::max(m.quality.data[i], 0.8f * second.quality.data[i]);
  }
  const auto grasps = ExtractGrasps(m.quality, m.cos2, m.sin2, m.width, config);
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_NEAR(grasps[0].u, 20.0, 1.0);
  EXPECT_NEAR(grasps[1].u, 70.0, 1.0);
  EXPECT_GT(grasps[0].quality, grasps[1].quality);
  config.quality_threshold = 0.9;  // both blobs are smoothed below this
  EXPECT_TRUE(ExtractGrasps(m.quality, m.cos2, m.sin2, m.width, config).empty());
}

TEST(GraspPostprocessTest, MismatchedMapsAreRejected) {
  Maps m = Synthetic(32, 32, 16, 16, 0, 10, 150);
  m.width.width = 16;
  EXPECT_THROW(ExtractGrasps(m.quality, m.cos2, m.sin2, m.width), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
