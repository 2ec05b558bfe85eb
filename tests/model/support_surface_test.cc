#include "model/support_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/preprocess.h"

namespace nasgrasp {
namespace {

constexpr int kSide = 224;
constexpr double kFocalPx = 525.0;

// Z-depth of a table seen by a pinhole camera (focal kFocalPx, centre at the image centre) whose
// optical axis meets the table at `distance_m`, the table tilted by `tilt_rad` about the image's
// horizontal axis (rows further up are further away), with a 3 cm tall box standing on it over
// columns 90..130 and rows 100..140 (its top is 3 cm nearer than the table would be there).
cv::Mat TableWithBox(double distance_m, double tilt_rad) {
  cv::Mat depth(kSide, kSide, CV_32FC1);
  for (int v = 0; v < kSide; ++v) {
    for (int u = 0; u < kSide; ++u) {
      const double y = (v - kSide / 2.0) / kFocalPx;
      // The ray (x, y, 1) z meets the plane n . X = distance with n = (0, sin, cos).
      double z = distance_m / (std::sin(tilt_rad) * y + std::cos(tilt_rad));
      const bool on_box = u >= 90 && u < 130 && v >= 100 && v < 140;
      if (on_box) z -= 0.03 * std::cos(tilt_rad);
      depth.at<float>(v, u) = static_cast<float>(z);
    }
  }
  return depth;
}

TEST(SupportSurfaceTest, FitsATiltedTableAndIgnoresTheBoxOnIt) {
  const cv::Mat depth = TableWithBox(1.1, 0.7);  // 40 degrees: depth spans ~0.3 m over the image
  double lo, hi;
  cv::minMaxLoc(depth, &lo, &hi);
  ASSERT_GT(hi - lo, 0.2);
  const cv::Mat surface = FitSupportSurface(depth);
  const cv::Mat table = TableWithBox(1.1, 0.7);
  double worst_table = 0.0, box_height = 0.0;
  for (int v = 0; v < kSide; ++v) {
    for (int u = 0; u < kSide; ++u) {
      const double residual = depth.at<float>(v, u) - surface.at<float>(v, u);
      const bool on_box = u >= 90 && u < 130 && v >= 100 && v < 140;
      if (on_box) {
        box_height = std::max(box_height, -residual);
      } else {
        worst_table = std::max(worst_table, std::abs(residual));
      }
    }
  }
  EXPECT_LT(worst_table, 0.002);     // the table is fitted to within 2 mm everywhere
  EXPECT_NEAR(box_height, 0.023, 0.003);  // and the box stands out by its height along the ray
}

TEST(SupportSurfaceTest, SupportScalingMakesATiltedViewLookLikeAStraightDownOne) {
  ArchSpec spec;
  spec.input = "depth";
  const CropBox crop{0, 0, kSide};
  auto input = [&](const cv::Mat& depth) { return PrepareInput(cv::Mat(), depth, spec, crop); };
  spec.depth_scaling = DepthScaling::kCrop;
  const torch::Tensor flat_crop = input(TableWithBox(0.7, 0.0)), tilted_crop = input(TableWithBox(1.1, 0.7));
  spec.depth_scaling = DepthScaling::kSupport;
  const torch::Tensor flat_support = input(TableWithBox(0.7, 0.0)), tilted_support = input(TableWithBox(1.1, 0.7));
  // Straight down, the two scalings agree (the table at 1, the box top at 0).
  EXPECT_LT((flat_crop - flat_support).abs().max().item<float>(), 0.01);
  // Tilted, crop scaling turns the table into a ramp and the box into a small step on it; support
  // scaling gives the straight-down picture back.
  EXPECT_GT((tilted_crop - flat_crop).abs().mean().item<float>(), 0.2);
  EXPECT_LT((tilted_support - flat_support).abs().mean().item<float>(), 0.02);
  EXPECT_NEAR(tilted_support[0][0][120][110].item<float>(), 0.0, 0.05);
  EXPECT_NEAR(tilted_support[0][0][20][20].item<float>(), 1.0, 0.05);
}

TEST(SupportSurfaceTest, BareTableIsNotStretchedIntoNoise) {
  cv::Mat depth(kSide, kSide, CV_32FC1, cv::Scalar(0.7));
  cv::RNG rng(1);
  cv::Mat noise(kSide, kSide, CV_32FC1);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.0003);  // 0.3 mm sensor noise
  depth += noise;
  ArchSpec spec;
  spec.input = "depth";
  spec.depth_scaling = DepthScaling::kSupport;
  const torch::Tensor x = PrepareInput(cv::Mat(), depth, spec, CropBox{0, 0, kSide});
  EXPECT_GT(x.min().item<float>(), 0.5);  // crop scaling would spread the noise over 0..1
}

TEST(SupportSurfaceTest, UnknownScalingIsRejectedAndTheSpecRoundTrips) {
  ArchSpec spec;
  spec.depth_scaling = DepthScaling::kSupport;
  EXPECT_EQ(ArchSpec::Parse(spec.Serialize()).depth_scaling, DepthScaling::kSupport);
  EXPECT_EQ(ArchSpec::Parse("arch=B,H,SE,L,A,H,SE,K;input=rgbd;rsc=full;channels=32").depth_scaling, DepthScaling::kCrop);
  EXPECT_THROW(ArchSpec::Parse("arch=B,H,SE,L,A,H,SE,K;input=rgbd;rsc=full;channels=32;depth=plane"),
               std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
