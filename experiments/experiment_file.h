#pragma once
// Experiment files (YAML): which detectors, which objects at which poses, the camera and the
// trial settings. Every field, unit and default is in docs/experiments.md. Each struct below has
// one field table (Serialize, see common/config_fields.h) that reads the file, writes the
// resolved experiment.yaml of a run folder and compares two experiments field by field, so what
// a run writes reads back to the same experiment. Reading is strict: unknown fields, bad values,
// unknown objects or detectors and missing model files are all reported at once, naming the file
// and the field, before any trial runs.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/field_checks.h"
#include "common/text_format.h"
#include "model/map_conventions.h"
#include "sim/render/camera.h"
#include "sim/render/depth_sensor.h"
#include "sim/render/render_look.h"
#include "sim/trial/clutter_scene.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {

/// One detector of an experiment: exactly one of a model file of this project (`model`), a
/// network exported by other people (`torchscript` or `onnx`, with its conventions), an external
/// process (`command`) or a baseline.
struct DetectorSpec {
  std::string name;         ///< label in the results (default: the file's stem or the baseline)
  std::string model;        ///< a model file of this project (resolved path)
  std::string torchscript;  ///< a TorchScript file (torch.jit.trace / script), resolved path
  std::string onnx;         ///< an ONNX file, run with OpenCV's DNN module, resolved path
  /// A shell command started once per worker in `workdir`, speaking the line-delimited JSON
  /// protocol of docs/detectors.md on its stdin/stdout.
  std::string command;
  double timeout_s = 30.0;  ///< `command`: longest wait for one reply [s]
  /// `command`: the folder it runs in, relative to the experiment file (default: the file's
  /// folder); an absolute path once loaded, so a written experiment.yaml runs from anywhere.
  std::string workdir;
  std::string baseline;     ///< antipodal | hint (the catalogue's hand-picked grasp; an upper bound)
  /// `torchscript` / `onnx`: ggcnn | grconvnet (model/map_conventions.h); `input:` and
  /// `output:` override single fields of it.
  std::string preset;
  MapConventions conventions;
  /// Overrides the trial block's grasp planning for this detector: `off` executes its grasp as
  /// predicted (no finger check, the TCP at the grasp's own pixel), `on` with the planner (the
  /// finger check over its ranked grasps, the TCP moved to the middle of what lies on the
  /// closing line). Empty: the trial block's finger_check and grasp_centre. So one experiment
  /// can run a detector both ways on the same trials.
  std::string planner;

  bool is_map_file() const { return !torchscript.empty() || !onnx.empty(); }

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name);
    a->Visit("model", &model);
    // The newer kinds are written only when used, so older run folders compare equal.
    if (Archive::kReading || !torchscript.empty()) a->Visit("torchscript", &torchscript);
    if (Archive::kReading || !onnx.empty()) a->Visit("onnx", &onnx);
    if (Archive::kReading || !command.empty()) {
      a->Visit("command", &command);
      a->Visit("timeout_s", &timeout_s, Positive{});
      a->Visit("workdir", &workdir);
    }
    for (const char* field : {"timeout_s", "workdir"}) {
      a->Require(!a->Has(field) || !command.empty(), field, "only for `command` detectors");
    }
    a->Visit("baseline", &baseline);
    if (Archive::kReading || !planner.empty()) a->Visit("planner", &planner, OneOfText{{"", "on", "off"}});
    a->Require(!a->Has("planner") || baseline != "hint", "planner", "the hand-picked grasp is not planned");
    for (const char* field : {"preset", "input", "output"}) {
      a->Require(!a->Has(field) || is_map_file(), field, "only for `torchscript` and `onnx` detectors");
    }
    if (Archive::kReading || is_map_file()) {
      const auto names = MapPresetNames();
      a->Visit("preset", &preset, OneOfText{{"", names[0], names[1]}});
      if (Archive::kReading && (preset == names[0] || preset == names[1])) conventions = MapPreset(preset);
      a->Visit("input", &conventions.input);
      a->Visit("output", &conventions.output);
    }
  }
};

struct ObjectPose {
  double x = 0.5, y = 0.0, yaw = 0.0;  ///< [m, m, rad]
};

/// `poses: random`: `count` poses drawn uniformly from the ranges with the experiment's seed.
struct PoseDraw {
  int count = 10;
  std::vector<double> x{0.45, 0.55}, y{-0.05, 0.05};  ///< [m]
  std::vector<double> yaw{-M_PI, M_PI};  ///< [rad]
};

/// A list of poses, or `random` (then `draw` says how; loading replaces it by the drawn list).
struct PoseList {
  std::vector<ObjectPose> list;
  std::optional<PoseDraw> draw;
};

struct ExperimentObject {
  std::string name;  ///< catalogue name, primitive or mesh path (resolved)
  double scale = 0.0, mass_kg = 0.0;  ///< 0 = the object's default
  PoseList poses;

  template <typename Archive>
  void Serialize(Archive* a);
};

struct ExperimentOutputs {
  std::string strips = "failures";  ///< all, failures, none
  int max_strips = 200;             ///< strips shown in report.html (all are written)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("strips", &strips, OneOfText{{"all", "failures", "none"}});
    a->Visit("max_strips", &max_strips, AtLeast{0});
  }
};

/// The eye-to-hand camera: where it is, what it looks at, its intrinsics and its depth noise.
struct ExperimentCamera {
  /// overhead_d435 | cornell_kinect | oblique_d435 (sim/render/camera.h) sets position, target and
  /// intrinsics; the fields given beside it override them. "" = the fields alone.
  std::string preset;
  Eigen::Vector3d position = CameraConfig::DefaultCameraPose().translation();  ///< p_WC [m]
  Eigen::Vector3d target{position.x(), position.y(), 0.0};  ///< the point it looks at, in W [m]
  CameraIntrinsics intrinsics;
  DepthSensorConfig noise;
  bool room = false;  ///< render a floor and walls around the table (sim/render/renderer.h, Appearance::room)
  bool shadows = false;  ///< shadows from the key light (sim/render/renderer.h, Lighting::shadows)
  LookConfig look;       ///< textures, highlights, sRGB, ambient occlusion, colour noise (sim/render/render_look.h)
  bool self_filter = false;  ///< the robot's pixels return no depth (sim/render/depth_sensor.h, ApplySelfFilter)
  /// An extrinsic calibration error: the camera that takes the frames stands `pose_error_m` [m,
  /// in W] from the pose above and is turned by `pose_error_deg` [deg, about its own X, Y, Z, in
  /// that order], while the detectors and the planner go on believing the pose above.
  Eigen::Vector3d pose_error_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d pose_error_deg = Eigen::Vector3d::Zero();

  static constexpr double kMinHeightM = 0.10;  ///< lowest camera position above the table [m]
  /// Largest angle between the optical axis and straight down; the oblique preset is 35 [deg].
  static constexpr double kMaxTiltDeg = 75.0;
  /// The optical axis's angle from straight down [deg] (0 when position and target coincide).
  double TiltFromDownDeg() const {
    const Eigen::Vector3d axis = target - position;
    if (axis.norm() < 1e-12) return 0.0;
    return std::acos(std::clamp(-axis.z() / axis.norm(), -1.0, 1.0)) * 180.0 / M_PI;
  }

  /// Intrinsics and X_WC (image up along +X of W when looking straight down, else along +Z):
  /// the pose the detectors and the planner believe.
  CameraConfig Config() const;
  /// Where the camera that renders the frames really is: Config()'s X_WC with the pose error.
  Eigen::Isometry3d TrueX_WC() const;
  /// Position, target and intrinsics from the named preset (sim/render/camera.h), `preset` kept.
  /// @throws std::invalid_argument for an unknown name.
  void ApplyPreset(const std::string& name) {
    const CameraView view = CameraPresetView(name);
    preset = name;
    position = view.position;
    target = view.target;
    intrinsics = view.intrinsics;
  }

  template <typename Archive>
  void Serialize(Archive* a) {
    if (Archive::kReading || !preset.empty()) {  // written only when used: older runs compare equal
      const auto names = CameraPresetNames();
      a->Visit("preset", &preset, OneOfText{{"", names[0], names[1], names[2]}});
      if (Archive::kReading && std::find(names.begin(), names.end(), preset) != names.end()) ApplyPreset(preset);
    }
    a->Visit("position", &position);
    a->Visit("target", &target);
    a->Require((target - position).norm() >= 0.05, "target", "must be at least 5 cm from camera.position");
    // The detectors and the depth model assume a camera above the table looking down at it (the
    // table's top is z = 0, sim/physics/world.h); below it or looking sideways, every frame is the slab's
    // underside or the room, and a run would record detector failures that are the camera's.
    a->Require(position.z() >= kMinHeightM, "position",
               "z = " + FormatFixed(position.z(), 3) + " m: the camera must be above the table (its top is z = 0), "
               "at least " + FormatFixed(kMinHeightM, 2) + " m");
    a->Require(TiltFromDownDeg() <= kMaxTiltDeg, "target",
               "the camera looks " + FormatFixed(TiltFromDownDeg(), 0) + " degrees from straight down; at most " +
                   FormatFixed(kMaxTiltDeg, 0) + " to see the table from above");
    a->Visit("intrinsics", &intrinsics);
    if (a->Has("noise") && Archive::kReading) noise.enabled = true;  // a `noise:` block turns it on
    a->Visit("noise", &noise);
    if (Archive::kReading || room) a->Visit("room", &room);  // written only when used
    if (Archive::kReading || shadows) a->Visit("shadows", &shadows);
    if (Archive::kReading || !look.IsPlain()) a->Visit("look", &look);  // written only when used
    if (Archive::kReading || self_filter) a->Visit("self_filter", &self_filter);
    if (Archive::kReading || !pose_error_m.isZero()) a->Visit("pose_error_m", &pose_error_m);  // written when used
    if (Archive::kReading || !pose_error_deg.isZero()) a->Visit("pose_error_deg", &pose_error_deg);
    a->Require(pose_error_m.norm() <= 0.2, "pose_error_m", "at most 0.2 m");
    a->Require(pose_error_deg.cwiseAbs().maxCoeff() <= 30.0, "pose_error_deg", "at most 30 degrees about each axis");
  }
};

/// The `trial:` block: the trial settings an experiment may change (the others keep the
/// defaults of TrialConfig and PixelGraspConfig).
struct TrialFields {
  TrialConfig* trial;
  PixelGraspConfig* pixel_grasp;

  template <typename Archive>
  void Serialize(Archive* a) {
    auto& s = trial->sequence;
    a->Visit("force_limit_n", &trial->robot.gripper.force_limit_n, InRange{0.0, 250.0, true, false});
    a->Visit("lift_height_m", &s.lift_height_m, Positive{});
    a->Visit("hold_time_s", &s.hold_time_s, AtLeast{0.0});
    a->Visit("shake_amplitude_m", &s.shake_amplitude_m, AtLeast{0.0});
    a->Visit("shake_frequency_hz", &s.shake_frequency_hz, Positive{});
    a->Visit("approach_height_m", &s.approach_height_m, Positive{});
    a->Visit("preshape_to_width", &s.preshape_to_width);
    a->Visit("preshape_margin_m", &s.preshape_margin_m, InRange{0.0, 0.085});
    a->Visit("settle_time_s", &trial->settle_time_s, AtLeast{0.0});
    a->Visit("grasp_depth", &pixel_grasp->grasp_depth, OneOfText{{"footprints", "centre"}});
    a->Visit("descend_m", &pixel_grasp->descend_m, InRange{0.0, 0.1});
    a->Visit("finger_clearance_m", &pixel_grasp->finger_clearance_m, InRange{0.0, 0.05});
    a->Visit("footprint_margin_m", &pixel_grasp->footprint_margin_m, InRange{0.0, 0.02});
    a->Visit("footprint_filter", &pixel_grasp->footprint_filter, OneOfText{{"median", "none"}});
    a->Visit("table_band_m", &pixel_grasp->table_band_m, InRange{0.0, 0.02});
    a->Visit("finger_check", &pixel_grasp->finger_check);
    a->Visit("finger_check_top_k", &pixel_grasp->finger_check_top_k, InRange{1.0, 50.0});
    a->Visit("grasp_centre", &pixel_grasp->grasp_centre, OneOfText{{"pixel", "view_middle", "closing_middle"}});
    if (Archive::kReading || trial->robot.gripper.pad_friction != GripperConfig{}.pad_friction) {  // written when used
      a->Visit("pad_friction", &trial->robot.gripper.pad_friction, InRange{0.05, 2.0});
    }
  }
};

/// `clutter:` (docs/clutter.md): a clutter-removal experiment. Rounds of the scenario replace
/// the objects at poses; every detector faces the same rounds.
struct ExperimentClutter {
  ClutterSceneConfig scene;
  /// The objects drawn from (with replacement): catalogue names, mesh files or folders of mesh
  /// files, resolved on loading to one name or path each. Absent: the catalogue's rigid targets
  /// and distractors.
  std::vector<std::string> set;
  int rounds = 100;       ///< rounds per seed
  int seeds = 1;          ///< seeds: seed k draws its rounds from ItemSeed(experiment seed, k)
  int max_failures = 2;   ///< consecutive failed attempts that end a round
  /// Attempts after which a round ends regardless (a detector that keeps nudging objects).
  int max_attempts = 15;

  template <typename Archive>
  void Serialize(Archive* a) {
    scene.Serialize(a);
    a->Visit("set", &set);
    a->Visit("rounds", &rounds, InRange{1.0, 100000.0});
    a->Visit("seeds", &seeds, InRange{1.0, 100.0});
    a->Visit("max_failures", &max_failures, InRange{1.0, 100.0});
    a->Visit("max_attempts", &max_attempts, InRange{1.0, 99.0});
  }
};

struct Experiment {
  std::string path;  ///< the file it was read from (not a field)
  std::string name;  ///< default: the file's stem
  std::uint64_t seed = 0;
  std::vector<DetectorSpec> detectors;
  ExperimentCamera camera;
  TrialConfig trial;
  PixelGraspConfig pixel_grasp;
  std::vector<ExperimentObject> objects;
  ExperimentOutputs outputs;
  int crop_size = 224;  ///< image pixels the network sees, centred on what stands on the table
  std::optional<ExperimentClutter> clutter;  ///< a clutter-removal experiment (then no `objects`)

  /// Trials in index order: for each object, each pose, each detector (clutter: rounds).
  int TrialCount() const;

  template <typename Archive>
  void Serialize(Archive* a);
};

/// The grasp planning a detector's trials use: the trial block's, or its `planner:` override.
PixelGraspConfig PixelGraspFor(const Experiment& experiment, const DetectorSpec& detector);

/// @throws std::runtime_error with every problem found, each naming the file and the field.
Experiment LoadExperiment(const std::string& path);
/// The same from a YAML tree; `path` names it in errors, and relative file names in it are
/// resolved against its folder. A tree with a `sweep:` block is refused (experiment_sweep.h).
Experiment ExperimentFromYaml(const YAML::Node& root, const std::string& path);

/// One detector entry as an experiment file writes it (`{onnx: g.onnx, preset: ggcnn}`), given
/// inline or as the path of a YAML file; relative paths are resolved against that file's folder,
/// or the current folder for inline text. @throws std::runtime_error naming every problem.
DetectorSpec ParseDetectorSpec(const std::string& text);

/// The experiment as YAML with every field written (the run folder's experiment.yaml):
/// LoadExperiment of it gives the same experiment.
std::string ResolvedYaml(const Experiment& experiment);

/// The fields in which two experiments differ, each "field: a -> b" (empty when the same).
std::vector<std::string> ExperimentDifferences(const Experiment& a, const Experiment& b);

}  // namespace nasgrasp
