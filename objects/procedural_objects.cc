#include "objects/procedural_objects.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/config_fields.h"
#include "common/seeding.h"
#include "sim/physics/convex_parts.h"
#include "sim/physics/mass_properties.h"
#include "sim/physics/rigid_object.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using Points = std::vector<Eigen::Vector3f>;
using Parts = std::vector<TriangleMesh>;
constexpr float kPi = static_cast<float>(M_PI);

// Uniform draws in [lo, hi) as floats, and a log-uniform size.
struct Draw {
  std::mt19937_64 rng;
  float operator()(double lo, double hi) {
    return static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(rng));
  }
  float LogUniform(double lo, double hi) { return static_cast<float>(lo * std::pow(hi / lo, (*this)(0.0, 1.0))); }
  bool Chance(double p) { return (*this)(0.0, 1.0) < p; }
};

Points Rotated(Points points, const Eigen::Matrix3f& R) {
  for (auto& p : points) p = R * p;
  return points;
}

// Lying down: the shape's Z axis turned onto X.
Eigen::Matrix3f OnItsSide() { return Eigen::AngleAxisf(kPi / 2, Eigen::Vector3f::UnitY()).toRotationMatrix(); }

Points EllipsoidPoints(const Eigen::Vector3f& semi, const Eigen::Vector3f& centre, int rings, int segments) {
  Points p{centre + Eigen::Vector3f(0, 0, -semi.z()), centre + Eigen::Vector3f(0, 0, semi.z())};
  for (int i = 1; i < rings; ++i) {
    const float polar = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const float a = 2 * kPi * j / segments;
      p.emplace_back(centre + Eigen::Vector3f(semi.x() * std::sin(polar) * std::cos(a),
                                              semi.y() * std::sin(polar) * std::sin(a), semi.z() * std::cos(polar)));
    }
  }
  return p;
}

Points CylinderPoints(float r, float h, int segments) { return Join({RingPoints(r, 0, segments), RingPoints(r, h, segments)}); }

TriangleMesh Box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) { return ConvexHullMesh(BoxPoints(lo, hi)); }

Parts BoxFamily(Draw& d, float size) {
  return {Box({0, 0, 0}, {size, size * d(0.25, 1.0), size * d(0.2, 0.9)})};
}

Parts SlabFamily(Draw& d, float size) {
  return {Box({0, 0, 0}, {size, size * d(0.3, 1.0), d(0.008, 0.025)})};
}

Parts CylinderFamily(Draw& d, float size) {
  const float r = std::min(0.5f * size * d(0.2, 0.9), 0.045f), h = size;
  const Points p = CylinderPoints(r, h, 24);
  return {ConvexHullMesh(d.Chance(0.5) ? Rotated(p, OnItsSide()) : p)};
}

Parts BottleFamily(Draw& d, float size) {
  const float h = std::max(size, 0.06f), r = std::min(h * d(0.12, 0.3), 0.04f);
  const float body = h * d(0.5, 0.7), shoulder = h * d(0.08, 0.2), neck_r = std::max(0.006f, r * d(0.3, 0.6));
  Parts parts{ConvexHullMesh(CylinderPoints(r, body, 24)),
              ConvexHullMesh(Join({RingPoints(r, body, 24), RingPoints(neck_r, body + shoulder, 24)})),
              ConvexHullMesh(Join({RingPoints(neck_r, body + shoulder, 24), RingPoints(neck_r, h, 24)}))};
  if (d.Chance(0.4)) {
    for (auto& part : parts) part = ConvexHullMesh(Rotated(part.vertices, OnItsSide()));
  }
  return parts;
}

Parts EllipsoidFamily(Draw& d, float size) {
  const float a = 0.5f * std::min(size, 0.09f);
  const Eigen::Vector3f semi = d.Chance(0.4) ? Eigen::Vector3f::Constant(a)
                                             : Eigen::Vector3f(a, a * d(0.4, 1.0), a * d(0.4, 1.0));
  return {ConvexHullMesh(EllipsoidPoints(semi, Eigen::Vector3f::Zero(), 7, 14))};
}

Parts CapsuleFamily(Draw& d, float size) {
  const float r = std::min(0.5f * size * d(0.15, 0.45), 0.035f), length = std::max(size - 2 * r, 0.005f);
  Points p = EllipsoidPoints(Eigen::Vector3f::Constant(r), {0, 0, 0}, 6, 12);
  const Points top = EllipsoidPoints(Eigen::Vector3f::Constant(r), {0, 0, length}, 6, 12);
  p.insert(p.end(), top.begin(), top.end());
  return {ConvexHullMesh(d.Chance(0.7) ? Rotated(p, OnItsSide()) : p)};
}

// L, T or U of bars w wide and t tall.
Parts CompoundFamily(Draw& d, float size) {
  const float w = d(0.012, 0.04), t = d(0.012, 0.05), a = std::max(size, 0.05f), b = a * d(0.4, 1.0);
  const int kind = static_cast<int>(d(0.0, 3.0));
  Parts parts{Box({0, 0, 0}, {a, w, t})};
  if (kind == 0) parts.push_back(Box({0, w, 0}, {w, b, t}));                       // L
  if (kind == 1) parts.push_back(Box({0.5f * (a - w), w, 0}, {0.5f * (a + w), b, t}));  // T
  if (kind == 2) {                                                                 // U
    parts.push_back(Box({0, w, 0}, {w, b, t}));
    parts.push_back(Box({a - w, w, 0}, {a, b, t}));
  }
  return parts;
}

Parts VesselFamily(Draw& d, float size) {
  const float h = std::max(size * d(0.5, 1.0), 0.04f), r_bottom = std::min(0.5f * size * d(0.4, 0.8), 0.045f);
  const float r_top = std::min(r_bottom * d(1.0, 1.3), 0.05f), wall = d(0.002, 0.006);
  Parts parts;
  AddVessel(&parts, r_bottom, r_top, h, wall, std::max(0.004f, wall), 8);
  if (d.Chance(0.6)) {  // a handle: three bars on the +X side
    const float x0 = r_top - wall, reach = d(0.02, 0.035), bar = d(0.006, 0.012), z0 = 0.2f * h, z1 = 0.85f * h;
    parts.push_back(Box({x0, -bar, z1 - bar}, {x0 + reach, bar, z1}));
    parts.push_back(Box({x0 + reach - bar, -bar, z0}, {x0 + reach, bar, z1}));
    parts.push_back(Box({x0, -bar, z0}, {x0 + reach, bar, z0 + bar}));
  }
  return parts;
}

Parts TorusFamily(Draw& d, float size) {
  const float tube = std::max(0.004f, 0.5f * size * d(0.08, 0.25)), radius = std::max(0.5f * size - tube, 1.5f * tube);
  Parts parts;
  AddSweptTube(
      &parts, [=](float s) { return Eigen::Vector3f(radius * std::cos(2 * kPi * s), radius * std::sin(2 * kPi * s), tube); },
      [=](float) { return tube; }, d(0.6, 1.0), 10, 8);
  return parts;
}

Parts PlateFamily(Draw& d, float size) {
  const float thick = d(0.005, 0.015), a = 0.5f * std::max(size, 0.04f), b = a * d(0.4, 1.0);
  if (d.Chance(0.5)) return {Box({-a, -b, 0}, {a, b, thick})};
  Points p;
  for (int i = 0; i < 32; ++i) {
    const float t = 2 * kPi * i / 32;
    for (float z : {0.0f, thick}) p.emplace_back(a * std::cos(t), b * std::sin(t), z);
  }
  return {ConvexHullMesh(p)};
}

// A star-shaped random polygon extruded: one convex prism per fan triangle from its centre.
Parts PrismFamily(Draw& d, float size) {
  const int n = static_cast<int>(d(5.0, 10.0));
  const float radius = 0.5f * std::max(size, 0.03f), h = d(0.01, 0.06);
  std::vector<Eigen::Vector2f> corners;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * kPi * (i + d(-0.3, 0.3)) / n, r = radius * d(0.45, 1.0);
    corners.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  Parts parts;
  for (int i = 0; i < n; ++i) {
    Points p;
    for (const Eigen::Vector2f& c : {Eigen::Vector2f(0, 0), corners[i], corners[(i + 1) % n]}) {
      p.emplace_back(c.x(), c.y(), 0.0f);
      p.emplace_back(c.x(), c.y(), h);
    }
    parts.push_back(ConvexHullMesh(p));
  }
  return parts;
}

// A handle (bar or rod) with a head at one end: hammers, spatulas, brushes.
Parts ToolFamily(Draw& d, float size) {
  const float length = std::max(size, 0.08f), thick = d(0.012, 0.03);
  Parts parts;
  if (d.Chance(0.5)) {
    parts.push_back(Box({0, -0.5f * thick, 0}, {length, 0.5f * thick, thick}));
  } else {
    parts.push_back(ConvexHullMesh(Rotated(CylinderPoints(0.5f * thick, length, 16), OnItsSide())));
  }
  const float head_l = d(0.02, 0.06), head_w = d(0.03, 0.1), head_h = d(0.01, 0.045);
  parts.push_back(Box({length - 0.3f * head_l, -0.5f * head_w, 0}, {length + 0.7f * head_l, 0.5f * head_w, head_h}));
  return parts;
}

using Family = std::function<Parts(Draw&, float)>;

const std::vector<std::pair<std::string, Family>>& Families() {
  static const std::vector<std::pair<std::string, Family>> families{
      {"box", BoxFamily},         {"slab", SlabFamily},         {"cylinder", CylinderFamily},
      {"bottle", BottleFamily},   {"ellipsoid", EllipsoidFamily}, {"capsule", CapsuleFamily},
      {"compound", CompoundFamily}, {"vessel", VesselFamily},   {"torus", TorusFamily},
      {"plate", PlateFamily},     {"prism", PrismFamily},       {"tool", ToolFamily}};
  return families;
}

// Resting on z = 0, the footprint's bounding box centred on the origin, the largest dimension
// scaled into [min_size, max_size].
void Normalise(Parts* parts, float min_size, float max_size) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& part : *parts) {
    lo = lo.cwiseMin(part.Min());
    hi = hi.cwiseMax(part.Max());
  }
  const float extent = (hi - lo).maxCoeff();
  const float scale = std::clamp(extent, min_size, max_size) / extent;
  const Eigen::Vector3f origin(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), lo.z());
  for (auto& part : *parts) {
    for (auto& v : part.vertices) v = scale * (v - origin);
  }
}

RigidObjectSpec RigidSpec(const ProceduralObject& object) {
  RigidObjectSpec rigid;
  rigid.name = object.name;
  rigid.source = object.name + ".obj";
  for (const auto& part : object.parts) rigid.parts.push_back(std::make_shared<TriangleMesh>(part));
  rigid.mass_kg = object.mass_kg;
  rigid.material.friction = object.friction;
  rigid.rgba = object.rgba;
  return rigid;
}

// The YAML fields of a saved object (its parts are in the OBJ next to it).
struct ObjectFields {
  ProceduralObject* o;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &o->name);
    a->Visit("family", &o->family);
    a->Visit("seed", &o->seed);
    a->Visit("index", &o->index, AtLeast{0});
    a->Visit("mass_kg", &o->mass_kg, Positive{});
    a->Visit("friction", &o->friction, Positive{});
    a->Visit("rgba", &o->rgba);
  }
};

}  // namespace

const std::vector<std::string>& ProceduralFamilies() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, make] : Families()) out.push_back(name);
    return out;
  }();
  return names;
}

ProceduralObject MakeProceduralObject(std::uint64_t seed, int index, const ProceduralObjectConfig& config) {
  if (index < 0) throw std::invalid_argument("procedural object index must be >= 0");
  const auto& [family, make] = Families()[static_cast<std::size_t>(index) % Families().size()];
  Draw d{std::mt19937_64(ItemSeed(seed, static_cast<std::uint64_t>(index), 7))};
  for (int attempt = 0;; ++attempt) {
    ProceduralObject o;
    o.family = family;
    o.seed = seed;
    o.index = index;
    o.name = family + "_" + std::to_string(index);
    o.parts = make(d, d.LogUniform(std::max(config.min_size_m, 0.03), config.max_size_m));
    Normalise(&o.parts, static_cast<float>(config.min_size_m), static_cast<float>(config.max_size_m));
    const double volume = ComputeMassProperties(o.parts).volume_m3;
    o.mass_kg = std::clamp(volume * d(config.min_density_kgpm3, config.max_density_kgpm3), config.min_mass_kg,
                           config.max_mass_kg);
    o.friction = d(config.min_friction, config.max_friction);
    const float hue = d(0.0, 6.0), saturation = d(0.2, 0.9), value = d(0.25, 0.95);
    const float c = value * saturation, x = c * (1 - std::abs(std::fmod(hue, 2.0f) - 1)), m = value - c;
    const int sector = static_cast<int>(hue);
    const float r[] = {c, x, 0, 0, x, c}, g[] = {x, c, c, x, 0, 0}, b[] = {0, 0, x, c, c, x};
    o.rgba = Eigen::Vector4f(r[sector] + m, g[sector] + m, b[sector] + m, 1.0f);
    try {
      ValidateRigidObject(RigidSpec(o), config.max_opening_m);
      return o;
    } catch (const std::exception& e) {
      if (attempt == 20) throw std::runtime_error("procedural object " + o.name + ": no valid draw: " + e.what());
    }
  }
}

ObjectSpec ProceduralObjectSpec(const ProceduralObject& object) {
  ObjectSpec spec;
  spec.name = object.name;
  spec.category = "procedural";
  spec.rigid = RigidSpec(object);
  return spec;
}

std::string SaveProceduralObject(const ProceduralObject& object, const std::string& dir) {
  fs::create_directories(dir);
  const std::string stem = (fs::path(dir) / object.name).string();
  WriteObjParts(stem + ".obj", object.parts);
  ProceduralObject copy = object;
  ObjectFields fields{&copy};
  WriteFileAtomically(stem + ".yaml", "# nasgrasp procedural object: the parts are in " + object.name + ".obj\n" +
                                          EmitYaml(WriteFields(fields)) + "\n");
  return stem + ".yaml";
}

ProceduralObject LoadProceduralObject(const std::string& yaml_path) {
  ProceduralObject o;
  ObjectFields fields{&o};
  std::vector<std::string> problems;
  ReadFields(LoadYamlFile(yaml_path, "procedural object"), &fields, &problems);
  ThrowIfProblems(yaml_path, "procedural object", problems);
  const std::string mesh = (fs::path(yaml_path).parent_path() / (o.name + ".obj")).string();
  const RigidObjectSpec loaded = LoadRigidObject(mesh, 1.0, o.mass_kg, GripperConfig{}.stroke_m);
  for (const auto& part : loaded.parts) o.parts.push_back(*part);
  return o;
}

}  // namespace nasgrasp
