#pragma once
// The simulated grasp dataset, made the way Jacquard was: one object per scene (a catalogue
// object at a random scale or a random primitive) at a random pose on the table, the camera pose
// and the lighting jittered around the eye-to-hand default, RGB-D rendered (a noise-free depth and
// one through the depth-sensor model), grasp candidates sampled on the image (antipodal on the
// depth plus random ones on the object), and every candidate labelled by executing it in the
// physics world. Written in Jacquard's format (see model/grasp_dataset.h): folder per object,
// <scene>_<object>_{RGB.png, perfect_depth.tiff, stereo_depth.tiff, mask.png, grasps.txt}, plus
// <scene>_<object>_attempts.csv (every candidate with its outcome) and _camera.json.

#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include "runner/pixel_grasp_command.h"
#include "sim/depth_sensor.h"
#include "sim/gripper_labeller.h"
#include "sim/renderer.h"

namespace nasgrasp {

struct DatasetGeneratorConfig {
  std::string out_dir;
  int scenes = 100;
  std::uint64_t seed = 0;
  int candidates = 12;              ///< grasp attempts per scene
  double antipodal_fraction = 0.5;  ///< of the candidates; the rest are random on the object
  double catalogue_fraction = 0.6;  ///< scenes with a catalogue object; the rest a primitive
  double scale_jitter = 0.15;       ///< catalogue objects scaled by 1 +- this
  double place_radius_m = 0.05;     ///< object centre within this of (0.5, 0)
  double camera_jitter_m = 0.03;    ///< camera position, each axis
  double camera_target_jitter_m = 0.02;
  double lighting_jitter = 0.1;     ///< of each lighting weight
  int image_size_px = 0;            ///< 0: the camera's 640 x 480
  DepthSensorConfig sensor;         ///< for stereo_depth.tiff (enabled by the generator)
  PixelGraspConfig pixel_grasp;
  /// Fault injection for tests: these scenes get a NaN in the object's pose after settling, as a
  /// physics blow-up would leave it.
  std::set<int> inject_nan_scenes;
  LabellerConfig labeller;          ///< the floating gripper that labels candidates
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

/// A scene drawn, settled and rendered, with its candidates planned into commands: where the
/// generator and the agreement check (runner/label_agreement.h) both start.
struct PreparedScene {
  std::string object;                    ///< the folder the scene is stored under
  ObjectSpec spec;
  ObjectPlacement placement;
  CameraConfig camera;
  std::unique_ptr<GripperLabeller> labeller;
  BodyId object_id;
  std::optional<std::string> problem;    ///< the physics went wrong while settling
  RgbdFrame frame;                       ///< noise-free
  RgbdFrame noisy;                       ///< through the depth-sensor model
  std::vector<PixelGrasp> candidates;
  std::vector<PixelGraspPlan> plans;     ///< one per candidate
};

/// Draws scene `index` (deterministic in config.seed and index) and prepares it.
PreparedScene PrepareScene(const DatasetGeneratorConfig& config, int index, Renderer* renderer);

/// Generates scene `index` (deterministic in config.seed and index) unless its grasps.txt exists.
/// Files are written to temporary names and renamed, grasps.txt last.
/// @throws std::runtime_error when the output cannot be written.
SceneSummary GenerateScene(const DatasetGeneratorConfig& config, int index, Renderer* renderer);

/// Scenes recorded as failed (physics blow-ups), with their reasons.
std::vector<std::pair<int, std::string>> FailedScenes(const DatasetGeneratorConfig& config);

/// Whether scene `index` is complete on disk (generated, or recorded as failed).
bool SceneDone(const DatasetGeneratorConfig& config, int index);

/// All scenes with `jobs` worker processes (scene i goes to worker i % jobs), resuming whatever is
/// done, with a progress line on stderr. Returns the number of scenes on disk at the end.
/// @throws std::runtime_error when a worker fails.
int GenerateDataset(const DatasetGeneratorConfig& config, int jobs);

}  // namespace nasgrasp
