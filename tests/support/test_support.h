#pragma once
// Helpers shared by the tests.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace nasgrasp::testing {

/// A new, empty folder for the running test, TMP/<prefix><test name>: ctest runs the tests as
/// parallel processes, so each needs its own.
inline std::filesystem::path FreshTestFolder(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A file's whole content, byte for byte ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The JSON a command printed: from its first '[' or '{' on (progress or notes may come first).
inline nlohmann::json JsonIn(const std::string& text) {
  const auto start = text.find_first_of("[{");
  return nlohmann::json::parse(text.substr(start == std::string::npos ? 0 : start));
}

/// The message of the exception `f` throws; "" when it throws none.
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct CommandOutput {
  int exit_code = -1;
  std::string text;  ///< stdout and stderr together
};

/// Runs a shell command; its exit code and its stdout and stderr together.
inline CommandOutput RunShell(const std::string& command) {
  CommandOutput out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out.text += buffer.data();
  out.exit_code = WEXITSTATUS(pclose(pipe));
  return out;
}

/// Runs the built `nasgrasp` binary with `args` (a shell word list).
inline CommandOutput RunNasgrasp(const std::string& args) {
  return RunShell(std::string(NASGRASP_BINARY_DIR) + "/nasgrasp " + args);
}

/// The same under `mpirun -np RANKS` (allowed as root, more ranks than cores allowed).
inline CommandOutput RunNasgraspUnderMpirun(int ranks, const std::string& args) {
  return RunShell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " +
                  std::to_string(ranks) + " " + std::string(NASGRASP_BINARY_DIR) + "/nasgrasp " + args);
}

/// Debian's Python (the examples' interpreter) when it can import torch, numpy and cv2; "" when
/// not (the tests that need it skip, saying so).
inline std::string PythonWithTorch() {
  static const std::string python = [] {
    const std::string p = "/usr/bin/python3";
    return RunShell(p + " -c 'import torch, numpy, cv2'").exit_code == 0 ? p : std::string();
  }();
  return python;
}

/// Debian's Python when it can import numpy and cv2 (what examples/antipodal_detector.py needs);
/// "" when not.
inline std::string PythonWithNumpyAndCv() {
  static const std::string python = [] {
    const std::string p = "/usr/bin/python3";
    return RunShell(p + " -c 'import numpy, cv2'").exit_code == 0 ? p : std::string();
  }();
  return python;
}

/// Runs examples/export_networks.py --test-networks into `dir`: grconvnet_style, ggcnn_random
/// and, when ../shared has the weights, ggcnn_cornell. The script's output when it fails, else "".
inline std::string ExportExampleNetworks(const std::string& dir) {
  const CommandOutput out = RunShell(PythonWithTorch() + " " + NASGRASP_SOURCE_ROOT +
                                     "/examples/export_networks.py --test-networks --out " + dir);
  return out.exit_code == 0 ? "" : out.text;
}

/// `nasgrasp dataset generate` of six scenes with few candidates each (seed 5) into `dir`, freshly:
/// enough for a 3-fold image split. The command's output when it fails, else "".
inline std::string GenerateTinyDataset(const std::string& dir) {
  const CommandOutput out = RunNasgrasp("dataset generate --out " + dir + " --scenes 6 --seed 5 --candidates 12 --jobs 2");
  return out.exit_code == 0 ? "" : out.text;
}

}  // namespace nasgrasp::testing
