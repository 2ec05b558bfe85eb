#include "objects/catalogue.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>

#include "sim/source_root.h"

namespace nasgrasp {
namespace {

const std::set<std::string> kCategories{"target", "distractor", "deformable", "unseen"};
const std::set<std::string> kFields{"name",     "category",    "mesh",        "scale",
                                    "mass_kg",  "friction",    "spinning_friction",
                                    "rolling_friction", "restitution", "color", "transparent",
                                    "grasp", "soft"};
const std::set<std::string> kSoftFields{"model", "shape", "size", "cells", "youngs_modulus_pa",
                                        "poisson_ratio", "damping", "spring_stiffness",
                                        "bending_stiffness", "spring_damping", "margin",
                                        "substeps", "damage"};
const std::set<std::string> kDamageFields{"max_strain", "max_compression", "max_grip_force_n"};

std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The `soft:` block of a deformable entry; problems are appended with their field names.
SoftObjectSpec ParseSoft(const YAML::Node& node, const CatalogueEntry& e,
                         const std::function<void(const std::string&)>& fail) {
  SoftObjectSpec s;
  for (const auto& field : node) {
    const auto key = field.first.as<std::string>();
    if (!kSoftFields.count(key)) fail("unknown field 'soft." + key + "' (valid: " + Join(kSoftFields) + ")");
  }
  const std::string model = node["model"].as<std::string>("");
  if (model == "volume") {
    s.model = SoftObjectSpec::Model::kVolume;
  } else if (model == "cloth") {
    s.model = SoftObjectSpec::Model::kCloth;
  } else if (model == "shell") {
    s.model = SoftObjectSpec::Model::kShell;
  } else {
    fail("`soft.model` must be one of volume, cloth, shell (got '" + model + "')");
  }
  const std::string shape = node["shape"].as<std::string>("box");
  if (shape == "box") {
    s.shape = SoftObjectSpec::Shape::kBox;
  } else if (shape == "tube") {
    s.shape = SoftObjectSpec::Shape::kTube;
  } else if (shape == "patch") {
    s.shape = SoftObjectSpec::Shape::kPatch;
  } else {
    fail("`soft.shape` must be one of box, tube, patch (got '" + shape + "')");
  }
  if (node["size"]) {
    const auto v = node["size"].as<std::vector<double>>();
    if (v.size() != 3) fail("`soft.size` must be [x, y, z] in m");
    else s.size_m = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (node["cells"]) {
    const auto v = node["cells"].as<std::vector<int>>();
    if (v.size() != 3) fail("`soft.cells` must be [nx, ny, nz]");
    else s.cells = Eigen::Vector3i(v[0], v[1], v[2]);
  }
  s.mass_kg = e.mass_kg;
  s.youngs_modulus_pa = node["youngs_modulus_pa"].as<double>(s.youngs_modulus_pa);
  s.poisson_ratio = node["poisson_ratio"].as<double>(s.poisson_ratio);
  s.elastic_damping = node["damping"].as<double>(s.elastic_damping);
  s.spring_stiffness = node["spring_stiffness"].as<double>(s.spring_stiffness);
  s.bending_stiffness = node["bending_stiffness"].as<double>(s.bending_stiffness);
  s.spring_damping = node["spring_damping"].as<double>(s.spring_damping);
  s.margin_m = node["margin"].as<double>(s.margin_m);
  s.substeps = node["substeps"].as<int>(s.substeps);
  s.friction = e.friction;
  s.rgba = e.rgba;
  if (!(s.substeps >= 1 && s.substeps <= 128)) fail("`soft.substeps` must be in 1..128");
  if (const YAML::Node damage = node["damage"]) {
    for (const auto& field : damage) {
      const auto key = field.first.as<std::string>();
      if (!kDamageFields.count(key)) {
        fail("unknown field 'soft.damage." + key + "' (valid: " + Join(kDamageFields) + ")");
      }
    }
    s.max_principal_strain = damage["max_strain"].as<double>(0.0);
    s.max_compression = damage["max_compression"].as<double>(0.0);
    s.max_grip_force_n = damage["max_grip_force_n"].as<double>(0.0);
  }
  if (!(s.max_principal_strain > 0 || s.max_compression > 0 || s.max_grip_force_n > 0)) {
    fail("`soft.damage` needs at least one of " + Join(kDamageFields));
  }
  return s;
}

bool IsMeshPath(const std::string& text) {
  std::string ext = std::filesystem::path(text).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".obj" || ext == ".stl" || ext == ".ply";
}

}  // namespace

Catalogue Catalogue::Load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the object catalogue");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                             ": " + e.msg);
  }
  if (!root["objects"] || !root["objects"].IsSequence()) {
    throw std::runtime_error(path + ": expected a top-level list `objects:`");
  }
  Catalogue catalogue;
  catalogue.path_ = path;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::string> problems;
  std::set<std::string> names;
  int index = 0;
  for (const YAML::Node& node : root["objects"]) {
    CatalogueEntry e;
    const std::string where = "objects[" + std::to_string(index++) + "]";
    auto fail = [&](const std::string& what) { problems.push_back(where + " (" + e.name + "): " + what); };
    try {
      e.name = node["name"] ? node["name"].as<std::string>() : "";
      for (const auto& field : node) {
        const auto key = field.first.as<std::string>();
        if (!kFields.count(key)) {
          std::string valid;
          for (const auto& f : kFields) valid += (valid.empty() ? "" : ", ") + f;
          fail("unknown field '" + key + "' (valid: " + valid + ")");
        }
      }
      if (e.name.empty()) fail("missing `name`");
      if (!names.insert(e.name).second) fail("duplicate name");
      e.category = node["category"] ? node["category"].as<std::string>() : "";
      if (!kCategories.count(e.category)) {
        fail("`category` must be one of target, distractor, deformable, unseen (got '" +
             e.category + "')");
      }
      if (node["soft"] && node["mesh"]) {
        fail("give either `mesh` or `soft`, not both");
      } else if (!node["mesh"] && !node["soft"]) {
        fail("missing `mesh` (or `soft` for a deformable)");
      } else if (node["mesh"]) {
        e.mesh_path = (dir / node["mesh"].as<std::string>()).lexically_normal().string();
      }
      e.scale = node["scale"].as<double>(1.0);
      e.mass_kg = node["mass_kg"].as<double>(0.0);
      e.friction = node["friction"].as<double>(e.friction);
      e.spinning_friction = node["spinning_friction"].as<double>(e.spinning_friction);
      e.rolling_friction = node["rolling_friction"].as<double>(e.rolling_friction);
      e.restitution = node["restitution"].as<double>(0.0);
      e.transparent = node["transparent"].as<bool>(false);
      if (!(e.scale > 0)) fail("`scale` must be positive");
      if (!(e.mass_kg > 0)) fail("`mass_kg` must be positive (kg)");
      if (!(e.friction >= 0 && e.friction <= 2)) fail("`friction` must be in [0, 2]");
      if (!(e.restitution >= 0 && e.restitution <= 1)) fail("`restitution` must be in [0, 1]");
      if (node["color"]) {
        const auto c = node["color"].as<std::vector<double>>();
        if (c.size() != 3 && c.size() != 4) {
          fail("`color` must be [r, g, b] or [r, g, b, a] in [0, 1]");
        } else {
          e.rgba = Eigen::Vector4f(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
        }
      }
      if (node["soft"]) e.soft = ParseSoft(node["soft"], e, fail);
      if (node["grasp"]) {
        const YAML::Node g = node["grasp"];
        e.grasp.p_OT = Eigen::Vector3d(g["x"].as<double>(0.0), g["y"].as<double>(0.0),
                                       g["z"].as<double>(0.0));
        e.grasp.yaw = g["yaw"].as<double>(0.0);
      } else {
        fail("missing `grasp` (a hand-picked good top-down grasp: {x, y, z, yaw})");
      }
    } catch (const YAML::Exception& ex) {
      fail("bad value: " + ex.msg);
    }
    catalogue.entries_.push_back(e);
  }
  if (!problems.empty()) {
    std::string message = path + ": invalid object catalogue:";
    for (const auto& p : problems) message += "\n  " + p;
    throw std::runtime_error(message);
  }
  return catalogue;
}

const Catalogue& Catalogue::Default() {
  static std::once_flag once;
  static Catalogue catalogue;
  std::call_once(once, [] { catalogue = Load(DataPath("objects/catalogue.yaml")); });
  return catalogue;
}

const CatalogueEntry* Catalogue::Find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::vector<std::string> Catalogue::Names() const {
  std::vector<std::string> names;
  for (const auto& e : entries_) names.push_back(e.name);
  return names;
}

ObjectSpec Catalogue::Spec(const CatalogueEntry& entry) const {
  ObjectSpec spec;
  spec.name = entry.name;
  spec.category = entry.category;
  spec.grasp_hint = entry.grasp;
  if (entry.soft) {
    spec.soft = *entry.soft;
    spec.soft->mass_kg = entry.mass_kg;
    return spec;
  }
  RigidObjectSpec rigid;
  try {
    rigid = LoadRigidObject(entry.mesh_path, entry.scale, entry.mass_kg);
  } catch (const std::exception& e) {
    throw std::runtime_error(path_ + ": object '" + entry.name + "': " + e.what());
  }
  rigid.name = entry.name;
  rigid.material.friction = entry.friction;
  rigid.material.spinning_friction = entry.spinning_friction;
  rigid.material.rolling_friction = entry.rolling_friction;
  rigid.material.restitution = entry.restitution;
  rigid.rgba = entry.rgba;
  rigid.transparent = entry.transparent;
  spec.rigid = rigid;
  return spec;
}

ObjectSpec ResolveObject(const std::string& name_or_path, double scale, double mass_kg,
                         const Catalogue& catalogue) {
  if (name_or_path == "box" || name_or_path == "cylinder" || name_or_path == "sphere") {
    ObjectSpec spec;
    spec.name = name_or_path;
    spec.category = "primitive";
    spec.primitive = DefaultPrimitive(name_or_path);
    if (mass_kg > 0) spec.primitive->mass_kg = mass_kg;
    ObjectGraspHint hint;
    hint.p_OT.z() = RestHeight(*spec.primitive);
    spec.grasp_hint = hint;
    return spec;
  }
  if (const CatalogueEntry* entry = catalogue.Find(name_or_path)) {
    CatalogueEntry copy = *entry;
    if (scale > 0) copy.scale = scale;
    if (mass_kg > 0) copy.mass_kg = mass_kg;
    return catalogue.Spec(copy);
  }
  if (IsMeshPath(name_or_path)) {
    ObjectSpec spec;
    spec.name = std::filesystem::path(name_or_path).stem().string();
    spec.category = "user";
    spec.rigid = LoadRigidObject(name_or_path, scale > 0 ? scale : 1.0, mass_kg > 0 ? mass_kg : 0.1);
    spec.rigid->name = spec.name;
    return spec;
  }
  std::string valid = "box, cylinder, sphere";
  for (const auto& name : catalogue.Names()) valid += ", " + name;
  throw std::invalid_argument("unknown object '" + name_or_path + "' (valid: " + valid +
                              ", or a path to an .obj/.stl/.ply file)");
}

}  // namespace nasgrasp
