// Camera presets: the named viewpoints, and the cornell_kinect table seen at the depths of the
// real Cornell samples (an independent reference: the shared real data, skipped without it).

#include "sim/render/camera.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "sim/render/renderer.h"
#include "sim/physics/world.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

CameraConfig FromView(const CameraView& view) {
  CameraConfig camera;
  camera.intrinsics = view.intrinsics;
  camera.X_WC = CameraConfig::LookAt(view.position, view.target, Eigen::Vector3d::UnitZ());
  return camera;
}

double AxisTiltDeg(const CameraView& view) {
  return std::acos((view.position - view.target).normalized().z()) * 180.0 / M_PI;
}

TEST(CameraPresets, NamedViewpoints) {
  EXPECT_EQ(CameraPresetNames(), (std::vector<std::string>{"overhead_d435", "cornell_kinect", "oblique_d435"}));
  const CameraView overhead = CameraPresetView("overhead_d435");
  EXPECT_TRUE(overhead.position.isApprox(CameraConfig::DefaultCameraPose().translation()));
  EXPECT_EQ(overhead.intrinsics.fx, 615.0);
  const CameraView kinect = CameraPresetView("cornell_kinect");
  // The means of the table-plane fits over the 11 real Cornell samples (docs/sensor.md,
  // "cornell_kinect": a RANSAC plane per image, heights 0.646-0.700 m, tilts 52.7-57.7 degrees).
  EXPECT_NEAR(kinect.position.z(), 0.672, 1e-9);
  EXPECT_NEAR(AxisTiltDeg(kinect), 55.2, 1e-9);
  EXPECT_EQ(kinect.intrinsics.fx, 525.0);
  EXPECT_NEAR(AxisTiltDeg(CameraPresetView("oblique_d435")), 35.0, 1e-9);
  EXPECT_NEAR((CameraPresetView("oblique_d435").position - CameraPresetView("oblique_d435").target).norm(), 0.60, 1e-12);
  EXPECT_NE(testing::ErrorOf([] { CameraPresetView("webcam"); }).find("valid: overhead_d435, cornell_kinect, oblique_d435"),
            std::string::npos);
}

// The real samples: ../shared/data/cornell beside the checkout, else /work/shared/data/cornell.
fs::path CornellDir() {
  const fs::path beside = fs::path(NASGRASP_SOURCE_ROOT) / ".." / "shared" / "data" / "cornell";
  return fs::exists(beside) ? beside : fs::path("/work/shared/data/cornell");
}

// Down the image's middle column, from the centre row to the bottom, where the real samples see
// their table: the rendered table's range (the real files store sqrt(x^2+y^2+z^2), not Z) is
// within 5 cm of the mean of the 11 real depth images.
TEST(CameraPresets, CornellKinectTableIsAtTheRealSamplesDepths) {
  std::vector<cv::Mat> real;
  if (fs::exists(CornellDir())) {
    for (const auto& entry : fs::directory_iterator(CornellDir())) {
      if (entry.path().string().size() > 6 && entry.path().string().substr(entry.path().string().size() - 6) == "d.tiff") {
        real.push_back(cv::imread(entry.path().string(), cv::IMREAD_UNCHANGED));
      }
    }
  }
  if (real.empty()) GTEST_SKIP() << "no real Cornell samples in " << CornellDir();
  World world;  // the table alone
  const CameraConfig camera = FromView(CameraPresetView("cornell_kinect"));
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);
  const auto& k = camera.intrinsics;
  const int u = 320;
  for (int v = 240; v < 480; v += 20) {
    double mean = 0.0;
    for (const cv::Mat& d : real) mean += d.at<float>(v, u) / real.size();
    const double z = frame.depth_at(u, v);
    const double range = z * std::sqrt(1.0 + std::pow((u - k.cx) / k.fx, 2) + std::pow((v - k.cy) / k.fy, 2));
    EXPECT_NEAR(range, mean, 0.05) << "row " << v;
  }
}

}  // namespace
}  // namespace nasgrasp
