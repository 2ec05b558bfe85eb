// The dataset's candidates on a ring seen from the default camera: object-pixel centres never
// reach the middle of its hole; with hull_fraction some centres are drawn there, aimed at the
// ring, and plan to commands whose fingers close across the hole.

#include <gtest/gtest.h>

#include <cmath>

#include "runner/dataset/dataset_candidates.h"

namespace nasgrasp {
namespace {

constexpr int kRing = 5;                      // the ring's mask id
constexpr double kOuterPx = 28, kInnerPx = 18;  // radii around the image centre [px]

// A 2 cm tall ring (6.4 cm across, 4.1 cm hole at 0.70 m and fx 615) on the table, seen straight
// down: table depth 0.70 m, the ring's top 0.68 m.
RgbdFrame RingFrame(const CameraConfig& camera) {
  RgbdFrame f;
  f.width = camera.intrinsics.width;
  f.height = camera.intrinsics.height;
  f.rgb.assign(static_cast<std::size_t>(f.width) * f.height * 3, 128);
  f.depth.assign(static_cast<std::size_t>(f.width) * f.height, 0.70f);
  f.mask.assign(f.depth.size(), 1);  // the table
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const double r = std::hypot(u - f.width / 2.0, v - f.height / 2.0);
      if (r >= kInnerPx && r <= kOuterPx) {
        f.depth[v * f.width + u] = 0.68f;
        f.mask[v * f.width + u] = kRing;
      }
    }
  }
  return f;
}

double FromCentre(const PixelGrasp& g, const RgbdFrame& f) {
  return std::hypot(g.u - f.width / 2.0, g.v - f.height / 2.0);
}

TEST(DatasetCandidatesTest, OutlinePixelsAreTheHole) {
  const CameraConfig camera;
  const RgbdFrame frame = RingFrame(camera);
  const auto hole = OutlinePixelsOffObjects(frame, BodyId{kRing}, {BodyId{kRing}});
  // The disc inside the inner radius, give or take the hull's pixel edge.
  const double disc = M_PI * kInnerPx * kInnerPx;
  EXPECT_NEAR(static_cast<double>(hole.size()), disc, 0.1 * disc);
  for (int pixel : hole) {
    const double r = std::hypot(pixel % frame.width - frame.width / 2.0, pixel / frame.width - frame.height / 2.0);
    EXPECT_LT(r, kOuterPx + 1) << pixel;
    EXPECT_NE(frame.mask[pixel], kRing);
  }
}

// A disc is convex: nothing inside its outline is off it, not even a rim pixel (a polygon fill
// that covers its boundary line would add one all round).
TEST(DatasetCandidatesTest, AConvexObjectHasNoOutlinePixelsOffIt) {
  const CameraConfig camera;
  RgbdFrame frame = RingFrame(camera);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (std::hypot(u - frame.width / 2.0, v - frame.height / 2.0) < kInnerPx) frame.mask[v * frame.width + u] = kRing;
    }
  }
  EXPECT_TRUE(OutlinePixelsOffObjects(frame, BodyId{kRing}, {BodyId{kRing}}).empty());
}

TEST(DatasetCandidatesTest, HullFractionDrawsGraspsAcrossTheHole) {
  const CameraConfig camera;
  const RgbdFrame frame = RingFrame(camera);
  const GripperPlanning planning{GripperConfig{}, GraspSequenceConfig{}};
  CandidateConfig config;
  config.antipodal = 0;  // the random draws only
  config.planned = 120;
  auto deep_in_hole = [&](const std::vector<DenseCandidate>& candidates, int* planned) {
    int n = 0;
    *planned = 0;
    for (const auto& c : candidates) {
      if (FromCentre(c.grasp, frame) > kInnerPx - config.target_search_px - 1) continue;
      ++n;
      EXPECT_EQ(c.target, 0);
      *planned += c.plan.command.has_value();
    }
    return n;
  };
  int planned = 0;
  const auto plain = DrawDenseCandidates(config, PixelGraspConfig{}, planning, camera, frame, {BodyId{kRing}}, 7);
  EXPECT_EQ(deep_in_hole(plain, &planned), 0);
  config.hull_fraction = 0.3;
  const auto with_hull = DrawDenseCandidates(config, PixelGraspConfig{}, planning, camera, frame, {BodyId{kRing}}, 7);
  const int in_hole = deep_in_hole(with_hull, &planned);
  EXPECT_GE(in_hole, 10);
  EXPECT_GE(planned, 1) << "an opening wider than the ring lets the fingers down outside it";
}

}  // namespace
}  // namespace nasgrasp
