#pragma once
// The `nasgrasp` subcommands. Each Register* adds one subcommand to the CLI11 app; the callback it
// installs runs the command and sets the process exit code.

#include <CLI/CLI.hpp>

namespace nasgrasp::app {

/// Exit code of the subcommand that ran (0 = fine, 1 = a check failed, 2 = bad input).
int& ExitCode();

void RegisterInfoCommand(CLI::App* app);
void RegisterGraspCommand(CLI::App* app);
void RegisterRenderCommand(CLI::App* app);
void RegisterObjectsCommand(CLI::App* app);
void RegisterModelCommand(CLI::App* app);
void RegisterDetectCommand(CLI::App* app);
void RegisterDatasetCommand(CLI::App* app);
void RegisterTrainCommand(CLI::App* app);
void RegisterEvalCommand(CLI::App* app);
void RegisterRunCommand(CLI::App* app);
void RegisterSearchCommand(CLI::App* app);
void RegisterProxyStudyCommand(CLI::App* app);
void RegisterPhysicsCheckCommand(CLI::App* app);
void RegisterResultsCommand(CLI::App* app);

}  // namespace nasgrasp::app
