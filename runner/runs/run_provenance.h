#pragma once
// What made a run folder's trials besides the experiment file: the build (project, physics and
// look versions, the binary's sha256) and the bytes of every file a detector reads (model,
// TorchScript, ONNX, the files a `command:` detector names). Written as provenance.json at the
// start of a run; a resume is refused when any of it differs, so old trials never pass for new.
// Shards merge when everything but the binary agrees: the binary embeds its checkout's path.

#include <map>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"

namespace nasgrasp {

struct RunProvenance {
  std::string version;       ///< the project's version
  int physics_version = 0;   ///< sim's kPhysicsVersion
  int look_version = 0;      ///< sim's kLookVersion
  std::string binary_sha256; ///< of the executable that ran the trials
  /// "DETECTOR model FILE_NAME" (and torchscript, onnx, command) -> sha256 of the file's bytes.
  std::map<std::string, std::string> detector_files;
  int shard = 0, shards = 1;  ///< which part of the experiment the folder holds (index % shards == shard)
  int shard_trials = 0;       ///< the trials of that part: a complete folder holds this many
};

/// This process and the experiment's detector files, for the shard of `shards` that plans
/// `shard_trials` trials. @throws std::runtime_error naming a file that cannot be read.
RunProvenance CurrentProvenance(const Experiment& experiment, int shard, int shards, int shard_trials);

std::string ProvenanceJson(const RunProvenance& provenance);
/// @throws std::runtime_error naming `path` and the field when the JSON is malformed.
RunProvenance ReadProvenance(const std::string& path);

/// "detector file KEY: before -> now" for each key whose hash differs or is on one side only.
std::vector<std::string> FileHashDifferences(const std::map<std::string, std::string>& before,
                                             const std::map<std::string, std::string>& now);

/// Every difference between two provenances, "field: before -> now", one per line.
/// `with_binary` false leaves the binary's hash and the shard out (shards from other checkouts).
std::vector<std::string> ProvenanceDifferences(const RunProvenance& before, const RunProvenance& now,
                                               bool with_binary = true);

}  // namespace nasgrasp
