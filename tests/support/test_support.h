#pragma once
// Helpers shared by the tests.

#include <array>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

namespace nasgrasp::testing {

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

/// Runs the built `nasgrasp` binary with `args` (a shell word list).
inline CommandOutput RunNasgrasp(const std::string& args) {
  const std::string command = std::string(NASGRASP_BINARY_DIR) + "/nasgrasp " + args + " 2>&1";
  CommandOutput out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out.text += buffer.data();
  out.exit_code = WEXITSTATUS(pclose(pipe));
  return out;
}

}  // namespace nasgrasp::testing
