// `nasgrasp info`: versions of the project, its physics and look, and the linked libraries.

#include <LinearMath/btScalar.h>
#include <assimp/version.h>
#include <urdf_model/types.h>

#include <Eigen/Core>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "common/source_root.h"
#include "common/version.h"
#include "sim/physics/world.h"
#include "sim/render/render_look.h"

namespace nasgrasp::app {

int& ExitCode() {
  static int code = 0;
  return code;
}

namespace {

nlohmann::json Versions() {
  nlohmann::json v;
  v["nasgrasp"] = kNasgraspVersion;
  v["physics_version"] = std::to_string(kPhysicsVersion);  // what a trial's physics is (sim/physics/world.h)
  v["look_version"] = std::to_string(kLookVersion);
  v["bullet"] = std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100);
  v["bullet_precision"] = btIsDoublePrecision() ? "double" : "single";
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
               "." + std::to_string(EIGEN_MINOR_VERSION);
  v["assimp"] = std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) +
                "." + std::to_string(aiGetVersionPatch());
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  v["cli11"] = CLI11_VERSION;
  v["compiler"] = std::string("g++ ") + __VERSION__;
  v["data_root"] = SourceRoot();
  return v;
}

}  // namespace

void RegisterInfoCommand(CLI::App* app) {
  auto* cmd = app->add_subcommand("info", "Print the versions of the linked libraries");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([json] {
    const nlohmann::json v = Versions();
    if (*json) {
      std::cout << v.dump(2) << "\n";
      return;
    }
    for (const auto& [key, value] : v.items()) {
      std::cout << key << ": " << value.get<std::string>() << "\n";
    }
  });
}

}  // namespace nasgrasp::app
