#pragma once
// Work spread over forked worker processes (each with its own worlds, renderers and networks),
// with the parent polling progress: the one implementation behind the dataset generator, batch
// experiments and the architecture search. Also "left 3m05s" for their progress lines.

#include <functional>
#include <string>

namespace nasgrasp {

/// Forks `workers` processes running work(k) for k = 0..workers-1 (a throw is reported on stderr
/// and fails that worker) and calls poll() every `poll_ms` in the parent until all have exited.
/// Workers die with the parent (a SIGKILL of the parent leaves no orphans).
/// @returns true when every worker exited cleanly.
bool RunInWorkerProcesses(int workers, const std::function<void(int)>& work,
                          const std::function<void()>& poll, int poll_ms = 1000);

/// "42m05s" or "1h07m".
std::string FormatDuration(double seconds);

}  // namespace nasgrasp
