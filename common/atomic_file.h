#pragma once
// Files that are either complete or absent: whole-file writes go to a temporary beside the target
// and are renamed over it after an fsync, and append-only logs get whole lines forced to disk.
// Every failure (a full disk included) throws, naming the file.

#include <cstdio>
#include <functional>
#include <string>

namespace nasgrasp {

/// Calls write(tmp) to fill a temporary file beside `path` (same extension, so image encoders
/// that pick the format from the name still work), checks it, fsyncs it and renames it over
/// `path`: readers see the old file or the new one, never a part. `write` returns false or
/// throws on failure. @throws std::runtime_error naming `path`; the temporary is removed.
void WriteAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write);

/// WriteAtomically for a text. @throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// Appends `line` (with its newline) to an open file and forces it to disk: a kill at any moment
/// leaves whole lines only (and at most one cut-off last line, which ReadCompleteLines drops).
/// @throws std::runtime_error naming `what` when the write fails (a full disk).
void AppendDurably(std::FILE* file, const std::string& line, const std::string& what);

/// The whole text of a file ("" when it does not exist). @throws std::runtime_error when it
/// exists and cannot be read.
std::string ReadWholeFile(const std::string& path);

/// The lines of an append-only log that end in a newline (a line cut off by a kill is dropped);
/// empty lines are skipped. Calls f(line, line_number) for each, numbers from 1.
void ForEachCompleteLine(const std::string& path, const std::function<void(const std::string&, int)>& f);

/// The complete lines of a resumable job's log: `dir/log_name` (written by one process), then
/// every file of `dir/parts/` (one per MPI rank). Calls f(line) for each; whatever f throws is
/// rethrown as std::runtime_error naming the file and line ("FILE:LINE: malformed record: ...").
void ForEachLogRecord(const std::string& dir, const std::string& log_name, const std::function<void(const std::string&)>& f);

}  // namespace nasgrasp
