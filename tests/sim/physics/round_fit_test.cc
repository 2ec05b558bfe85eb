// Round mesh parts collide as exact primitives (sim/physics/round_fit.h); the primitives' mesh twins; an
// STL written and read back; a user's sphere mesh that comes to rest on the table.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "sim/physics/primitive_object.h"
#include "sim/physics/rigid_object.h"
#include "sim/physics/round_fit.h"
#include "sim/trial/settle_check.h"

namespace nasgrasp {
namespace {

TEST(RoundFitTest, AFacetedSphereIsASphereOfItsRadius) {
  const TriangleMesh mesh = PrimitiveSurfaceMesh(DefaultPrimitive("sphere"), 48);
  const auto fit = FitRoundPrimitive(mesh);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->kind, ShapeDesc::Kind::kSphere);
  EXPECT_NEAR(fit->radius, 0.03, 1e-6);
  EXPECT_LT(fit->X_LS.translation().norm(), 1e-6);
}

TEST(RoundFitTest, AFacetedCylinderIsACylinderAlongItsAxis) {
  TriangleMesh mesh = PrimitiveSurfaceMesh(DefaultPrimitive("cylinder"), 32);
  auto fit = FitRoundPrimitive(mesh);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->kind, ShapeDesc::Kind::kCylinder);
  EXPECT_NEAR(fit->radius, 0.03, 1e-6);
  EXPECT_NEAR(fit->length, 0.10, 1e-6);
  // Lying along X: the primitive's Z axis is turned onto X.
  const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitY()).toRotationMatrix();
  for (auto& v : mesh.vertices) v = R * v + Eigen::Vector3f(0.1f, 0.0f, 0.2f);
  fit = FitRoundPrimitive(mesh);
  ASSERT_TRUE(fit.has_value());
  EXPECT_TRUE((fit->X_LS.linear() * Eigen::Vector3d::UnitZ()).cwiseAbs().isApprox(Eigen::Vector3d::UnitX(), 1e-6));
  EXPECT_TRUE(fit->X_LS.translation().isApprox(Eigen::Vector3d(0.1, 0.0, 0.2), 1e-6));
}

TEST(RoundFitTest, BoxesConesAndSquarePrismsStayHulls) {
  PrimitiveObjectSpec box = DefaultPrimitive("box");
  EXPECT_FALSE(FitRoundPrimitive(PrimitiveSurfaceMesh(box)).has_value());
  // A cylinder with its top ring shrunk to half the radius: a cone frustum, not a cylinder.
  TriangleMesh cone = PrimitiveSurfaceMesh(DefaultPrimitive("cylinder"), 32);
  for (auto& v : cone.vertices) {
    if (v.z() > 0) v.head<2>() *= 0.5f;
  }
  EXPECT_FALSE(FitRoundPrimitive(cone).has_value());
  // A 4-sided "cylinder" (a square prism) has the volume of a box, not of a cylinder.
  EXPECT_FALSE(FitRoundPrimitive(PrimitiveSurfaceMesh(DefaultPrimitive("cylinder"), 4)).has_value());
}

TEST(RoundFitTest, AUserSphereMeshWrittenAsStlComesToRest) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_round_fit_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "sphere.stl").string();
  const TriangleMesh sphere = PrimitiveSurfaceMesh(DefaultPrimitive("sphere"), 40);
  WriteStl(path, sphere);
  const TriangleMesh back = LoadTriangleMesh(path);
  EXPECT_EQ(back.triangle_count(), sphere.triangle_count());
  EXPECT_NEAR(back.Max().x(), sphere.Max().x(), 1e-6);

  ObjectSpec spec;
  spec.name = "user sphere";
  spec.category = "user";
  spec.rigid = LoadRigidObject(path, 1.0, 0.1, GripperConfig{}.stroke_m);
  const SettleReport report = CheckSettling(spec, 0.02, 2.0);
  EXPECT_TRUE(report.settled) << report.problem;
  EXPECT_LT(report.settle_time_s, 1.5);
  EXPECT_LT(std::abs(report.sink_m), 3e-4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
