#include "runner/runs/run_provenance.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/sha256.h"
#include "common/version.h"
#include "sim/render/render_look.h"
#include "sim/physics/world.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// The words of a command that name files in its folder: the scripts it runs (not /usr/bin/python3).
std::vector<std::string> CommandFiles(const DetectorSpec& spec) {
  std::vector<std::string> files;
  std::istringstream words(spec.command);
  for (std::string word; words >> word;) {
    if (word.empty() || word[0] == '/' || word[0] == '-') continue;
    const fs::path path = fs::path(spec.workdir) / word;
    std::error_code error;
    if (fs::is_regular_file(path, error)) files.push_back(path.string());
  }
  return files;
}

}  // namespace

RunProvenance CurrentProvenance(const Experiment& experiment, int shard, int shards, int shard_trials) {
  RunProvenance p;
  p.shard = shard;
  p.shards = shards;
  p.shard_trials = shard_trials;
  p.version = kNasgraspVersion;
  p.physics_version = kPhysicsVersion;
  p.look_version = kLookVersion;
  p.binary_sha256 = Sha256OfFile(fs::read_symlink("/proc/self/exe").string());
  for (const DetectorSpec& d : experiment.detectors) {
    std::vector<std::pair<std::string, std::string>> files = {
        {"model", d.model}, {"torchscript", d.torchscript}, {"onnx", d.onnx}};
    for (const auto& f : CommandFiles(d)) files.push_back({"command", f});
    for (const auto& [kind, path] : files) {
      if (path.empty()) continue;
      p.detector_files[d.name + " " + kind + " " + fs::path(path).filename().string()] = Sha256OfFile(path);
    }
  }
  return p;
}

std::string ProvenanceJson(const RunProvenance& p) {
  return nlohmann::json{{"version", p.version},
                        {"physics_version", p.physics_version},
                        {"look_version", p.look_version},
                        {"binary_sha256", p.binary_sha256},
                        {"detector_files", p.detector_files},
                        {"shard", p.shard},
                        {"shards", p.shards},
                        {"shard_trials", p.shard_trials}}
             .dump(2) +
         "\n";
}

RunProvenance ReadProvenance(const std::string& path) {
  RunProvenance p;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(path));
    p.version = j.at("version");
    p.physics_version = j.at("physics_version");
    p.look_version = j.at("look_version");
    p.binary_sha256 = j.at("binary_sha256");
    p.detector_files = j.at("detector_files").get<std::map<std::string, std::string>>();
    p.shard = j.at("shard");
    p.shards = j.at("shards");
    p.shard_trials = j.at("shard_trials");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a run provenance (version, physics_version, look_version, binary_sha256, "
                             "detector_files, shard, shards, shard_trials): " + e.what());
  }
  return p;
}

std::vector<std::string> ProvenanceDifferences(const RunProvenance& before, const RunProvenance& now,
                                               bool with_binary) {
  std::vector<std::string> out;
  auto differ = [&](const std::string& field, const std::string& a, const std::string& b) {
    if (a != b) out.push_back(field + ": " + (a.empty() ? "(none)" : a) + " -> " + (b.empty() ? "(none)" : b));
  };
  differ("version", before.version, now.version);
  differ("physics_version", std::to_string(before.physics_version), std::to_string(now.physics_version));
  differ("look_version", std::to_string(before.look_version), std::to_string(now.look_version));
  if (with_binary) {
    differ("binary_sha256 (another build)", before.binary_sha256, now.binary_sha256);
    differ("shard", std::to_string(before.shard) + "/" + std::to_string(before.shards),
           std::to_string(now.shard) + "/" + std::to_string(now.shards));
  }
  for (auto& d : FileHashDifferences(before.detector_files, now.detector_files)) out.push_back(std::move(d));
  return out;
}

std::vector<std::string> FileHashDifferences(const std::map<std::string, std::string>& before,
                                             const std::map<std::string, std::string>& now) {
  std::vector<std::string> out;
  auto differ = [&](const std::string& file, const std::string& a, const std::string& b) {
    if (a != b) out.push_back("detector file " + file + ": " + (a.empty() ? "(none)" : a) + " -> " + (b.empty() ? "(none)" : b));
  };
  for (const auto& [file, hash] : before) {
    const auto found = now.find(file);
    differ(file, hash, found == now.end() ? "" : found->second);
  }
  for (const auto& [file, hash] : now) {
    if (!before.count(file)) differ(file, "", hash);
  }
  return out;
}

}  // namespace nasgrasp
