#pragma once
// Experiment files (YAML): which detectors, which objects at which poses, the camera and the
// trial settings. Every field, unit and default is in docs/experiments.md. Reading is strict:
// unknown fields, bad values, unknown objects or detectors and missing model files are all
// reported at once, naming the file and the field, before any trial runs.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/camera.h"
#include "sim/depth_sensor.h"
#include "sim/single_trial.h"

namespace nasgrasp {

struct DetectorSpec {
  std::string name;   ///< label in the results
  std::string model;  ///< a model file (resolved path), empty for a baseline
  std::string baseline;  ///< antipodal | hint (the catalogue's hand-picked grasp; an upper bound)
};

struct ObjectPose {
  double x = 0.5, y = 0.0, yaw = 0.0;  ///< [m, m, rad]
};

struct ExperimentObject {
  std::string name;  ///< catalogue name, primitive or mesh path (resolved)
  double scale = 0.0, mass_kg = 0.0;  ///< 0 = the object's default
  std::vector<ObjectPose> poses;
};

struct ExperimentOutputs {
  std::string strips = "failures";  ///< all, failures, none
  int max_strips = 200;
};

struct Experiment {
  std::string path;  ///< the file it was read from
  std::string name;
  std::uint64_t seed = 0;
  std::vector<DetectorSpec> detectors;
  CameraConfig camera;
  DepthSensorConfig sensor;
  TrialConfig trial;
  std::vector<ExperimentObject> objects;
  ExperimentOutputs outputs;
  int crop_size = 224;  ///< image pixels the network sees, centred on what stands on the table

  /// Trials in index order: for each object, each pose, each detector.
  int TrialCount() const;
};

/// @throws std::runtime_error with every problem found, each naming the file and the field.
Experiment LoadExperiment(const std::string& path);

/// The experiment as YAML with every default filled in (written to the run folder).
std::string ResolvedYaml(const Experiment& experiment);

}  // namespace nasgrasp
