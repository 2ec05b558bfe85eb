#include "sim/physics/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/physics/primitive_object.h"
#include "sim/robot/urdf_parser.h"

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

// Where the prism comes to rest after a 1 cm drop tilted 20 degrees about X, at (x, 0).
Eigen::Vector3d PrismDrop(bool table_contact_known_normal, double x) {
  WorldConfig config;
  config.table_contact_known_normal = table_contact_known_normal;
  World world(config);
  Eigen::Isometry3d X(Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()));
  X.translation() = Eigen::Vector3d(x, 0.0, 0.04);
  const BodyId id = world.AddRigidBody("prism", PrismHull(), 0.2, X, ContactMaterial{});
  for (int k = 0; k < 360; ++k) EXPECT_FALSE(world.Step().has_value());
  return world.RigidBodyPose(id).translation();
}

// A hull over the table's top face takes the face's normal instead of Bullet's separating-axis
// search (WorldConfig::table_contact_known_normal): it rocks down onto its face and rests where
// the search puts it, on the table's surface. Over the table's edge (x = 1.09, the top ends at
// 1.1) it takes the search, and rests too.
TEST(WorldTest, AHullOnTheTableRestsAsWithTheSeparatingAxisSearch) {
  for (const double x : {0.5, 1.09}) {
    const Eigen::Vector3d known = PrismDrop(true, x);
    const Eigen::Vector3d searched = PrismDrop(false, x);
    EXPECT_NEAR(known.z(), 0.02, 0.3e-3) << "at x = " << x;
    EXPECT_NEAR(searched.z(), 0.02, 0.3e-3) << "at x = " << x;
    EXPECT_LT((known - searched).norm(), 1e-4) << "at x = " << x;
  }
}

// A robot with one link: a 60 x 60 x 2 cm plate whose top is 10 cm above the table.
const char* const kPlateRobot = R"(<robot name="plate"><link name="plate">
  <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  <collision><origin xyz="0 0 0.09"/><geometry><box size="0.6 0.6 0.02"/></geometry></collision>
</link></robot>)";

// How far a 6 cm sphere released rolling without slip at 0.2 m/s along X goes in 1.5 s on the
// plate, and its speed then.
std::pair<double, double> RollOnThePlate(bool robot_rolling_friction) {
  WorldConfig config;
  config.robot_rolling_friction = robot_rolling_friction;
  World world(config);
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  ContactMaterial plate;
  plate.friction = 0.8;
  world.AddMultiBody(ParseUrdfString(kPlateRobot, "plate.urdf", "/tmp"), X_WR, true, plate);
  const PrimitiveObjectSpec sphere = DefaultPrimitive("sphere");
  const double r = 0.5 * sphere.size_m.x();
  const BodyId id = SpawnPrimitive(&world, sphere, 0.3, 0.0, 0.0);
  Eigen::Isometry3d X = world.RigidBodyPose(id);
  X.translation().z() = 0.1 + r;
  world.SetRigidBodyPose(id, X);
  world.SetRigidBodyVelocity(id, Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d(0, 0.2 / r, 0));
  for (int k = 0; k < 360; ++k) EXPECT_FALSE(world.Step().has_value());
  return {world.RigidBodyPose(id).translation().x() - 0.3, world.RigidBodyLinearVelocity(id).x()};
}

// Rolling resistance acts against the table, not against the robot's links (the pads): the
// sphere rolls on across a robot's plate unless WorldConfig::robot_rolling_friction is set.
// With it, b = 0.5 mm x 0.8 decelerates it by (b g / r) / 1.4 = 0.093 m/s^2 (docs/physics.md).
TEST(WorldTest, RollingResistanceActsOnTheTableNotOnTheRobot) {
  const auto [free_distance, free_speed] = RollOnThePlate(false);
  EXPECT_NEAR(free_speed, 0.2, 0.005);
  EXPECT_NEAR(free_distance, 0.3, 0.01);
  const auto [resisted_distance, resisted_speed] = RollOnThePlate(true);
  EXPECT_NEAR(resisted_speed, 0.2 - 1.5 * 0.093, 0.02);
  EXPECT_LT(resisted_distance, free_distance - 0.05);
}

// A body put to sleep is not simulated (not even its contact with the table) until a moving body
// reaches it; a pose set by hand wakes it too.
TEST(WorldTest, ASleepingBodyStaysPutUntilAMovingBodyReachesIt) {
  World world;
  const BodyId box = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  for (int k = 0; k < 120; ++k) ASSERT_FALSE(world.Step().has_value());
  world.PutToSleep(box);
  const Eigen::Vector3d p_rest = world.RigidBodyPose(box).translation();
  const PrimitiveObjectSpec sphere = DefaultPrimitive("sphere");
  const BodyId ball = SpawnPrimitive(&world, sphere, 0.3, 0.0, 0.0);
  world.SetRigidBodyVelocity(ball, Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0, 0.3 / (0.5 * sphere.size_m.x()), 0));
  // 20 steps: the ball's padded bounds (5 cm each) are still 2 cm short of the box's.
  for (int k = 0; k < 20; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_GT(world.RigidBodyPose(ball).translation().x(), 0.32);
  EXPECT_TRUE(world.Asleep(box));
  EXPECT_EQ(world.RigidBodyPose(box).translation(), p_rest);  // bit for bit: not integrated
  for (int k = 0; k < 280; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_FALSE(world.Asleep(box));
  EXPECT_TRUE(world.Touching(box, ball));
  EXPECT_GT(world.RigidBodyPose(box).translation().x(), p_rest.x() + 1e-4) << "the ball did not push the box";

  world.PutToSleep(box);
  Eigen::Isometry3d X = world.RigidBodyPose(box);
  X.translation().y() += 0.2;
  X.translation().z() += 0.05;
  world.SetRigidBodyPose(box, X);
  for (int k = 0; k < 240; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_NEAR(world.RigidBodyPose(box).translation().z(), 0.025, 1e-3) << "a box lifted by hand did not fall";
}

TEST(WorldTest, RejectsBadTimeStep) {
  WorldConfig config;
  config.time_step_s = 0.1;
  EXPECT_THROW(World{config}, std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
