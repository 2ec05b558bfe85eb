#pragma once
// The simulated grasp dataset, made the way Jacquard was (docs/dataset.md): each scene is one
// procedural object or a pile of 2-6 (runner/dataset/dataset_scene.h), seen from a camera preset and a
// pose around it, RGB-D rendered (a noise-free depth and one through the depth-sensor model),
// with dense grasp candidates (runner/dataset/dataset_candidates.h) each labelled by the floating-gripper
// labeller (sim/trial/gripper_labeller.h); every positive is re-tested preshaped to a tighter opening.
// Written in Jacquard's format (see model/grasp_dataset.h): folder per object (pile_<i> for
// piles), <scene>_<folder>_{RGB.png, perfect_depth.tiff, stereo_depth.tiff, mask.png,
// grasps.txt}, plus _attempts.csv (every candidate and its outcome), _camera.json and
// _scene.json (what rebuilds the scene); the procedural objects' meshes in _objects/.

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "common/config_fields.h"
#include "runner/dataset/dataset_candidates.h"
#include "runner/dataset/dataset_scene.h"
#include "sim/render/depth_sensor.h"
#include "sim/trial/gripper_labeller.h"
#include "sim/render/renderer.h"

namespace nasgrasp {

struct DatasetGeneratorConfig {
  std::string out_dir;
  int scenes = 100;
  std::uint64_t seed = 0;
  SceneDrawConfig draw;
  CandidateConfig candidates;
  /// The first max_retests positives of a scene are re-tested preshaped to the opening at contact
  /// + retest_margin_m (a second jaw opening); 0: no re-test.
  double retest_margin_m = 0.01;
  int max_retests = 30;
  DepthSensorConfig sensor;         ///< for stereo_depth.tiff (enabled by the generator)
  PixelGraspConfig pixel_grasp;
  /// Fault injection for tests: these scenes get a NaN in the object's pose after settling, as a
  /// physics blow-up would leave it.
  std::set<int> inject_nan_scenes;
  LabellerConfig labeller;
  DatasetGeneratorConfig();
};

struct SceneSummary {
  int index = 0;
  std::string object;
  int attempts = 0, successes = 0;
  bool skipped = false;  ///< already on disk (resume)
  bool failed = false;   ///< the physics went wrong: recorded as done with `failure`, not retried
  std::string failure;
};

/// One renderer per set of intrinsics (the presets differ), made when first asked for.
class RendererCache {
 public:
  Renderer* For(const CameraIntrinsics& intrinsics);

 private:
  std::map<std::tuple<int, int, double, double, double, double>, std::unique_ptr<Renderer>> renderers_;
};

/// A scene drawn, settled and rendered, with its candidates planned into commands: where the
/// generator and the agreement check (runner/dataset/label_agreement.h) both start.
struct PreparedScene {
  DatasetScene scene;
  std::unique_ptr<GripperLabeller> labeller;
  std::vector<BodyId> object_ids;        ///< mask value of each object
  std::optional<std::string> problem;    ///< the physics went wrong while settling
  RgbdFrame frame;                       ///< noise-free
  RgbdFrame noisy;                       ///< through the depth-sensor model
  std::vector<DenseCandidate> candidates;
};

/// Draws scene `index` (deterministic in config.seed and index) and prepares it.
PreparedScene PrepareScene(const DatasetGeneratorConfig& config, int index, RendererCache* renderers);
/// The same from a saved <stem>_scene.json (the procedural objects from config.out_dir/_objects).
PreparedScene RebuildScene(const DatasetGeneratorConfig& config, const std::string& scene_json,
                           RendererCache* renderers);

/// Generates scene `index` unless it is done. Files are written to temporary names and renamed,
/// grasps.txt and the done marker last. @throws std::runtime_error when the output cannot be written.
SceneSummary GenerateScene(const DatasetGeneratorConfig& config, int index, RendererCache* renderers);

/// Scenes recorded as failed (physics blow-ups), with their reasons.
std::vector<std::pair<int, std::string>> FailedScenes(const DatasetGeneratorConfig& config);

/// Whether scene `index` is complete on disk (generated, or recorded as failed).
bool SceneDone(const DatasetGeneratorConfig& config, int index);

/// The settings a dataset folder's labels depend on besides the scene index, recorded in
/// <out>/_dataset.yaml when the folder is started and checked on every resume, so that a folder
/// never mixes scenes labelled under different settings.
struct DatasetSettings {
  std::uint64_t seed = 0;
  int candidates = 0;
  double hull_fraction = 0.0;  ///< CandidateConfig's; a file without the line reads as 0 (off)
  int procedural_objects = 0;
  bool include_experiment_objects = false;
  std::string footprint_filter;  ///< PixelGraspConfig's, how the candidates are planned
  double table_band_m = 0.0;
  bool textures = false;  ///< SceneDrawConfig's
  /// kLookVersion for a textured folder, 0 for a plain one; a textured folder whose file has no
  /// such line was drawn by look version 1 and reads as 0, so a resume is refused.
  int look_version = 0;
  /// kPhysicsVersion; a folder whose file has no such line was labelled under physics version 0
  /// and reads as 0, so a resume is refused.
  int physics_version = 0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("seed", &seed);
    a->Visit("candidates", &candidates, AtLeast{1.0});
    a->Visit("hull_fraction", &hull_fraction, InRange{0.0, 1.0});
    a->Visit("procedural_objects", &procedural_objects, AtLeast{1.0});
    a->Visit("include_experiment_objects", &include_experiment_objects);
    a->Visit("footprint_filter", &footprint_filter, OneOfText{{"median", "none"}});
    a->Visit("table_band_m", &table_band_m, InRange{0.0, 0.02});
    a->Visit("textures", &textures);
    a->Visit("look_version", &look_version, AtLeast{0.0});
    a->Visit("physics_version", &physics_version, AtLeast{0.0});
  }
};
DatasetSettings SettingsOf(const DatasetGeneratorConfig& config);

/// Writes <out>/_dataset.yaml for a new folder, or checks a resumed folder's against `config`.
/// @throws std::runtime_error naming the file and each differing field, or when the folder has
/// scenes but no _dataset.yaml (docs/dataset.md says how to add one).
void RecordOrCheckSettings(const DatasetGeneratorConfig& config);

/// All scenes with `jobs` worker processes (scene i goes to worker i % jobs), resuming whatever is
/// done (RecordOrCheckSettings first), with a progress line on stderr. Returns the number of
/// scenes on disk at the end. @throws std::runtime_error when a worker fails.
int GenerateDataset(const DatasetGeneratorConfig& config, int jobs);

}  // namespace nasgrasp
