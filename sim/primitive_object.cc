#include "sim/primitive_object.h"

#include <Eigen/Geometry>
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
