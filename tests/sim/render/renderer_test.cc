#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include "sim/render/camera.h"
#include "sim/render/depth_sensor.h"
#include "sim/robot/grasp_executor.h"
#include "sim/robot/robot.h"
#include "sim/physics/primitive_object.h"

namespace nasgrasp {
namespace {

CameraConfig TopDownCamera(double height_m) {
  CameraConfig camera;
  camera.X_WC = CameraConfig::LookAt({0.5, 0.0, height_m}, {0.5, 0.0, 0.0},
                                     Eigen::Vector3d::UnitX());
  return camera;
}

TEST(RendererTest, EmptyTableSeenFromSeventyCentimetresIsAtSeventyCentimetres) {
  World world;
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);
  ASSERT_EQ(frame.width, 640);
  int table_pixels = 0;
  double worst = 0.0;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (frame.id_at(u, v) != 1) continue;
      ++table_pixels;
      worst = std::max(worst, std::abs(frame.depth_at(u, v) - 0.700));
    }
  }
  EXPECT_EQ(table_pixels, 640 * 480);  // the table fills the view
  EXPECT_LT(worst, 0.001);
}

TEST(RendererTest, CubeFootprintDepthAndBackProjectionMatchTheIntrinsics) {
  World world;
  const double size = 0.05;
  PrimitiveObjectSpec cube = DefaultPrimitive("box");
  const BodyId id = SpawnPrimitive(&world, cube, 0.52, 0.03, 0.0);
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);

  // Predicted footprint of the top face (nearest to the camera): project its corners.
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (double dx : {-0.5, 0.5}) {
    for (double dy : {-0.5, 0.5}) {
      const Eigen::Vector2d px = Project(
          camera.intrinsics, X_CW * Eigen::Vector3d(0.52 + dx * size, 0.03 + dy * size, size));
      u_min = std::min(u_min, px.x());
      u_max = std::max(u_max, px.x());
      v_min = std::min(v_min, px.y());
      v_max = std::max(v_max, px.y());
    }
  }
  int top_pixels = 0;
  double worst_depth = 0.0, worst_point = 0.0;
  int found_u_min = 10000, found_u_max = -1, found_v_min = 10000, found_v_max = -1;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (frame.id_at(u, v) != id.value) continue;
      found_u_min = std::min(found_u_min, u);
      found_u_max = std::max(found_u_max, u);
      found_v_min = std::min(found_v_min, v);
      found_v_max = std::max(found_v_max, v);
      // Pixels well inside the footprint see only the top face.
      if (u < u_min + 1 || u > u_max - 1 || v < v_min + 1 || v > v_max - 1) continue;
      ++top_pixels;
      worst_depth = std::max(worst_depth, std::abs(frame.depth_at(u, v) - (0.70 - size)));
      const Eigen::Vector3d p_W = BackProjectToWorld(camera, u, v, frame.depth_at(u, v));
      const double off_face = std::max({std::abs(p_W.z() - size),
                                        std::max(0.0, std::abs(p_W.x() - 0.52) - size / 2),
                                        std::max(0.0, std::abs(p_W.y() - 0.03) - size / 2)});
      worst_point = std::max(worst_point, off_face);
    }
  }
  // A pixel is covered when its centre is inside the projected face.
  EXPECT_NEAR(found_u_min, std::ceil(u_min), 1.0);
  EXPECT_NEAR(found_u_max, std::floor(u_max), 1.0);
  EXPECT_NEAR(found_v_min, std::ceil(v_min), 1.0);
  EXPECT_NEAR(found_v_max, std::floor(v_max), 1.0);
  EXPECT_GT(top_pixels, 1500);
  EXPECT_LT(worst_depth, 0.001);
  EXPECT_LT(worst_point, 0.002);
}

TEST(RendererTest, SameSceneTwiceIsIdenticalAndMaskLabelsBodies) {
  World world;
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.4);
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  const RgbdFrame a = renderer.Render(world, camera.X_WC);
  const RgbdFrame b = renderer.Render(world, camera.X_WC);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.mask, b.mask);
  // Centre pixel: the cube; a corner: the table.
  EXPECT_EQ(a.id_at(320, 240), id.value);
  EXPECT_EQ(a.id_at(5, 5), 1);
  EXPECT_EQ(world.FindBody(world.table())->name, "table");
}

TEST(RendererTest, RobotAtHomeStaysOutOfTheDefaultView) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  MoveToHome(&robot, GraspSequenceConfig{});
  const CameraConfig camera;  // the eye-to-hand default
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);
  int robot_pixels = 0;
  for (std::uint16_t id : frame.mask) {
    const BodyInfo* body = world.FindBody(BodyId{id});
    if (body != nullptr && body->name.rfind("ur5/", 0) == 0) {
      ++robot_pixels;
    }
  }
  EXPECT_EQ(robot_pixels, 0);
  EXPECT_NEAR(frame.depth_at(320, 240), 0.70, 0.001);
  EXPECT_NE(renderer.description().find("OpenGL"), std::string::npos);
  // Seen from the side, the robot does show up: the check above can fail.
  const Eigen::Isometry3d X_side = CameraConfig::LookAt({0.9, -0.9, 0.8}, {0.3, 0.0, 0.3},
                                                        Eigen::Vector3d::UnitZ());
  const RgbdFrame side = renderer.Render(world, X_side);
  int seen = 0;
  for (std::uint16_t id : side.mask) seen += id > 1;
  EXPECT_GT(seen, 1000);
}

TEST(RendererTest, TransparentObjectGivesHolesOrTheDepthBehind) {
  World world;
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  Appearance glass;
  glass.transparent.insert(id);
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  RgbdFrame frame = renderer.Render(world, camera.X_WC, glass);
  EXPECT_EQ(frame.id_at(320, 240), id.value);
  EXPECT_NEAR(frame.depth_at(320, 240), 0.70, 0.001);  // the table behind
  DepthSensorConfig sensor;  // off, but transparent surfaces still return holes
  ApplyDepthSensor(sensor, 1, glass.TransparentMaskIds(), &frame);
  EXPECT_EQ(frame.depth_at(320, 240), 0.0f);
}

TEST(RendererTest, SensorNoiseIsSeededAndDepthDependent) {
  World world;
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  const RgbdFrame clean = renderer.Render(world, camera.X_WC);
  DepthSensorConfig sensor;
  sensor.enabled = true;
  RgbdFrame a = clean, b = clean, c = clean;
  ApplyDepthSensor(sensor, 7, {}, &a);
  ApplyDepthSensor(sensor, 7, {}, &b);
  ApplyDepthSensor(sensor, 8, {}, &c);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.depth, c.depth);
  double sum = 0, sum2 = 0;
  int n = 0, holes = 0;
  for (float z : a.depth) {
    if (z == 0) {
      ++holes;
      continue;
    }
    sum += z - 0.70;
    sum2 += (z - 0.70) * (z - 0.70);
    ++n;
  }
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, 0.001 + 0.002 * 0.49, 0.0003);
  EXPECT_NEAR(static_cast<double>(holes) / a.depth.size(), 0.002, 0.001);
}

TEST(GlProjectionTest, MetricDepthInvertsTheDepthBuffer) {
  CameraIntrinsics k;
  const Eigen::Matrix4d P = GlProjection(k);
  for (double z : {0.1, 0.7, 2.5}) {
    const Eigen::Vector4d clip = P * Eigen::Vector4d(0.0, 0.0, -z, 1.0);
    const double d = 0.5 * (clip.z() / clip.w()) + 0.5;
    EXPECT_NEAR(MetricDepth(d, k.near_m, k.far_m), z, 1e-9);
  }
  EXPECT_EQ(MetricDepth(1.0, k.near_m, k.far_m), 0.0);
}

}  // namespace
}  // namespace nasgrasp

namespace nasgrasp {
namespace {

TEST(RendererTest, AppearanceOverridesColoursOnTheRenderSideOnly) {
  World world;
  const CameraConfig camera = TopDownCamera(0.70);
  Renderer renderer(camera.intrinsics);
  const RgbdFrame plain = renderer.Render(world, camera.X_WC);
  Appearance white_table;
  white_table.colors[world.table()] = Eigen::Vector4f(1.0f, 1.0f, 1.0f, 1.0f);
  const RgbdFrame white = renderer.Render(world, camera.X_WC, white_table);
  const std::size_t centre = (240 * 640 + 320) * 3;
  for (int c = 0; c < 3; ++c) EXPECT_GT(white.rgb[centre + c], plain.rgb[centre + c] + 20) << c;
  EXPECT_EQ(white.depth, plain.depth);  // the geometry is the world's, untouched
  // Nothing sticks to the renderer or the world: the next plain frame is the first one again.
  EXPECT_EQ(renderer.Render(world, camera.X_WC).rgb, plain.rgb);
}

}  // namespace
}  // namespace nasgrasp

namespace nasgrasp {
namespace {

// The render-only room: an oblique view that sees past the table's far edge gets the floor and
// walls there (mask 0, a return), and looking straight down nothing changes.
TEST(RendererTest, RoomGivesAnObliqueViewABackgroundAndLeavesTheOverheadViewAlone) {
  World world;
  const CameraView view = CameraPresetView("cornell_kinect");
  const Eigen::Isometry3d X_WC = CameraConfig::LookAt(view.position, view.target, Eigen::Vector3d::UnitZ());
  Renderer renderer(view.intrinsics);
  Appearance room;
  room.room = true;
  const RgbdFrame bare = renderer.Render(world, X_WC), with_room = renderer.Render(world, X_WC, room);
  int bare_holes = 0, room_holes = 0, background = 0;
  for (std::size_t i = 0; i < bare.depth.size(); ++i) {
    bare_holes += !(bare.depth[i] > 0);
    room_holes += !(with_room.depth[i] > 0);
    background += with_room.mask[i] == 0;
  }
  EXPECT_GT(bare_holes, 10000);  // beyond the table's far edge
  EXPECT_EQ(room_holes, 0);
  EXPECT_GE(background, bare_holes);  // the room is background in the mask
  const CameraConfig overhead;
  Renderer top(overhead.intrinsics);
  EXPECT_EQ(top.Render(world, overhead.X_WC).depth, top.Render(world, overhead.X_WC, room).depth);
}

}  // namespace
}  // namespace nasgrasp

namespace nasgrasp {
namespace {

// Shadow mapping: a 15 cm tall box lit from +X of W darkens the table on its -X side (the image's
// bottom for the default camera, whose image up is +X), not on its +X side; without shadows the
// two sides are the same.
TEST(RendererTest, AShadowFallsOnTheSideAwayFromTheLight) {
  World world;
  PrimitiveObjectSpec tall = DefaultPrimitive("box");
  tall.size_m = Eigen::Vector3d(0.05, 0.05, 0.15);
  SpawnPrimitive(&world, tall, 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  Lighting lighting;
  lighting.shadows = true;
  lighting.key_direction_W = Eigen::Vector3d(1.0, 0.0, 1.0);  // towards the light: +X and up
  auto side_brightness = [&](const RgbdFrame& f, double x) {  // table pixels around (x, 0)
    const Eigen::Vector2d px = Project(camera.intrinsics, camera.X_WC.inverse() * Eigen::Vector3d(x, 0.0, 0.0));
    double sum = 0;
    int n = 0;
    for (int dv = -3; dv <= 3; ++dv) {
      for (int du = -3; du <= 3; ++du) {
        const int u = static_cast<int>(px.x()) + du, v = static_cast<int>(px.y()) + dv;
        if (f.id_at(u, v) != 1) continue;
        sum += f.rgb[(static_cast<std::size_t>(v) * f.width + u) * 3];
        ++n;
      }
    }
    return n > 0 ? sum / n : -1.0;
  };
  renderer.set_lighting(lighting);
  const RgbdFrame lit = renderer.Render(world, camera.X_WC);
  const double away = side_brightness(lit, 0.5 - 0.07), toward = side_brightness(lit, 0.5 + 0.07);
  ASSERT_GT(away, 0);
  ASSERT_GT(toward, 0);
  EXPECT_LT(away, toward - 10);  // in the shadow: the key light's share is gone
  lighting.shadows = false;
  renderer.set_lighting(lighting);
  const RgbdFrame flat = renderer.Render(world, camera.X_WC);
  EXPECT_NEAR(side_brightness(flat, 0.5 - 0.07), side_brightness(flat, 0.5 + 0.07), 2.0);
  EXPECT_EQ(flat.depth, lit.depth);  // shadows change the colour only
}

}  // namespace
}  // namespace nasgrasp
