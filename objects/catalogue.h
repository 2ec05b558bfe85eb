#pragma once
// Reads objects/catalogue.yaml and resolves what the `--object` flags name: a primitive
// (box, cylinder, sphere), a catalogue object, or a path to an OBJ/STL/PLY file.

#include <optional>
#include <string>
#include <vector>

#include "sim/trial/scene_object.h"

namespace nasgrasp {

struct CatalogueEntry {
  std::string name;
  std::string category;   ///< target, distractor, deformable, unseen
  std::string mesh_path;  ///< resolved against the catalogue's folder
  double scale = 1.0;
  double mass_kg = 0.1;
  double friction = 0.7;
  double spinning_friction = 0.001;  ///< [m]
  double rolling_friction = 0.0005;  ///< [m]
  double restitution = 0.0;
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  bool transparent = false;
  std::optional<Material> material;  ///< pattern and highlights with textures on (sim/render/render_look.h)
  ObjectGraspHint grasp;
  /// Deformables: the soft-body model instead of a mesh (`soft:` block; its mass, friction and
  /// colour are the entry's).
  std::optional<SoftObjectSpec> soft;

  /// The entry's field table (common/config_fields.h), in catalogue.cc.
  template <typename Archive>
  void Serialize(Archive* a);
};

class Catalogue {
 public:
  /// @throws std::runtime_error naming the file, the entry and the field, listing valid values;
  ///   every problem found is reported in one message.
  static Catalogue Load(const std::string& path);
  /// The catalogue as YAML, every field written (mesh paths resolved): Load of it gives the same
  /// entries.
  std::string ToYaml() const;
  /// objects/catalogue.yaml of the source tree.
  static const Catalogue& Default();

  const std::vector<CatalogueEntry>& entries() const { return entries_; }
  const CatalogueEntry* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  const std::string& path() const { return path_; }

  /// The object spec of an entry, its mesh loaded and validated.
  ObjectSpec Spec(const CatalogueEntry& entry) const;

 private:
  std::string path_;
  std::vector<CatalogueEntry> entries_;
};

/// The fields in which two entries differ, each "field: a -> b" (empty when the same).
std::vector<std::string> EntryDifferences(const CatalogueEntry& a, const CatalogueEntry& b);

/// Whether `text` names a mesh file (ends in .obj, .stl or .ply, any case).
bool IsMeshPath(const std::string& text);
/// Whether an object's name is a file, not a catalogue or primitive name: a mesh path, or
/// anything with a folder in it. An experiment resolves such a name against its own folder.
inline bool NamesObjectFile(const std::string& name) {
  return IsMeshPath(name) || name.find('/') != std::string::npos;
}

/// What an `--object` value names: "box" / "cylinder" / "sphere", a catalogue name, or a path
/// ending in .obj/.stl/.ply (with `scale` and `mass_kg`, 0 = catalogue/primitive default).
/// @throws std::invalid_argument listing the valid names, or std::runtime_error naming the file.
ObjectSpec ResolveObject(const std::string& name_or_path, double scale, double mass_kg,
                         const Catalogue& catalogue = Catalogue::Default());

}  // namespace nasgrasp
