#pragma once
// The progress line of long work (trials, scenes, training steps, search candidates) on stderr.
// On a terminal it is rewritten in place; redirected to a file it is one plain line each time
// another tenth of the work is done, so a log holds a few lines instead of one line of every
// update joined by carriage returns; `--quiet` turns it off.

#include <string>

namespace nasgrasp {

/// Process-wide: true turns every progress line off (the CLI's --quiet).
void SetProgressQuiet(bool quiet);
bool ProgressQuiet();

class ProgressLine {
 public:
  /// @param total the amount of work (>= 0); @param enabled false prints nothing.
  explicit ProgressLine(int total, bool enabled = true);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// `done` of the total finished; `text` the whole line to show (it names the counts itself).
  void Update(int done, const std::string& text);
  /// Ends the line: the live line gets its newline, the plain log its last line if not shown yet.
  void Finish();

 private:
  int total_;
  bool enabled_, live_;
  int shown_tenths_ = -1;
  bool line_open_ = false, finished_ = false;
  std::string last_text_, printed_text_;
};

}  // namespace nasgrasp
