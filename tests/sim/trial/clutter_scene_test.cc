// Clutter scenes (sim/trial/clutter_scene.h): one grasp among several objects judged by what it
// lifted (one object: success; two: double_lift), what leaves the workspace removed, and the
// pile and packed scenarios drawn the same from the same seed, packed objects touching nothing.

#include <gtest/gtest.h>

#include "sim/physics/primitive_object.h"
#include "sim/trial/clutter_scene.h"

namespace nasgrasp {
namespace {

// A cube of side `size_m` as a rigid mesh object (what clutter scenes hold).
ObjectSpec Cube(double size_m) {
  PrimitiveObjectSpec primitive = DefaultPrimitive("box");
  primitive.size_m = Eigen::Vector3d::Constant(size_m);
  TriangleMesh mesh = PrimitiveSurfaceMesh(primitive, 4);
  for (auto& v : mesh.vertices) v.z() += static_cast<float>(0.5 * size_m);
  ObjectSpec spec;
  spec.name = "cube";
  spec.rigid.emplace();
  spec.rigid->parts = {std::make_shared<const TriangleMesh>(std::move(mesh))};
  spec.rigid->mass_kg = primitive.mass_kg;
  spec.rigid->material.friction = primitive.friction;
  return spec;
}

// Object `item` of `specs` standing on the table at (x, y), as a ClutterObject.
ClutterObject Standing(const std::vector<ObjectSpec>& specs, int item, double x, double y) {
  World scratch;
  const PlacedObject placed = PlaceObject(&scratch, specs[item], x, y, 0.0);
  return {item, scratch.RigidBodyPose(placed.body_ids.front())};
}

GraspCommand TopDown(double x, double y, double z) {
  GraspCommand command;
  command.p_WT = Eigen::Vector3d(x, y, z);
  command.yaw = 0.0;  // the pads close along X of W
  return command;
}

TEST(ClutterSceneTest, GraspLiftingOneObjectSucceedsAndRemovesOnlyIt) {
  const ClutterSceneConfig config;
  const TrialConfig trial;
  const std::vector<ObjectSpec> specs{Cube(0.05)};
  ClutterScene scene = BuildClutterScene(trial, specs, {Standing(specs, 0, 0.5, 0.0), Standing(specs, 0, 0.5, 0.1)}, 0.5);
  ASSERT_FALSE(scene.problem) << *scene.problem;
  const ClutterAttemptResult r = GraspInClutter(config, trial, specs, &scene, TopDown(0.5, 0.0, 0.025));
  EXPECT_TRUE(r.trial.grasp.success) << r.trial.grasp.detail;
  ASSERT_EQ(r.lifted, std::vector<int>{0});
  EXPECT_EQ(r.grasped, 0);
  ASSERT_EQ(r.left.size(), 1u);
  EXPECT_NEAR(r.left[0].X_WB.translation().y(), 0.1, 0.005);  // the other cube stays where it was
  EXPECT_EQ(r.pushed_out, 0);
}

TEST(ClutterSceneTest, GraspLiftingTwoObjectsIsADoubleLift) {
  const ClutterSceneConfig config;
  const TrialConfig trial;
  const std::vector<ObjectSpec> specs{Cube(0.03)};
  // Two 3 cm cubes side by side along X: the pads close across both (6 cm of the 8.5 cm stroke).
  ClutterScene scene =
      BuildClutterScene(trial, specs, {Standing(specs, 0, 0.4849, 0.0), Standing(specs, 0, 0.5151, 0.0)}, 0.5);
  ASSERT_FALSE(scene.problem) << *scene.problem;
  const ClutterAttemptResult r = GraspInClutter(config, trial, specs, &scene, TopDown(0.5, 0.0, 0.025));
  EXPECT_FALSE(r.trial.grasp.success);
  EXPECT_EQ(r.trial.grasp.reason, FailureReason::kDoubleLift) << ReasonName(r.trial.grasp.reason) << ": "
                                                              << r.trial.grasp.detail;
  EXPECT_EQ(r.lifted.size(), 2u);
  EXPECT_TRUE(r.left.empty());  // both left the table in the gripper
}

TEST(ClutterSceneTest, ObjectsOutsideTheWorkspaceAreRemoved) {
  ClutterSceneConfig config;  // a 0.30 m square around (0.5, 0)
  const TrialConfig trial;
  const std::vector<ObjectSpec> specs{Cube(0.05)};
  EXPECT_TRUE(InWorkspace(config, Eigen::Vector3d(0.64, -0.14, 0.0)));
  EXPECT_FALSE(InWorkspace(config, Eigen::Vector3d(0.5, 0.16, 0.0)));
  std::optional<std::string> problem;
  const auto kept =
      SettleAndKeep(config, trial, specs, {Standing(specs, 0, 0.5, 0.0), Standing(specs, 0, 0.5, 0.2)}, 0.2, &problem);
  ASSERT_FALSE(problem);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR(kept[0].X_WB.translation().y(), 0.0, 0.005);
  // An attempt counts what is outside once it settles as pushed out, and keeps it off the table.
  ClutterScene scene = BuildClutterScene(trial, specs, {Standing(specs, 0, 0.5, 0.0), Standing(specs, 0, 0.5, 0.2)}, 0.2);
  const ClutterAttemptResult r = GraspInClutter(config, trial, specs, &scene, TopDown(0.5, 0.0, 0.025));
  EXPECT_TRUE(r.trial.grasp.success) << r.trial.grasp.detail;
  EXPECT_TRUE(r.left.empty());
  EXPECT_EQ(r.pushed_out, 1);
}

TEST(ClutterSceneTest, ScenariosAreDrawnFromTheSeedAndStayInTheWorkspace) {
  ClutterSceneConfig config;
  const TrialConfig trial;
  const ClutterDraw draw = DrawClutterObjects(config, 2, 7);
  ASSERT_EQ(draw.members.size(), 5u);
  for (std::size_t k = 0; k < draw.members.size(); ++k) {
    EXPECT_TRUE(draw.members[k] == 0 || draw.members[k] == 1);
    EXPECT_GE(draw.scales[k], 0.9);
    EXPECT_LE(draw.scales[k], 1.1);
  }
  EXPECT_EQ(DrawClutterObjects(config, 2, 7).scales, draw.scales);
  const std::vector<ObjectSpec> specs{Cube(0.05), Cube(0.04), Cube(0.06), Cube(0.05), Cube(0.03)};
  for (const std::string kind : {"pile", "packed"}) {
    config.kind = kind;
    std::optional<std::string> problem;
    const auto a = SetUpClutter(config, trial, specs, 11, &problem);
    ASSERT_FALSE(problem) << kind << ": " << *problem;
    const auto b = SetUpClutter(config, trial, specs, 11, &problem);
    const auto c = SetUpClutter(config, trial, specs, 12, &problem);
    ASSERT_GE(a.size(), 3u) << kind;
    ASSERT_EQ(a.size(), b.size()) << kind;
    bool all_same = true;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i].X_WB.isApprox(b[i].X_WB, 0.0)) << kind << " object " << i;
      EXPECT_TRUE(InWorkspace(config, a[i].X_WB.translation())) << kind;
      all_same = all_same && i < c.size() && a[i].X_WB.isApprox(c[i].X_WB, 1e-6);
    }
    EXPECT_FALSE(all_same) << kind << ": another seed gave the same scene";
    if (kind != "packed") continue;
    // Packed: every object upright (its body axes as high as when stood on the table) and
    // touching no other.
    ClutterScene scene = BuildClutterScene(trial, specs, a, 0.2);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Eigen::Matrix3d R_up = Standing(specs, a[i].item, 0.5, 0.0).X_WB.linear();
      EXPECT_TRUE(a[i].X_WB.linear().row(2).isApprox(R_up.row(2), 1e-3)) << "packed object " << i << " is not upright";
      for (std::size_t j = i + 1; j < a.size(); ++j) {
        EXPECT_FALSE(scene.world->Touching(scene.placed[i].body_ids[0], scene.placed[j].body_ids[0])) << i << ", " << j;
      }
    }
  }
}

TEST(ClutterSceneTest, SoftObjectsAndUnknownScenariosAreRefused) {
  ClutterSceneConfig config;
  std::optional<std::string> problem;
  ObjectSpec soft;
  soft.name = "sponge";
  soft.soft.emplace();
  EXPECT_THROW(SetUpClutter(config, TrialConfig{}, {soft}, 1, &problem), std::invalid_argument);
  config.kind = "heap";
  EXPECT_THROW(SetUpClutter(config, TrialConfig{}, {Cube(0.05)}, 1, &problem), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
