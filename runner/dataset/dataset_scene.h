#pragma once
// What a dataset scene is made of, all drawn before any physics from (seed, scene index): the
// objects (procedural ones by default; catalogue ones only when asked for), where they go and
// whether they fall onto each other (a pile), the viewpoint (a camera preset and a pose around
// it), the lighting and the table's colour. Saved next to the scene's images as
// <stem>_scene.json, from which RebuildLabeller and the renderer make the same scene again.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/render/camera.h"
#include "sim/trial/gripper_labeller.h"
#include "sim/render/renderer.h"

namespace nasgrasp {

/// The distributions scenes are drawn from.
struct SceneDrawConfig {
  int procedural_objects = 1000;    ///< objects 0 .. N-1 of the seed's procedural set
  /// Catalogue objects (the experiments' targets and distractors) only with
  /// --include-experiment-objects: then this fraction of the objects.
  bool include_experiment_objects = false;
  double catalogue_fraction = 0.3;
  double scale_jitter = 0.15;        ///< catalogue objects scaled by 1 +- this
  double pile_fraction = 0.2;        ///< scenes with a pile of 2 .. max_pile objects
  int max_pile = 6;
  double place_radius_m = 0.05;      ///< single objects: centre within this of (0.5, 0)
  double pile_radius_m = 0.06;       ///< piles: each object within this of (0.5, 0)
  double pile_drop_m = 0.05;         ///< the k-th object of a pile is released k x this higher
  /// Camera presets drawn with these weights (overhead_d435, oblique_d435, cornell_kinect), and
  /// the pose jitter around each.
  std::vector<double> preset_weights{0.5, 0.25, 0.25};
  double camera_jitter_m = 0.03;     ///< camera position, each axis
  double camera_target_jitter_m = 0.02;
  double lighting_jitter = 0.1;      ///< of each lighting weight
  /// Draw each scene's look from DrawLook (sim/render/render_look.h: materials for the table and each
  /// object, sRGB, occlusion, shadows, colour noise), from a stream of its own: the rest of the
  /// scene is drawn as without it. `dataset generate --textures`.
  bool textures = false;
};

struct SceneObjectRef {
  std::string source;   ///< "procedural:<name>" (in <dataset>/_objects) or "catalogue:<name>"
  double scale = 1.0;   ///< catalogue objects only
  ObjectPlacement placement;
  double drop_height_m = 0.0;
};

struct DatasetScene {
  int index = 0;
  std::string folder;   ///< the dataset folder the scene is stored in (its object, or pile_<i>)
  std::vector<SceneObjectRef> objects;
  std::string preset;   ///< the camera preset it was drawn around
  CameraConfig camera;
  Lighting lighting;
  Eigen::Vector4f table_rgba{0.5f, 0.4f, 0.3f, 1.0f};
  std::uint64_t sensor_seed = 0, candidate_seed = 0;
  /// With SceneDrawConfig::textures: the look (plain otherwise), one material per object of
  /// `objects`, and the key light's shadows in `lighting`.
  LookConfig look;
  std::vector<Material> materials;
};

/// Scene `index` of `seed`. Writes the procedural objects it uses into <dataset_dir>/_objects
/// (once; atomically) so that the scene is rebuilt from the saved meshes.
DatasetScene DrawDatasetScene(const SceneDrawConfig& config, std::uint64_t seed, int index,
                              const std::string& dataset_dir);

/// The objects of the scene, resolved: procedural ones read from <dataset_dir>/_objects.
/// @throws std::runtime_error naming a missing or malformed object file.
std::vector<LabelledObject> ResolveSceneObjects(const DatasetScene& scene, const std::string& dataset_dir);

/// <stem>_scene.json's content, and its reader. @throws std::runtime_error naming the file and field.
std::string SceneJson(const DatasetScene& scene);
DatasetScene ReadSceneJson(const std::string& path);

/// Whether a catalogue object is one the experiments use (and so never trains by default).
bool IsExperimentObject(const std::string& catalogue_name);

}  // namespace nasgrasp
