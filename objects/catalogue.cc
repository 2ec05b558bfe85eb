#include "objects/catalogue.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>

#include "common/config_fields.h"
#include "common/source_root.h"

namespace nasgrasp {
namespace {

// The `soft.damage` block.
struct DamageFields {
  SoftObjectSpec* s;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("max_strain", &s->max_principal_strain, AtLeast{0.0});
    a->Visit("max_compression", &s->max_compression, InRange{0.0, 1.0});
    a->Visit("max_grip_force_n", &s->max_grip_force_n, AtLeast{0.0});
  }
};

// The `soft:` block of a deformable entry.
struct SoftFields {
  SoftObjectSpec* s;
  template <typename Archive>
  void Serialize(Archive* a) {
    using Model = SoftObjectSpec::Model;
    using Shape = SoftObjectSpec::Shape;
    a->Require(a->Has("model"), "model", "missing (one of volume, cloth, shell)");
    a->VisitEnum("model", &s->model, {{Model::kVolume, "volume"}, {Model::kCloth, "cloth"}, {Model::kShell, "shell"}});
    a->VisitEnum("shape", &s->shape, {{Shape::kBox, "box"}, {Shape::kTube, "tube"}, {Shape::kPatch, "patch"}});
    a->Visit("size", &s->size_m);
    a->Visit("cells", &s->cells);
    a->Visit("youngs_modulus_pa", &s->youngs_modulus_pa, Positive{});
    a->Visit("poisson_ratio", &s->poisson_ratio, InRange{0.0, 0.5, false, true});
    a->Visit("damping", &s->elastic_damping, AtLeast{0.0});
    a->Visit("spring_stiffness", &s->spring_stiffness, Positive{});
    a->Visit("bending_stiffness", &s->bending_stiffness, AtLeast{0.0});
    a->Visit("spring_damping", &s->spring_damping, AtLeast{0.0});
    a->Visit("margin", &s->margin_m, Positive{});
    a->Visit("substeps", &s->substeps, InRange{1, 128});
    DamageFields damage{s};
    a->Visit("damage", &damage);
    a->Require(s->max_principal_strain > 0 || s->max_compression > 0 || s->max_grip_force_n > 0, "damage",
               "needs at least one of max_strain, max_compression, max_grip_force_n");
  }
};

// The hand-picked grasp: TCP (x, y, z) in O [m], closing direction yaw from X of O [rad].
struct GraspFields {
  ObjectGraspHint* g;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("x", &g->p_OT.x());
    a->Visit("y", &g->p_OT.y());
    a->Visit("z", &g->p_OT.z());
    a->Visit("yaw", &g->yaw);
  }
};

std::string ColorCheck(const std::vector<double>& c) {
  bool in_range = c.size() == 3 || c.size() == 4;
  for (double v : c) in_range = in_range && v >= 0 && v <= 1;
  return in_range ? "" : "must be [r, g, b] or [r, g, b, a] in [0, 1]";
}

// What the field table cannot see: one of mesh and soft, unique names, paths against the file.
void CheckEntry(const std::filesystem::path& dir, const std::string& where, std::set<std::string>* names,
                CatalogueEntry* e, std::vector<std::string>* problems) {
  if (!e->name.empty() && !names->insert(e->name).second) problems->push_back(where + "name: duplicate name");
  if (e->soft && !e->mesh_path.empty()) {
    problems->push_back(where + "mesh: give either `mesh` or `soft`, not both");
  } else if (!e->soft && e->mesh_path.empty()) {
    problems->push_back(where + "mesh: missing (or `soft` for a deformable)");
  } else if (!e->mesh_path.empty()) {
    e->mesh_path = (dir / e->mesh_path).lexically_normal().string();
  }
  if (e->soft) {
    e->soft->mass_kg = e->mass_kg;
    e->soft->friction = e->friction;
    e->soft->rgba = e->rgba;
  }
}

}  // namespace

bool IsMeshPath(const std::string& text) {
  std::string ext = std::filesystem::path(text).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".obj" || ext == ".stl" || ext == ".ply";
}

template <typename Archive>
void CatalogueEntry::Serialize(Archive* a) {
  a->Visit("name", &name, NonEmpty{});
  a->Visit("category", &category, OneOfText{{"target", "distractor", "deformable", "unseen"}});
  if (Archive::kReading || !mesh_path.empty()) a->Visit("mesh", &mesh_path);
  a->Visit("scale", &scale, Positive{});
  a->Require(a->Has("mass_kg"), "mass_kg", "missing (the total mass in kg)");
  a->Visit("mass_kg", &mass_kg, Positive{});
  a->Visit("friction", &friction, InRange{0.0, 2.0});
  a->Visit("spinning_friction", &spinning_friction, AtLeast{0.0});
  a->Visit("rolling_friction", &rolling_friction, AtLeast{0.0});
  a->Visit("restitution", &restitution, InRange{0.0, 1.0});
  std::vector<double> color{rgba[0], rgba[1], rgba[2], rgba[3]};
  a->Visit("color", &color, ColorCheck);
  if (ColorCheck(color).empty()) rgba = Eigen::Vector4f(color[0], color[1], color[2], color.size() == 4 ? color[3] : 1.0);
  a->Visit("transparent", &transparent);
  a->Visit("material", &material);
  GraspFields grasp_fields{&grasp};
  a->Require(a->Has("grasp"), "grasp", "missing (a hand-picked good top-down grasp: {x, y, z, yaw})");
  a->Visit("grasp", &grasp_fields);
  if constexpr (Archive::kReading) {
    SoftObjectSpec read;
    SoftFields fields{&read};
    a->Visit("soft", &fields);
    if (a->Has("soft")) soft = read;
  } else if (soft) {
    SoftFields fields{&*soft};
    a->Visit("soft", &fields);
  }
}

Catalogue Catalogue::Load(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "object catalogue");
  if (!root.IsMap() || !root["objects"] || !root["objects"].IsSequence()) {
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
    const YAML::Node name = node.IsMap() ? node["name"] : YAML::Node();
    const std::string label = name && name.IsScalar() ? " (" + name.Scalar() + ")" : "";
    const std::string where = "objects[" + std::to_string(index++) + "]" + label + ".";
    if (!node.IsMap()) {
      problems.push_back(where + ": expected a map");
      continue;
    }
    ReadFields(node, &e, &problems, where);
    CheckEntry(dir, where, &names, &e, &problems);
    catalogue.entries_.push_back(e);
  }
  ThrowIfProblems(path, "object catalogue", problems);
  return catalogue;
}

std::string Catalogue::ToYaml() const {
  YAML::Node root;
  root["objects"] = WriteFields(entries_);
  return EmitYaml(root);
}

std::vector<std::string> EntryDifferences(const CatalogueEntry& a, const CatalogueEntry& b) {
  return DiffFields(a, b);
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
  spec.material = entry.material;
  if (entry.soft) {
    spec.soft = *entry.soft;
    spec.soft->mass_kg = entry.mass_kg;
    return spec;
  }
  RigidObjectSpec rigid;
  try {
    rigid = LoadRigidObject(entry.mesh_path, entry.scale, entry.mass_kg, GripperConfig{}.stroke_m);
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
    spec.rigid = LoadRigidObject(name_or_path, scale > 0 ? scale : 1.0, mass_kg > 0 ? mass_kg : 0.1,
                                 GripperConfig{}.stroke_m);
    spec.rigid->name = spec.name;
    return spec;
  }
  std::string valid = "box, cylinder, sphere";
  for (const auto& name : catalogue.Names()) valid += ", " + name;
  throw std::invalid_argument("unknown object '" + name_or_path + "' (valid: " + valid +
                              ", or a path to an .obj/.stl/.ply file)");
}

}  // namespace nasgrasp
