#pragma once
// Procedural household objects for the training data, never the experiments' objects: twelve
// families (boxes and slabs, cylinders, bottles with necks, spheres and ellipsoids, capsules,
// L/T/U compounds, mugs and cups with handles, rings and tori, thin plates, extruded random
// polygons, tools with a handle and a head), each a union of convex parts so that its collision
// shape is exact. Object k of a seed is always the same object: its size (1.5-20 cm), mass (a
// density times its volume), friction and colour are drawn from (seed, k). Saved as an OBJ (one
// group per part) and a YAML that rebuilds it exactly.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/trial/scene_object.h"
#include "sim/physics/triangle_mesh.h"

namespace nasgrasp {

/// The ranges objects are drawn from.
struct ProceduralObjectConfig {
  double min_size_m = 0.015;       ///< of the largest dimension
  double max_size_m = 0.20;
  double min_density_kgpm3 = 150;  ///< foam and card to wood and filled plastic
  double max_density_kgpm3 = 900;
  double min_mass_kg = 0.01, max_mass_kg = 0.8;
  double min_friction = 0.4, max_friction = 1.0;
  double max_opening_m = 0.085;    ///< some part must fit between the open fingers
};

struct ProceduralObject {
  std::string name;     ///< "<family>_<index>", unique for (seed, index)
  std::string family;
  std::uint64_t seed = 0;
  int index = 0;
  std::vector<TriangleMesh> parts;  ///< object frame O: Z up, resting on z = 0, centred in x, y
  double mass_kg = 0.1;
  double friction = 0.7;
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

/// The twelve family names, in the order object index k cycles through them.
const std::vector<std::string>& ProceduralFamilies();

/// Object `index` of `seed`: family index % 12, everything else drawn from (seed, index). Draws
/// again (deterministically) until the object is valid (ValidateRigidObject).
ProceduralObject MakeProceduralObject(std::uint64_t seed, int index, const ProceduralObjectConfig& config = {});

/// The object as something a scene can hold (category "procedural").
ObjectSpec ProceduralObjectSpec(const ProceduralObject& object);

/// Writes <dir>/<name>.obj and <dir>/<name>.yaml (atomically; the YAML last). Returns the YAML path.
std::string SaveProceduralObject(const ProceduralObject& object, const std::string& dir);
/// Reads what SaveProceduralObject wrote: the vertices to about 1e-7 m (the OBJ reader's decimal
/// parsing is not exact), and the same every time it is read.
/// @throws std::runtime_error naming the file and the field.
ProceduralObject LoadProceduralObject(const std::string& yaml_path);

}  // namespace nasgrasp
