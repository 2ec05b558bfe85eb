// Soft bodies in the World: a Neo-Hookean sponge settling unstrained, stable without damping
// (it blew up within one step while its tetrahedra were built inside out), and being rendered.

#include <gtest/gtest.h>

#include "sim/physics/world.h"

namespace nasgrasp {
namespace {

struct Sponge {
  WorldConfig config;
  SoftObjectSpec spec;  // 5 x 8 x 4 cm, 3 x 5 x 2 cells, Neo-Hookean E = 30 kPa
  Sponge() { config.substeps = 16; }
  /// Adds the sponge standing on the table at (0.5, 0).
  BodyId AddTo(World* world) const {
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    X_WO.translation() = Eigen::Vector3d(0.5, 0.0, spec.margin_m);
    return world->AddSoftObject("sponge", spec, X_WO);
  }
};

TEST(WorldSoftTest, SpongeSettlesOnTheTableUnstrained) {
  Sponge s;
  World world(s.config);
  const BodyId id = s.AddTo(&world);
  bool inverted = true;
  EXPECT_LT(world.SoftBodyMaxStrain(id, &inverted), 1e-4);  // the grid is built at rest
  EXPECT_FALSE(inverted);
  for (int k = 0; k < 240; ++k) ASSERT_FALSE(world.Step().has_value()) << "step " << k;
  Eigen::Vector3d lo, hi;
  world.SoftBodyBounds(id, &lo, &hi);
  EXPECT_GT(lo.z(), -0.002);  // does not sink into the table
  EXPECT_NEAR(hi.z() - lo.z(), 0.04, 0.004);
  EXPECT_LT(world.SoftBodyMaxStrain(id, &inverted), 0.05);
  EXPECT_FALSE(inverted);
  TriangleMesh surface;
  world.SoftBodySurface(id, &surface);
  EXPECT_GT(surface.triangle_count(), 50u);  // boundary faces for rendering and face contacts
  EXPECT_TRUE(world.FindBody(id)->soft);
}

TEST(WorldSoftTest, UndampedSpongeStaysPut) {
  Sponge s;
  s.spec.elastic_damping = 0.0;
  World world(s.config);
  const BodyId id = s.AddTo(&world);
  for (int k = 0; k < 48; ++k) ASSERT_FALSE(world.Step().has_value()) << "step " << k;
  Eigen::Vector3d lo, hi;
  world.SoftBodyBounds(id, &lo, &hi);
  EXPECT_NEAR(hi.x() - lo.x(), 0.05, 0.002);
  EXPECT_NEAR(hi.z() - lo.z(), 0.04, 0.002);
}

TEST(WorldSoftTest, BadSoftSpecNamesTheField) {
  World world;
  SoftObjectSpec spec;
  spec.poisson_ratio = 0.5;
  spec.mass_kg = -1;
  try {
    world.AddSoftObject("bad", spec, Eigen::Isometry3d::Identity());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("soft.poisson_ratio"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("soft.mass_kg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nasgrasp

#include "sim/render/renderer.h"

namespace nasgrasp {
namespace {

TEST(WorldSoftTest, SoftSurfaceIsRenderedWhereTheNodesAre) {
  Sponge s;
  World world(s.config);
  const BodyId id = s.AddTo(&world);
  for (int k = 0; k < 24; ++k) ASSERT_FALSE(world.Step().has_value());
  Eigen::Vector3d lo, hi;
  world.SoftBodyBounds(id, &lo, &hi);
  const CameraConfig camera;  // 0.70 m above (0.5, 0), looking down
  Renderer renderer(camera.intrinsics);
  const RgbdFrame frame = renderer.Render(world, camera.X_WC);
  EXPECT_EQ(frame.id_at(320, 240), id.value);
  EXPECT_NEAR(frame.depth_at(320, 240), 0.70 - hi.z(), 0.002);  // the top face of the nodes
  int pixels = 0;
  for (auto m : frame.mask) pixels += m == id.value;
  // 5 x 8 cm at 0.66 m with fx = 615: about 47 x 75 px.
  EXPECT_NEAR(pixels, 47 * 75, 600);
}

}  // namespace
}  // namespace nasgrasp

namespace nasgrasp {
namespace {

// A parked sponge stays exactly where it stopped, feels no gravity, and once back it settles on
// the table as before; a moving one is not parked.
TEST(WorldSoftTest, ParkedSpongeStopsAndComesBack) {
  Sponge s;
  World world(s.config);
  const BodyId id = s.AddTo(&world);
  world.TranslateSoftBody(id, Eigen::Vector3d(0, 0, 0.03));  // falling: not at rest
  for (int k = 0; k < 6; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_FALSE(world.ParkSoftBody(id, 0.002));
  EXPECT_FALSE(world.SoftBodyParked(id));
  EXPECT_TRUE(world.ParkSoftBody(id, 1e9));  // any speed counts as rest
  EXPECT_TRUE(world.SoftBodyParked(id));
  const Eigen::Vector3d c = world.SoftBodyCentroid(id);
  for (int k = 0; k < 48; ++k) ASSERT_FALSE(world.Step().has_value());
  EXPECT_EQ(world.SoftBodyCentroid(id), c);  // bit for bit: nothing moved it
  world.UnparkSoftBody(id);
  EXPECT_FALSE(world.SoftBodyParked(id));
  for (int k = 0; k < 240; ++k) ASSERT_FALSE(world.Step().has_value()) << "step " << k;
  Eigen::Vector3d lo, hi;
  world.SoftBodyBounds(id, &lo, &hi);
  EXPECT_LT(world.SoftBodyCentroid(id).z(), c.z() - 0.02);  // gravity and the table came back
  EXPECT_GT(lo.z(), -0.002);
  EXPECT_NEAR(hi.z() - lo.z(), 0.04, 0.004);
  world.UnparkSoftBody(id);  // not parked: nothing happens
  EXPECT_THROW(world.ParkSoftBody(BodyId{99}, 1.0), std::out_of_range);
}

}  // namespace
}  // namespace nasgrasp
