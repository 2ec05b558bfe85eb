#include "sim/world.h"

#include <gtest/gtest.h>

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

TEST(WorldTest, RejectsBadTimeStep) {
  WorldConfig config;
  config.time_step_s = 0.1;
  EXPECT_THROW(World{config}, std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
