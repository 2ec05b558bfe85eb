#pragma once
// A long-lived child process spoken to in lines: a shell command started with its stdin and stdout
// on pipes (its stderr into a log file), lines written to it and read back with a deadline. The
// child runs in its own process group, so killing it also ends what its shell started.

#include <sys/types.h>

#include <optional>
#include <string>

namespace nasgrasp {

class ChildProcess {
 public:
  /// Starts `/bin/sh -c command` in `working_dir`; its stderr is appended to `stderr_path`.
  /// @throws std::runtime_error when it cannot be started (the message names the command).
  ChildProcess(const std::string& command, const std::string& working_dir, const std::string& stderr_path);
  ~ChildProcess();  ///< kills the child and reaps it
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes `line` and a newline. False when the child no longer reads (it exited).
  bool WriteLine(const std::string& line);

  enum class ReadStatus { kLine, kTimeout, kClosed };
  /// Reads up to the next newline, waiting at most `timeout_s` in all. kClosed: the child closed
  /// its stdout (it exited or crashed) before a whole line; kTimeout: no whole line in time.
  ReadStatus ReadLine(double timeout_s, std::string* line);

  /// Kills the child's process group (SIGKILL) and reaps it; idempotent.
  void Kill();
  /// How the child ended ("exit status 1", "killed by signal 11"), once it has; nullopt while it
  /// runs. Reaps it when it has ended.
  std::optional<std::string> ExitDescription();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::string buffer_;  // bytes read past the last returned line
  std::optional<std::string> ended_;
};

/// The last `max_lines` non-empty lines of a text file ("" when it cannot be read), joined by " | ".
std::string TailOfFile(const std::string& path, int max_lines);

}  // namespace nasgrasp
