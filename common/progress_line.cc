#include "common/progress_line.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>

namespace nasgrasp {
namespace {
std::atomic<bool> quiet{false};
}  // namespace

void SetProgressQuiet(bool value) { quiet = value; }
bool ProgressQuiet() { return quiet; }

ProgressLine::ProgressLine(int total, bool enabled)
    : total_(total), enabled_(enabled && !ProgressQuiet()), live_(isatty(STDERR_FILENO) == 1) {}

ProgressLine::~ProgressLine() { Finish(); }

void ProgressLine::Update(int done, const std::string& text) {
  if (!enabled_ || finished_) return;
  last_text_ = text;
  if (live_) {
    std::fprintf(stderr, "\r%s   ", text.c_str());
    std::fflush(stderr);
    line_open_ = true;
    return;
  }
  // Plain lines: the first update, then each new tenth of the total.
  const int tenths = total_ > 0 ? static_cast<int>(10LL * done / total_) : 10;
  if (tenths <= shown_tenths_) return;
  shown_tenths_ = tenths;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  printed_text_ = text;
}

void ProgressLine::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (live_) {
    if (line_open_) std::fprintf(stderr, "\n");
  } else if (!last_text_.empty() && last_text_ != printed_text_) {
    std::fprintf(stderr, "%s\n", last_text_.c_str());  // the final state, when no tenth showed it
  }
  std::fflush(stderr);
}

}  // namespace nasgrasp
