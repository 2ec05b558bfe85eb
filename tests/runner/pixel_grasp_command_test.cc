// A grasp in the image becomes the robot's top-down command in one place: checked against the
// camera model by hand, and against the depth of a frame.

#include <gtest/gtest.h>

#include <cmath>

#include "runner/pixel_grasp_command.h"

namespace nasgrasp {
namespace {

PixelGrasp At(const Eigen::Vector2d& px, double angle_rad, double opening_px) {
  PixelGrasp g;
  g.u = px.x();
  g.v = px.y();
  g.angle_rad = angle_rad;
  g.opening_px = opening_px;
  return g;
}

TEST(PixelGraspCommandTest, ImageGraspBecomesTheTopDownGraspOfTheCube) {
  // The default camera looks down with image up = +X of W, so image right = -Y of W.
  const CameraConfig camera;
  const Eigen::Vector2d px = Project(camera.intrinsics, camera.X_WC.inverse() * Eigen::Vector3d(0.52, 0.03, 0.05));
  PixelGraspConfig config;
  config.descend_m = 0.02;
  config.min_tcp_z_m = 0.015;
  // A closing line along the image's u axis is along -Y (or +Y) of W: yaw +-pi/2.
  const GraspCommand g = ImageGraspToCommand(camera, At(px, 0.0, 0.05 * 615 / 0.65), 0.65, config, 0.085);
  EXPECT_NEAR(g.p_WT.x(), 0.52, 1e-6);
  EXPECT_NEAR(g.p_WT.y(), 0.03, 1e-6);
  EXPECT_NEAR(g.p_WT.z(), 0.03, 1e-6);
  EXPECT_NEAR(std::abs(g.yaw), M_PI / 2, 1e-6);
  EXPECT_NEAR(g.width_m, 0.05, 1e-6);
  // Image angle +90 degrees (closing line pointing up in the image) is along +X of W.
  EXPECT_NEAR(ImageGraspToCommand(camera, At(px, M_PI / 2, 30), 0.65, config, 0.085).yaw, 0.0, 1e-6);
  // Never below the minimum TCP height, never wider than the stroke.
  config.descend_m = 0.05;
  EXPECT_NEAR(ImageGraspToCommand(camera, At(px, 0, 30), 0.69, config, 0.085).p_WT.z(), 0.015, 1e-9);
  EXPECT_NEAR(ImageGraspToCommand(camera, At(px, 0, 300), 0.65, config, 0.085).width_m, 0.085, 1e-12);
  EXPECT_NEAR(ImageGraspToCommand(camera, At(px, 0, 300), 0.65, config, 0.05).width_m, 0.05, 1e-12);
}

TEST(PixelGraspCommandTest, SurfaceIsTheNearestReturnInTheWindowAndHolesGiveNothing) {
  const CameraConfig camera;
  RgbdFrame frame;
  frame.width = 640;
  frame.height = 480;
  frame.depth.assign(640 * 480, 0.70f);
  frame.depth[240 * 640 + 321] = 0.65f;  // one pixel of an object's top, inside the 5 x 5 window
  const PixelGraspConfig config;
  const auto near = CommandFromPixelGrasp(camera, frame, At({320, 240}, 0, 20), config, 0.085);
  ASSERT_TRUE(near.has_value());
  const GraspCommand at_top = ImageGraspToCommand(camera, At({320, 240}, 0, 20), 0.65f, config, 0.085);
  EXPECT_EQ(near->p_WT, at_top.p_WT);
  EXPECT_EQ(near->yaw, at_top.yaw);
  EXPECT_EQ(near->width_m, at_top.width_m);
  for (int v = 230; v <= 250; ++v) {
    for (int u = 310; u <= 330; ++u) frame.depth[v * 640 + u] = 0.0f;
  }
  EXPECT_FALSE(CommandFromPixelGrasp(camera, frame, At({320, 240}, 0, 20), config, 0.085).has_value());
}

}  // namespace
}  // namespace nasgrasp
