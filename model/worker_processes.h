#pragma once
// Work spread over forked worker processes (each with its own worlds, renderers and networks),
// with the parent polling progress: the one implementation behind the dataset generator, batch
// experiments and the architecture search. Also appending a line durably, replacing a file
// atomically, and "left 3m05s".

#include <cstdio>
#include <functional>
#include <string>

namespace nasgrasp {

/// Forks `workers` processes running work(k) for k = 0..workers-1 (a throw is reported on stderr
/// and fails that worker) and calls poll() every `poll_ms` in the parent until all have exited.
/// @returns true when every worker exited cleanly.
bool RunInWorkerProcesses(int workers, const std::function<void(int)>& work,
                          const std::function<void()>& poll, int poll_ms = 1000);

/// Appends `line` (with its newline) to an open file and forces it to disk: a kill at any moment
/// leaves whole lines only (and at most one cut-off last line, which readers drop).
void AppendDurably(std::FILE* file, const std::string& line);

/// Writes `text` to path.tmp and renames it over `path`: readers see the old file or the new one.
/// @throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// "42m05s" or "1h07m".
std::string FormatDuration(double seconds);

}  // namespace nasgrasp
