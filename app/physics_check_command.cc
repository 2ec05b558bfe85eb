// `nasgrasp physics-check [--json] [--quick]`: the known-answer physics table (runner/physics_check/physics_checks.h);
// exits 1 when a row fails.

#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "runner/physics_check/physics_checks.h"

namespace nasgrasp::app {
namespace {

struct PhysicsCheckFlags {
  bool json = false;
  bool quick = false;
};

void Run(const PhysicsCheckFlags& flags) {
  PhysicsCheckConfig config;
  if (flags.quick) {  // one force and the light objects: no contact heights, rolling, torsion or squeeze
    config.shapes = {"box", "cylinder", "sphere"};
    config.forces_n = {20.0};
    config.contact_heights = false;
    config.rolling = false;
    config.torsion_forces_n.clear();
    config.squeeze_plate_masses_kg.clear();
  }
  const std::vector<PhysicsCheckRow> rows = RunPhysicsChecks(config);
  bool all = true;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    all = all && r.pass;
    out.push_back({{"scenario", r.scenario}, {"quantity", r.quantity}, {"analytic", r.analytic},
                   {"simulated", std::isfinite(r.simulated) ? nlohmann::json(r.simulated) : nlohmann::json()},
                   {"error", r.error}, {"tolerance", r.tolerance}, {"relative", r.relative}, {"pass", r.pass},
                   {"note", r.note}});
  }
  if (flags.json) std::cout << out.dump(2) << "\n";
  else std::cout << FormatPhysicsTable(rows);
  ExitCode() = all ? 0 : 1;
}

}  // namespace

void RegisterPhysicsCheckCommand(CLI::App* app) {
  auto flags = std::make_shared<PhysicsCheckFlags>();
  auto* cmd = app->add_subcommand("physics-check", "Known-answer physics checks: analytic against simulated");
  cmd->add_flag("--json", flags->json, "Print the rows as JSON");
  cmd->add_flag("--quick", flags->quick,
                "Only the friction law of the three primitives at 20 N and the light-object rows");
  cmd->callback([flags] { Run(*flags); });
}

}  // namespace nasgrasp::app
