#include "sim/physics/rigid_object.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/text_format.h"
#include "sim/physics/mass_properties.h"
#include "sim/physics/round_fit.h"

namespace nasgrasp {
namespace {

std::vector<TriangleMesh> Copies(const RigidObjectSpec& spec) {
  std::vector<TriangleMesh> parts;
  for (const auto& part : spec.parts) parts.push_back(*part);
  return parts;
}

}  // namespace

RigidObjectSpec LoadRigidObject(const std::string& path, double scale, double mass_kg, double stroke_m) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::runtime_error(path + ": --scale must be a positive number, got " + std::to_string(scale));
  }
  RigidObjectSpec spec;
  spec.source = path;
  spec.mass_kg = mass_kg;
  const auto s = static_cast<float>(scale);
  for (TriangleMesh& part : LoadTriangleMeshParts(path, Eigen::Vector3f::Constant(s))) {
    spec.parts.push_back(std::make_shared<TriangleMesh>(std::move(part)));
  }
  ValidateRigidObject(spec, stroke_m);
  return spec;
}

namespace {

double NarrowestWidth(const std::vector<std::shared_ptr<const TriangleMesh>>& parts) {
  double narrowest = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 180; ++step) {
    const double a = M_PI * step / 180.0;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& part : parts) {
      for (const auto& v : part->vertices) {
        const double p = d.x() * v.x() + d.y() * v.y();
        lo = std::min(lo, p);
        hi = std::max(hi, p);
      }
    }
    narrowest = std::min(narrowest, hi - lo);
  }
  return narrowest;
}

}  // namespace

double NarrowestHorizontalWidth(const RigidObjectSpec& spec) { return NarrowestWidth(spec.parts); }

double NarrowestPartWidth(const RigidObjectSpec& spec) {
  double narrowest = std::numeric_limits<double>::infinity();
  for (const auto& part : spec.parts) narrowest = std::min(narrowest, NarrowestWidth({part}));
  return narrowest;
}

void ValidateRigidObject(const RigidObjectSpec& spec, double max_opening_m) {
  std::size_t triangles = 0;
  for (const auto& part : spec.parts) triangles += part->triangle_count();
  if (triangles == 0) throw std::runtime_error(spec.source + ": mesh is empty (no triangles)");
  for (const auto& part : spec.parts) {
    for (const auto& v : part->vertices) {
      if (!v.allFinite()) throw std::runtime_error(spec.source + ": mesh has a non-finite vertex");
    }
  }
  if (!(spec.mass_kg > 0.0)) {
    throw std::runtime_error(spec.source + ": mass must be positive (kg), got " +
                             std::to_string(spec.mass_kg));
  }
  const MassProperties props = ComputeMassProperties(Copies(spec));
  if (props.volume_m3 < 1e-9) {
    throw std::runtime_error(spec.source +
                             ": mesh is degenerate (zero volume: flat, open or inside-out faces)");
  }
  const double width = NarrowestPartWidth(spec);
  if (width > max_opening_m) {
    throw std::runtime_error(spec.source +
                             ": too large for the gripper: its narrowest horizontal width is " +
                             Millimetres(width) + ", the gripper opens " +
                             Millimetres(max_opening_m));
  }
}

PlacedRigidObject SpawnRigidObject(World* world, const RigidObjectSpec& spec, double x, double y,
                                   double yaw) {
  const MassProperties props = ComputeMassProperties(Copies(spec));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(props.inertia_per_kg);
  Eigen::Matrix3d R_OB = eigen.eigenvectors();
  if (R_OB.determinant() < 0) R_OB.col(2) *= -1.0;
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  X_OB.linear() = R_OB;
  X_OB.translation() = props.com;
  const Eigen::Isometry3d X_BO = X_OB.inverse();
  const Eigen::Vector3d inertia = (spec.mass_kg * eigen.eigenvalues()).cwiseMax(1e-9);

  double min_z = std::numeric_limits<double>::infinity();
  std::vector<ShapeDesc> shapes;
  for (const auto& part : spec.parts) {
    for (const auto& v : part->vertices) min_z = std::min<double>(min_z, v.z());
    ShapeDesc shape;
    shape.kind = ShapeDesc::Kind::kMesh;
    shape.mesh = part;
    shape.mesh_path = spec.source;
    shape.X_LS = X_BO;
    if (spec.fit_round_parts) {
      if (auto round = FitRoundPrimitive(*part)) {
        shape = *round;
        shape.X_LS = X_BO * round->X_LS;
      }
    }
    shape.rgba = spec.rgba;
    shapes.push_back(shape);
  }
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(x, y, -min_z + 0.0005);  // rests on the table
  X_WO.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  PlacedRigidObject placed;
  placed.body_id =
      world->AddRigidBody(spec.name, shapes, spec.mass_kg, X_WO * X_OB, spec.material, &inertia);
  placed.X_BO = X_BO;
  return placed;
}

}  // namespace nasgrasp
