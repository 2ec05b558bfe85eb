#include "common/worker_processes.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

namespace nasgrasp {

bool RunInWorkerProcesses(int workers, const std::function<void(int)>& work, const std::function<void()>& poll,
                          int poll_ms) {
  std::vector<pid_t> children;
  const pid_t parent = getpid();
  for (int k = 0; k < workers; ++k) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      // A killed parent takes its workers with it: no orphan goes on appending to the run's files
      // (or holding its lock) while a resumed run starts.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(1);
      try {
        work(k);
        std::fflush(nullptr);
        _exit(0);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "\nworker %d: %s\n", k, e.what());
        _exit(1);
      }
    }
    children.push_back(pid);
  }
  int running = static_cast<int>(children.size());
  bool ok = true;
  while (running > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
    for (auto& pid : children) {
      int status = 0;
      if (pid > 0 && waitpid(pid, &status, WNOHANG) == pid) {
        ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        pid = 0;
        --running;
      }
    }
    if (poll) poll();
  }
  return ok;
}

std::string FormatDuration(double seconds) {
  char text[32];
  const int s = seconds > 0 ? static_cast<int>(seconds) : 0;
  if (s >= 3600) std::snprintf(text, sizeof(text), "%dh%02dm", s / 3600, s / 60 % 60);
  else std::snprintf(text, sizeof(text), "%dm%02ds", s / 60, s % 60);
  return text;
}

}  // namespace nasgrasp
