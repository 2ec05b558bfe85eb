#include "runner/runs/run_identity.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>

#include "common/config_fields.h"
#include "runner/runs/run_provenance.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// An absolute path names a file in its own checkout: keep the name only.
void StripFolders(YAML::Node node) {
  if (node.IsMap() || node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) StripFolders(node.IsMap() ? it->second : *it);
  } else if (node.IsScalar()) {
    const std::string value = node.Scalar();
    if (!value.empty() && value[0] == '/') node = fs::path(value).filename().string();
  }
}

// provenance.json keys name the file ("model_ii model model_ii.pt"); a copy under another name
// is the same detector, so the identity keys a detector's own file by detector and kind.
std::string IdentityKey(const std::string& provenance_key) {
  const auto first = provenance_key.find(' ');
  const auto last = provenance_key.rfind(' ');
  if (first == std::string::npos || first == last) return provenance_key;
  const std::string kind = provenance_key.substr(first + 1, last - first - 1);
  return kind == "command" ? provenance_key : provenance_key.substr(0, last);
}

}  // namespace

std::string PortableExperimentYaml(const std::string& yaml_path, bool with_outputs) {
  YAML::Node experiment = LoadYamlFile(yaml_path, "run's experiment");
  StripFolders(experiment);
  if (!with_outputs) {
    experiment.remove("outputs");
    if (experiment["detectors"] && experiment["detectors"].IsSequence()) {
      for (auto detector : experiment["detectors"]) {
        for (const char* file : {"model", "torchscript", "onnx"}) detector.remove(file);
      }
    }
  }
  return EmitYaml(experiment);
}

RunIdentity ReadRunIdentity(const std::string& dir) {
  const fs::path yaml = fs::path(dir) / "experiment.yaml";
  const fs::path provenance = fs::path(dir) / "provenance.json";
  for (const fs::path& p : {yaml, provenance}) {
    if (!fs::exists(p)) throw std::runtime_error(dir + ": no " + p.filename().string() + " (not a run folder?)");
  }
  RunIdentity identity;
  identity.experiment_yaml = PortableExperimentYaml(yaml.string(), false);
  for (const auto& [key, hash] : ReadProvenance(provenance.string()).detector_files) {
    identity.detector_files[IdentityKey(key)] = hash;
  }
  return identity;
}

nlohmann::json IdentityJson(const RunIdentity& identity) {
  return {{"experiment", identity.experiment_yaml}, {"detector_files", identity.detector_files}};
}

std::vector<std::string> BaselineDifferences(const nlohmann::json& baseline, const RunIdentity& run) {
  if (!baseline.contains("identity")) {
    return {"the baseline records no experiment or detector files (\"identity\"; written by nasgrasp 0.1.0 "
            "and later): re-make it with nasgrasp run, or pass --allow-different"};
  }
  RunIdentity base;
  try {
    base.experiment_yaml = baseline.at("identity").at("experiment").get<std::string>();
    base.detector_files = baseline.at("identity").at("detector_files").get<std::map<std::string, std::string>>();
  } catch (const nlohmann::json::exception& e) {
    return {std::string("the baseline's identity is malformed (experiment, detector_files): ") + e.what()};
  }
  std::vector<std::string> out;
  try {
    out = DiffYaml(YAML::Load(base.experiment_yaml), YAML::Load(run.experiment_yaml));
  } catch (const YAML::Exception& e) {
    return {std::string("the baseline's identity.experiment is not YAML: ") + e.what()};
  }
  for (auto& d : FileHashDifferences(base.detector_files, run.detector_files)) out.push_back(std::move(d));
  return out;
}

}  // namespace nasgrasp
