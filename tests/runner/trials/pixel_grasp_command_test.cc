// A grasp in the image becomes the robot's top-down command in one place: checked against the
// camera model by hand, and against the depth of a frame.

#include <gtest/gtest.h>

#include <cmath>

#include "runner/trials/pixel_grasp_command.h"

#include <gmock/gmock.h>

#include "objects/catalogue.h"
#include "sim/render/depth_sensor.h"
#include "sim/trial/scene_object.h"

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
  PixelGraspConfig config;
  config.grasp_depth = "centre";  // the surface rule alone, without footprints or finger check
  config.finger_check = false;
  const GripperPlanning gripper;
  const auto near = PlanPixelGrasp(camera, frame, At({320, 240}, 0, 20), config, gripper).command;
  ASSERT_TRUE(near.has_value());
  const GraspCommand at_top = ImageGraspToCommand(camera, At({320, 240}, 0, 20), 0.65f, config, 0.085);
  EXPECT_EQ(near->p_WT, at_top.p_WT);
  EXPECT_EQ(near->yaw, at_top.yaw);
  EXPECT_EQ(near->width_m, at_top.width_m);
  for (int v = 230; v <= 250; ++v) {
    for (int u = 310; u <= 330; ++u) frame.depth[v * 640 + u] = 0.0f;
  }
  const PixelGraspPlan hole = PlanPixelGrasp(camera, frame, At({320, 240}, 0, 20), config, gripper);
  EXPECT_FALSE(hole.command.has_value());
  EXPECT_EQ(hole.problem, "no depth under the detected grasp");
}

// A catalogue object standing at (0.5, 0) seen by the default camera, and a grasp centred at
// (x, y) on its top closing along Y of W.
struct RenderedScene {
  CameraConfig camera;
  RgbdFrame frame;
};

RenderedScene Render(const std::string& object) {
  World world;
  PlaceObject(&world, Catalogue::Default().Spec(*Catalogue::Default().Find(object)), 0.5, 0.0, 0.0);
  RenderedScene scene;
  Renderer renderer(scene.camera.intrinsics);
  scene.frame = renderer.Render(world, scene.camera.X_WC);
  return scene;
}

PixelGrasp GraspAt(const RenderedScene& scene, double x, double y, double z) {
  const Eigen::Vector2d px = Project(scene.camera.intrinsics, scene.camera.X_WC.inverse() * Eigen::Vector3d(x, y, z));
  return At(px, 0.0, 40);  // image u is -Y of W: closing along Y
}

TEST(PixelGraspCommandTest, FootprintsGripTheBallNearItsEquatorAndTheCupAcrossItsWalls) {
  const PixelGraspConfig config;  // footprints, finger check on
  const GripperPlanning gripper;
  const RenderedScene ball = Render("ball");  // 6.5 cm: equator at 32.5 mm
  const PixelGraspPlan on_ball = PlanPixelGrasp(ball.camera, ball.frame, GraspAt(ball, 0.5, 0.0, 0.065), config, gripper);
  ASSERT_TRUE(on_ball.command.has_value()) << on_ball.problem;
  EXPECT_NEAR(on_ball.command->p_WT.z(), 0.0325, 0.01);
  EXPECT_NEAR(on_ball.between_z_m, 0.065, 0.003);
  EXPECT_LT(std::max(on_ball.finger_z_m[0], on_ball.finger_z_m[1]), 0.003);  // the table beside it

  const RenderedScene cup = Render("cup");  // 9 cm tall, rim radius 38 mm, hollow
  const PixelGraspPlan on_cup = PlanPixelGrasp(cup.camera, cup.frame, GraspAt(cup, 0.5, 0.0, 0.09), config, gripper);
  ASSERT_TRUE(on_cup.command.has_value()) << on_cup.problem;
  const double tips = on_cup.command->p_WT.z() - gripper.gripper.tip_below_tcp_m;
  EXPECT_LT(tips, 0.09 - 0.03);  // the pads reach well down the walls, not onto the rim
  EXPECT_GT(tips, 0.0);
  // The "centre" rule puts the TCP 2 cm below the nearest return: on the cup that is the floor
  // inside or the rim, never the walls' middle.
  PixelGraspConfig centre = config;
  centre.grasp_depth = "centre";
  centre.finger_check = false;
  const auto old = PlanPixelGrasp(cup.camera, cup.frame, GraspAt(cup, 0.5, 0.0, 0.09), centre, gripper).command;
  ASSERT_TRUE(old.has_value());
  EXPECT_GT(std::abs(old->p_WT.z() - on_cup.command->p_WT.z()), 0.005);
}

TEST(PixelGraspCommandTest, AFingerOnTheCanIsRejectedAndTheNextRankedGraspTried) {
  const GripperPlanning gripper;
  const RenderedScene can = Render("can");  // 6.6 cm wide, 12 cm tall
  // 2 cm off the axis along the closing line: the open finger's footprint lands on the can's top.
  const PixelGrasp off = GraspAt(can, 0.5, 0.02, 0.12), centred = GraspAt(can, 0.5, 0.0, 0.12);
  PixelGraspConfig config;
  config.grasp_centre = "pixel";  // each grasp where it is drawn
  const PixelGraspPlan rejected = PlanPixelGrasp(can.camera, can.frame, off, config, gripper);
  EXPECT_FALSE(rejected.command.has_value());
  EXPECT_THAT(rejected.problem, ::testing::HasSubstr("finger would come down on a surface"));
  const PixelGraspPlan chosen = ChooseRankedGrasp(can.camera, can.frame, {off, centred}, config, gripper);
  ASSERT_TRUE(chosen.command.has_value()) << chosen.problem;
  EXPECT_EQ(chosen.rank, 1);
  // The palm (40 mm above the TCP) stays above the 12 cm top.
  EXPECT_NEAR(chosen.command->p_WT.z(), 0.12 + config.finger_clearance_m - gripper.gripper.palm_above_tcp_m, 0.003);
  // Without the finger check the best grasp is executed as it is.
  config.finger_check = false;
  const PixelGraspPlan unchecked = ChooseRankedGrasp(can.camera, can.frame, {off, centred}, config, gripper);
  EXPECT_EQ(unchecked.rank, 0);
  EXPECT_TRUE(unchecked.command.has_value());
}

TEST(PixelGraspCommandTest, TheBottleIsGrippedOnItsNeckBecauseThePalmMustClearItsTop) {
  const GripperPlanning gripper;
  const RenderedScene bottle = Render("bottle");  // body to 14 cm, neck 18-23.5 cm
  const PixelGraspPlan plan = PlanPixelGrasp(bottle.camera, bottle.frame, GraspAt(bottle, 0.5, 0.0, 0.235),
                                             PixelGraspConfig{}, gripper);
  ASSERT_TRUE(plan.command.has_value()) << plan.problem;
  const double tips = plan.command->p_WT.z() - gripper.gripper.tip_below_tcp_m;
  EXPECT_GT(tips, 0.18 - 0.005);  // on the neck, not the shoulder
  EXPECT_LT(tips, 0.235 - 0.03);
  // A grasp centred on the body beside the neck: the palm would come down on the neck.
  const PixelGraspPlan beside = PlanPixelGrasp(bottle.camera, bottle.frame, GraspAt(bottle, 0.53, 0.0, 0.15),
                                               PixelGraspConfig{}, gripper);
  EXPECT_FALSE(beside.command.has_value());
}

// The thin plate seen through the trials' depth-sensor model (seed 7).
RenderedScene NoisyPlate() {
  RenderedScene plate = Render("thin_plate");
  DepthSensorConfig sensor;
  sensor.enabled = true;
  ApplyDepthSensor(sensor, 7, {}, &plate.frame);
  return plate;
}

// The thin plate (12 x 6 cm, 5 mm thick, its short side along Y) under the trials' sensor noise
// (about 2 mm at 0.70 m). Read as the plain maximum, a few hundred noisy table returns put the
// table under the fingers 5-6 mm up and the plate's top at 10-12 mm; with the fingertips 5 mm
// above that, no grasp of the plate passed the finger check. Read through the 3 x 3 median,
// the table under the fingers is the table and the fingertips go to the 2 mm table limit.
TEST(PixelGraspCommandTest, TheThinPlateIsGrippedAtTheTableLimitUnderSensorNoise) {
  const RenderedScene plate = NoisyPlate();
  const GripperPlanning gripper;
  PixelGrasp across = GraspAt(plate, 0.5, 0.0, 0.005);
  across.opening_px = 0.07 * 615 / 0.695;  // 7 cm, the short side and a margin
  const PixelGraspConfig config;
  const PixelGraspPlan plan = PlanPixelGrasp(plate.camera, plate.frame, across, config, gripper);
  ASSERT_TRUE(plan.command.has_value()) << plan.problem;
  EXPECT_NEAR(plan.command->p_WT.z(), config.min_tcp_z_m, 1e-9);
  EXPECT_LT(std::max(plan.finger_z_m[0], plan.finger_z_m[1]), config.table_band_m);
  EXPECT_GT(plan.between_z_m, 0.004);  // the maximum of ~1,400 filtered returns: 3.5 sigma up
  EXPECT_LT(plan.between_z_m, 0.0095);
  // A finger footprint on the plate itself (the grasp 4 cm off along the closing line, kept
  // there) is not the table: rejected.
  PixelGraspConfig kept = config;
  kept.grasp_centre = "pixel";
  const PixelGraspPlan off = PlanPixelGrasp(plate.camera, plate.frame, GraspAt(plate, 0.5, 0.04, 0.005), kept, gripper);
  EXPECT_FALSE(off.command.has_value());
}

// The cornell_kinect preset's camera: 1.18 m from (0.5, 0), 55 degrees from the vertical.
CameraConfig Oblique() {
  const CameraView view = CameraPresetView("cornell_kinect");
  CameraConfig camera;
  camera.intrinsics = view.intrinsics;
  camera.X_WC = CameraConfig::LookAt(view.position, view.target, Eigen::Vector3d::UnitZ());
  return camera;
}

// From an oblique view the jaws' image points are put on the horizontal plane through the surface
// seen: a closing line drawn in the image between the images of two points on a horizontal plane
// gives those points' yaw and distance (a fronto-parallel plane would not).
TEST(PixelGraspCommandTest, ObliqueViewGivesTheYawAndOpeningOnTheHorizontalPlane) {
  const CameraConfig camera = Oblique();
  const Eigen::Vector3d a(0.49, -0.03, 0.06), b(0.53, 0.02, 0.06);  // the jaws, 6.4 cm apart
  auto px = [&](const Eigen::Vector3d& p) { return Project(camera.intrinsics, camera.X_WC.inverse() * p); };
  const Eigen::Vector2d pa = px(a), pb = px(b);
  PixelGrasp g = At(0.5 * (pa + pb), std::atan2(-(pb.y() - pa.y()), pb.x() - pa.x()), (pb - pa).norm());
  const Eigen::Vector3d centre = BackProjectToWorld(camera, g.u, g.v, 1.0) - camera.X_WC.translation();
  const Eigen::Vector3d seen = camera.X_WC.translation() +
                               ((0.06 - camera.X_WC.translation().z()) / centre.z()) * centre;  // on the plane
  const double depth = (camera.X_WC.inverse() * seen).z();
  PixelGraspConfig config;
  config.descend_m = 0.0;
  const GraspCommand c = ImageGraspToCommand(camera, g, depth, config, 0.085);
  EXPECT_NEAR(std::remainder(c.yaw - std::atan2(b.y() - a.y(), b.x() - a.x()), M_PI), 0.0, 1e-6);
  EXPECT_NEAR(c.width_m, (b - a).norm(), 1e-6);
  EXPECT_NEAR(c.p_WT.z(), 0.06, 1e-6);
}

// The carton seen from the cornell_kinect preset: the centre of its silhouette lies on its front
// face, whose points are 3 cm nearer the camera than its middle. grasp_centre `pixel` puts the TCP
// there (the fingers close in front of the carton); `view_middle` moves it to the middle.
TEST(PixelGraspCommandTest, ViewMiddleCentresAnObliquelySeenObject) {
  World world;
  PlaceObject(&world, Catalogue::Default().Spec(*Catalogue::Default().Find("carton")), 0.5, 0.0, 0.0);
  const CameraConfig camera = Oblique();
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);
  double su = 0, sv = 0;
  int n = 0;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (frame.id_at(u, v) > 1 && BackProjectToWorld(camera, u, v, frame.depth_at(u, v)).z() > 0.005) {
        su += u;
        sv += v;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 100);
  const PixelGrasp g = At({su / n, sv / n}, 0.0, 60);  // closing across the image: along Y of W
  PixelGraspConfig config;
  config.finger_check = false;
  config.grasp_centre = "pixel";
  const GripperPlanning gripper;
  const PixelGraspPlan pixel = PlanPixelGrasp(camera, frame, g, config, gripper);
  config.grasp_centre = "view_middle";
  const PixelGraspPlan middle = PlanPixelGrasp(camera, frame, g, config, gripper);
  ASSERT_TRUE(pixel.planned && middle.planned);
  EXPECT_GT(pixel.candidate.p_WT.x() - 0.5, 0.02);  // toward the camera, on the front face
  EXPECT_NEAR(middle.candidate.p_WT.x(), 0.5, 0.01);
  EXPECT_NEAR(middle.candidate.p_WT.y(), pixel.candidate.p_WT.y(), 1e-9);  // across the view: unmoved
  // Looking straight down, nothing moves.
  RenderedScene top = Render("carton");
  const PixelGrasp on_top = GraspAt(top, 0.5, 0.0, 0.08);
  const PixelGraspPlan a = PlanPixelGrasp(top.camera, top.frame, on_top, config, gripper);
  config.grasp_centre = "pixel";
  const PixelGraspPlan b = PlanPixelGrasp(top.camera, top.frame, on_top, config, gripper);
  EXPECT_TRUE(a.candidate.p_WT.isApprox(b.candidate.p_WT, 1e-12));
}


// The ring (8 cm across, 2 cm high) leaves the fully open fingers 2.5 mm on either side when the
// grasp is centred on it. 8 mm off along the closing line, `pixel` puts the far finger on the
// ring; `closing_middle` moves the centre to the middle of what lies on the closing line and
// the fingers clear it. Across the closing line nothing moves.
TEST(PixelGraspCommandTest, ClosingMiddleCentresTheJawsOnTheRing) {
  const RenderedScene ring = Render("ring");
  const GripperPlanning gripper;
  PixelGraspConfig config;
  config.grasp_centre = "pixel";
  const PixelGrasp off = GraspAt(ring, 0.5, 0.008, 0.0);
  const PixelGraspPlan pixel = PlanPixelGrasp(ring.camera, ring.frame, off, config, gripper);
  EXPECT_FALSE(pixel.command.has_value());
  EXPECT_THAT(pixel.problem, ::testing::HasSubstr("finger would come down on a surface"));
  config.grasp_centre = "closing_middle";
  const PixelGraspPlan middle = PlanPixelGrasp(ring.camera, ring.frame, off, config, gripper);
  ASSERT_TRUE(middle.command.has_value()) << middle.problem;
  EXPECT_NEAR(middle.command->p_WT.y(), 0.0, 0.0015);
  EXPECT_NEAR(middle.command->p_WT.x(), pixel.candidate.p_WT.x(), 1e-9);

  // Under the trials' sensor noise (about 2 mm) the returns of the 5 mm plate that stand more than
  // 8 mm up lie all over the plate: the centre still moves to its middle. 10 cm from anything,
  // the table's few such returns move nothing.
  const RenderedScene plate = NoisyPlate();
  const PixelGraspPlan on_plate = PlanPixelGrasp(plate.camera, plate.frame, GraspAt(plate, 0.5, 0.01, 0.005), config, gripper);
  ASSERT_TRUE(on_plate.planned);
  EXPECT_NEAR(on_plate.candidate.p_WT.y(), 0.0, 0.003);
  const PixelGrasp bare = GraspAt(plate, 0.5, 0.15, 0.0);
  const PixelGraspPlan a = PlanPixelGrasp(plate.camera, plate.frame, bare, config, gripper);
  config.grasp_centre = "pixel";
  const PixelGraspPlan b = PlanPixelGrasp(plate.camera, plate.frame, bare, config, gripper);
  ASSERT_TRUE(a.planned && b.planned);
  EXPECT_TRUE(a.candidate.p_WT.isApprox(b.candidate.p_WT, 1e-12));
}

// A grasp whose centre is not where objects stand (here 40 cm above the table: the arm's height
// at home, seen by an oblique camera) is rejected, and the next-ranked one tried.
TEST(PixelGraspCommandTest, AGraspOnTheArmIsRejected) {
  const CameraConfig camera;  // 0.70 m above the table
  RgbdFrame frame;
  frame.width = 640;
  frame.height = 480;
  frame.depth.assign(640 * 480, 0.70f);
  for (int v = 200; v < 280; ++v) {
    for (int u = 100; u < 180; ++u) frame.depth[v * 640 + u] = 0.30f;  // something 0.40 m up
  }
  for (int v = 230; v < 250; ++v) {
    for (int u = 390; u < 410; ++u) frame.depth[v * 640 + u] = 0.65f;  // a 2 cm block, 5 cm tall
  }
  const GripperPlanning gripper;
  const PixelGraspPlan high = PlanPixelGrasp(camera, frame, At({140, 240}, 0.0, 30), PixelGraspConfig{}, gripper);
  EXPECT_FALSE(high.command.has_value());
  EXPECT_THAT(high.problem, ::testing::HasSubstr("not where objects stand"));
  const PixelGraspPlan ranked =
      ChooseRankedGrasp(camera, frame, {At({140, 240}, 0.0, 30), At({400, 240}, 0.0, 40)}, PixelGraspConfig{}, gripper);
  EXPECT_EQ(ranked.rank, 1) << ranked.problem;
  EXPECT_TRUE(ranked.command.has_value());
}

}  // namespace
}  // namespace nasgrasp
