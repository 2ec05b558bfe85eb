// nasgrasp: NAS grasp detection and simulated UR5 grasp trials.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "common/progress_line.h"
#include "common/version.h"
#include "common/memory_tuning.h"
#include "sim/render/render_look.h"
#include "sim/physics/world.h"

int main(int argc, char** argv) {
  nasgrasp::KeepFreedMemory();
  nasgrasp::app::StartMpi(&argc, &argv);
  CLI::App app{"nasgrasp: NAS grasp detection and simulated UR5 grasp trials"};
  app.require_subcommand(1);
  app.fallthrough();  // --quiet after the subcommand too
  app.add_flag_function("--quiet,-q", [](std::int64_t) { nasgrasp::SetProgressQuiet(true); },
                        "No progress lines (results and errors are still printed)");
  app.set_version_flag("--version", std::string("nasgrasp ") + nasgrasp::kNasgraspVersion + " (physics_version " +
                                        std::to_string(nasgrasp::kPhysicsVersion) + ", look_version " +
                                        std::to_string(nasgrasp::kLookVersion) + ")");
  nasgrasp::app::RegisterInfoCommand(&app);
  nasgrasp::app::RegisterGraspCommand(&app);
  nasgrasp::app::RegisterRenderCommand(&app);
  nasgrasp::app::RegisterObjectsCommand(&app);
  nasgrasp::app::RegisterModelCommand(&app);
  nasgrasp::app::RegisterDetectCommand(&app);
  nasgrasp::app::RegisterDatasetCommand(&app);
  nasgrasp::app::RegisterTrainCommand(&app);
  nasgrasp::app::RegisterEvalCommand(&app);
  nasgrasp::app::RegisterRunCommand(&app);
  nasgrasp::app::RegisterSearchCommand(&app);
  nasgrasp::app::RegisterProxyStudyCommand(&app);
  nasgrasp::app::RegisterPhysicsCheckCommand(&app);
  nasgrasp::app::RegisterResultsCommand(&app);
  int code = 0;
  try {
    app.parse(argc, argv);
    code = nasgrasp::app::ExitCode();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is bad input, exit 2 as documented
    // (CLI11's own codes, 105-115, would otherwise leak out).
    code = app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "nasgrasp: error: " << e.what() << "\n";
    code = 2;
    nasgrasp::app::AbortMpi(code);
  }
  nasgrasp::app::StopMpi();
  return code;
}
