#include "sim/physics/round_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/physics/mass_properties.h"

namespace nasgrasp {
namespace {

bool Near(double value, double reference, double tolerance) {
  return std::abs(value - reference) <= tolerance * std::abs(reference);
}

std::optional<ShapeDesc> FitSphere(const TriangleMesh& part, const Eigen::Vector3d& centre,
                                   double volume, const RoundFitConfig& config) {
  double lo = INFINITY, hi = 0.0;
  for (const auto& v : part.vertices) {
    const double r = (v.cast<double>() - centre).norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  if (!(hi > 0.0) || !Near(lo, hi, config.radial_tolerance)) return std::nullopt;
  if (!Near(volume, 4.0 / 3.0 * M_PI * hi * hi * hi, config.volume_tolerance)) return std::nullopt;
  ShapeDesc shape;
  shape.kind = ShapeDesc::Kind::kSphere;
  shape.radius = hi;
  shape.X_LS.translation() = centre;
  return shape;
}

// A cylinder along `axis` (0, 1, 2): every vertex is on a cap (at either end of the axis) or on
// the side (at the radius), none outside the radius.
std::optional<ShapeDesc> FitCylinder(const TriangleMesh& part, const Eigen::Vector3d& centre, int axis,
                                     double volume, const RoundFitConfig& config) {
  const Eigen::Vector3d half = 0.5 * (part.Max() - part.Min()).cast<double>();
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  if (!Near(half[u], half[w], config.radial_tolerance)) return std::nullopt;
  double radius = 0.0;
  for (const auto& v : part.vertices) {
    const Eigen::Vector3d d = v.cast<double>() - centre;
    radius = std::max(radius, std::hypot(d[u], d[w]));
  }
  const double length = 2.0 * half[axis];
  const double cap_tolerance = config.radial_tolerance * std::max(radius, half[axis]);
  for (const auto& v : part.vertices) {
    const Eigen::Vector3d d = v.cast<double>() - centre;
    const bool on_cap = std::abs(std::abs(d[axis]) - half[axis]) <= cap_tolerance;
    if (!on_cap && !Near(std::hypot(d[u], d[w]), radius, config.radial_tolerance)) return std::nullopt;
  }
  if (!Near(volume, M_PI * radius * radius * length, config.volume_tolerance)) return std::nullopt;
  ShapeDesc shape;
  shape.kind = ShapeDesc::Kind::kCylinder;
  shape.radius = radius;
  shape.length = length;
  shape.X_LS.translation() = centre;
  // ShapeDesc cylinders run along Z of S: turn Z onto the axis.
  if (axis == 0) shape.X_LS.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  if (axis == 1) shape.X_LS.rotate(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
  return shape;
}

}  // namespace

std::optional<ShapeDesc> FitRoundPrimitive(const TriangleMesh& part, const RoundFitConfig& config) {
  if (part.vertices.size() < 12) return std::nullopt;  // a box or a coarse polyhedron
  const double volume = ComputeMassProperties({part}).volume_m3;
  if (!(volume > 0.0)) return std::nullopt;
  const Eigen::Vector3d centre = 0.5 * (part.Min() + part.Max()).cast<double>();
  if (auto sphere = FitSphere(part, centre, volume, config)) return sphere;
  for (int axis = 2; axis >= 0; --axis) {
    if (auto cylinder = FitCylinder(part, centre, axis, volume, config)) return cylinder;
  }
  return std::nullopt;
}

}  // namespace nasgrasp
