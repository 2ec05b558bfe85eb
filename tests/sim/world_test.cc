#include "sim/world.h"

#include <gtest/gtest.h>

#include <memory>

#include "sim/primitive_object.h"

namespace nasgrasp {
namespace {

TEST(WorldTest, TableTopIsThePlaneZEqualsZero) {
  World world;
  PrimitiveObjectSpec spec = DefaultPrimitive("box");
  const BodyId id = SpawnPrimitive(&world, spec, 0.5, 0.1, 0.3);
  // Drop it from 5 cm above its rest height.
  Eigen::Isometry3d X = world.RigidBodyPose(id);
  X.translation().z() += 0.05;
  world.SetRigidBodyPose(id, X);
  for (int k = 0; k < 480; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_NEAR(world.RigidBodyPose(id).translation().z(), 0.025, 1e-3);
  EXPECT_NEAR(world.RigidBodyPose(id).translation().x(), 0.5, 1e-3);
  EXPECT_NEAR(world.time_s(), 2.0, 1e-9);
}

TEST(WorldTest, BodiesHaveStableIdsAndNames) {
  World world;
  ASSERT_EQ(world.bodies().size(), 1u);
  EXPECT_EQ(world.bodies()[0].name, "table");
  EXPECT_EQ(world.bodies()[0].id, world.table());
  EXPECT_EQ(world.table().value, 1);
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("sphere"), 0.4, 0.0, 0.0);
  EXPECT_EQ(id.value, 2);
  EXPECT_EQ(world.FindBody(id)->name, "object");
}

TEST(WorldTest, NanStateIsReportedNotPropagated) {
  World world;
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  world.SetRigidBodyPose(id, X);
  const auto problem = world.Step();
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("'object'"), std::string::npos) << *problem;
}

TEST(WorldTest, ContactForceOfARestingBoxEqualsItsWeight) {
  World world;
  PrimitiveObjectSpec spec = DefaultPrimitive("box");
  spec.mass_kg = 0.5;
  const BodyId id = SpawnPrimitive(&world, spec, 0.5, 0.0, 0.0);
  for (int k = 0; k < 240; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_NEAR(world.NormalForceBetween(id, world.table()),
              0.5 * 9.81, 0.05);
  EXPECT_TRUE(world.Touching(id, world.table()));
}

// A 16-sided prism 6 cm across and 4 cm tall, as a mesh (so it collides as a hull).
std::vector<ShapeDesc> PrismHull() {
  PrimitiveObjectSpec cylinder = DefaultPrimitive("cylinder");
  cylinder.size_m = Eigen::Vector3d(0.06, 0.06, 0.04);
  ShapeDesc shape;
  shape.kind = ShapeDesc::Kind::kMesh;
  shape.mesh = std::make_shared<TriangleMesh>(PrimitiveSurfaceMesh(cylinder, 16));
  return {shape};
}

// Objects on objects (piles) collide by GJK/EPA unless object_pairs_separating_axis_test: either
// way a hull dropped onto another comes to rest on its top face.
TEST(WorldTest, AHullRestsOnAHullWithAndWithoutTheSeparatingAxisTest) {
  for (const bool test : {false, true}) {
    WorldConfig config;
    config.object_pairs_separating_axis_test = test;
    World world(config);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.5, 0.0, 0.02);
    world.AddRigidBody("lower", PrismHull(), 0.2, X, ContactMaterial{});
    X.translation() = Eigen::Vector3d(0.5, 0.0, 0.07);  // 1 cm above the lower one's top
    const BodyId upper = world.AddRigidBody("upper", PrismHull(), 0.2, X, ContactMaterial{});
    for (int k = 0; k < 240; ++k) ASSERT_FALSE(world.Step().has_value());
    const Eigen::Vector3d p = world.RigidBodyPose(upper).translation();
    EXPECT_NEAR(p.z(), 0.06, 0.5e-3) << "separating-axis test " << test;
    EXPECT_NEAR(p.x(), 0.5, 1e-3) << "separating-axis test " << test;
  }
}

TEST(WorldTest, RejectsBadTimeStep) {
  WorldConfig config;
  config.time_step_s = 0.1;
  EXPECT_THROW(World{config}, std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
