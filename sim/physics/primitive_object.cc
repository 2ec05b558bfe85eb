#include "sim/physics/primitive_object.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace nasgrasp {

PrimitiveObjectSpec DefaultPrimitive(const std::string& name) {
  PrimitiveObjectSpec spec;
  if (name == "box") {
    return spec;
  }
  if (name == "cylinder") {
    spec.shape = PrimitiveObjectSpec::Shape::kCylinder;
    spec.size_m = Eigen::Vector3d(0.06, 0.06, 0.10);
    spec.mass_kg = 0.15;
    // Rolling on its side, a cylinder's line contact jitters and feeds it energy: with a lever
    // below about 1 mm it does not stop (docs/physics.md, rolling); 1.5 mm x table 0.8 = 1.2 mm
    // stops it where the rolling-resistance law says.
    spec.rolling_friction = 0.0015;
    spec.rgba = Eigen::Vector4f(0.20f, 0.45f, 0.85f, 1.0f);
    return spec;
  }
  if (name == "sphere") {
    spec.shape = PrimitiveObjectSpec::Shape::kSphere;
    spec.size_m = Eigen::Vector3d::Constant(0.06);
    spec.mass_kg = 0.08;
    spec.rgba = Eigen::Vector4f(0.25f, 0.70f, 0.30f, 1.0f);
    return spec;
  }
  throw std::invalid_argument("unknown primitive object '" + name +
                              "' (valid: box, cylinder, sphere)");
}

void ApplySizeFlag(const std::string& text, PrimitiveObjectSpec* spec) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw std::invalid_argument("--size '" + text + "': '" + item + "' is not a number");
    }
  }
  for (double v : values) {
    if (!(v > 0.0 && v < 1.0)) {
      throw std::invalid_argument("--size '" + text + "': sizes must be in (0, 1) m");
    }
  }
  using Shape = PrimitiveObjectSpec::Shape;
  if (values.size() == 1) {
    spec->size_m = Eigen::Vector3d::Constant(values[0]);
  } else if (values.size() == 2 && spec->shape == Shape::kCylinder) {
    spec->size_m = Eigen::Vector3d(values[0], values[0], values[1]);
  } else if (values.size() == 3 && spec->shape == Shape::kBox) {
    spec->size_m = Eigen::Vector3d(values[0], values[1], values[2]);
  } else {
    throw std::invalid_argument("--size '" + text +
                                "': give S, or D,H for a cylinder, or X,Y,Z for a box");
  }
}

namespace {

void AddFace(TriangleMesh* mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
}

TriangleMesh BoxMesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back(((i & 1) ? 0.5f : -0.5f) * size.x(), ((i & 2) ? 0.5f : -0.5f) * size.y(),
                               ((i & 4) ? 0.5f : -0.5f) * size.z());
  }
  // Each face as two triangles, counter-clockwise seen from outside.
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    AddFace(&mesh, f[0], f[1], f[2]);
    AddFace(&mesh, f[0], f[2], f[3]);
  }
  return mesh;
}

TriangleMesh CylinderMesh(double radius, double length, int segments) {
  TriangleMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    for (const double z : {-0.5 * length, 0.5 * length}) {
      mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  }
  const auto n = static_cast<std::uint32_t>(segments);
  mesh.vertices.emplace_back(0.0f, 0.0f, -0.5f * length);  // 2n: bottom centre
  mesh.vertices.emplace_back(0.0f, 0.0f, 0.5f * length);   // 2n + 1: top centre
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    AddFace(&mesh, 2 * i, 2 * j, 2 * j + 1);
    AddFace(&mesh, 2 * i, 2 * j + 1, 2 * i + 1);
    AddFace(&mesh, 2 * n, 2 * j, 2 * i);
    AddFace(&mesh, 2 * n + 1, 2 * i + 1, 2 * j + 1);
  }
  return mesh;
}

TriangleMesh SphereMesh(double radius, int segments) {
  TriangleMesh mesh;
  const int bands = std::max(2, segments / 2);
  for (int b = 0; b <= bands; ++b) {
    const double polar = M_PI * b / bands;
    for (int m = 0; m < segments; ++m) {
      const double azimuth = 2.0 * M_PI * m / segments;
      mesh.vertices.emplace_back(radius * std::sin(polar) * std::cos(azimuth),
                                 radius * std::sin(polar) * std::sin(azimuth), radius * std::cos(polar));
    }
  }
  auto at = [&](int b, int m) { return static_cast<std::uint32_t>(b * segments + (m % segments)); };
  for (int b = 0; b < bands; ++b) {
    for (int m = 0; m < segments; ++m) {
      // Poles repeat one vertex per meridian; the degenerate triangles there are skipped.
      if (b > 0) AddFace(&mesh, at(b, m), at(b + 1, m), at(b, m + 1));
      if (b + 1 < bands) AddFace(&mesh, at(b, m + 1), at(b + 1, m), at(b + 1, m + 1));
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh PrimitiveSurfaceMesh(const PrimitiveObjectSpec& spec, int segments) {
  if (segments < 3) throw std::invalid_argument("PrimitiveSurfaceMesh: segments must be >= 3");
  switch (spec.shape) {
    case PrimitiveObjectSpec::Shape::kBox:
      return BoxMesh(spec.size_m);
    case PrimitiveObjectSpec::Shape::kCylinder:
      return CylinderMesh(0.5 * spec.size_m.x(), spec.size_m.z(), segments);
    case PrimitiveObjectSpec::Shape::kSphere:
      return SphereMesh(0.5 * spec.size_m.x(), segments);
  }
  return {};
}

double RestHeight(const PrimitiveObjectSpec& spec) { return 0.5 * spec.size_m.z(); }

BodyId SpawnPrimitive(World* world, const PrimitiveObjectSpec& spec, double x, double y, double yaw,
                   const std::string& name) {
  ShapeDesc shape;
  switch (spec.shape) {
    case PrimitiveObjectSpec::Shape::kBox:
      shape.kind = ShapeDesc::Kind::kBox;
      shape.box_size = spec.size_m;
      break;
    case PrimitiveObjectSpec::Shape::kCylinder:
      shape.kind = ShapeDesc::Kind::kCylinder;
      shape.radius = 0.5 * spec.size_m.x();
      shape.length = spec.size_m.z();
      break;
    case PrimitiveObjectSpec::Shape::kSphere:
      shape.kind = ShapeDesc::Kind::kSphere;
      shape.radius = 0.5 * spec.size_m.x();
      break;
  }
  shape.rgba = spec.rgba;
  if (!(spec.mass_kg > 0.0)) throw std::invalid_argument("object mass must be positive");
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(x, y, RestHeight(spec));
  X_WO.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  ContactMaterial material;
  material.friction = spec.friction;
  material.spinning_friction = spec.spinning_friction;
  material.rolling_friction = spec.rolling_friction;
  return world->AddRigidBody(name, {shape}, spec.mass_kg, X_WO, material);
}

}  // namespace nasgrasp
