#pragma once
// What a run's figures may be compared with: the same experiment (its experiment.yaml with
// folders reduced to file names, the detectors' file fields and the outputs section left out)
// run by the same detectors (the sha256 of every file they read, from provenance.json). A
// summary.json carries it as "identity", so a baseline says what made it; `check --baseline`
// refuses a baseline whose identity differs from the run's, naming each difference.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace nasgrasp {

struct RunIdentity {
  std::string experiment_yaml;  ///< the portable experiment, as YAML
  /// "DETECTOR KIND" (model, torchscript, onnx; "DETECTOR command FILE" for a command's
  /// scripts) -> sha256 of the file's bytes.
  std::map<std::string, std::string> detector_files;
};

/// The experiment.yaml text with every absolute path reduced to its file name: a shard or a
/// baseline from another checkout compares equal. `with_outputs` false also drops `outputs`
/// and the detectors' model / torchscript / onnx paths (their hashes identify them).
/// @throws std::runtime_error naming the file when it does not load.
std::string PortableExperimentYaml(const std::string& yaml_path, bool with_outputs);

/// The identity of the run folder `dir` (experiment.yaml and provenance.json).
/// @throws std::runtime_error naming a missing or malformed file.
RunIdentity ReadRunIdentity(const std::string& dir);

nlohmann::json IdentityJson(const RunIdentity& identity);

/// Every difference between a baseline summary's identity and a run's, "field: baseline -> run",
/// one per line; a baseline without an identity gives one line saying so.
std::vector<std::string> BaselineDifferences(const nlohmann::json& baseline, const RunIdentity& run);

}  // namespace nasgrasp
