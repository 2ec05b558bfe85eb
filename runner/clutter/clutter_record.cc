#include "runner/clutter/clutter_record.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"

namespace nasgrasp {
namespace {

// The first `n` comma-separated fields of `line`, and the rest after them.
std::vector<std::string> Leading(const std::string& line, std::size_t n, std::string* rest) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (fields.size() < n) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) break;
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  *rest = fields.size() == n ? line.substr(start) : "";
  return fields;
}

int ToInt(const std::string& text, const std::string& where, const char* column) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(where + ": malformed row: column " + column + " = '" + text + "' (expected an integer)");
}

}  // namespace

std::string AttemptCsvHeader() { return "round,step,objects_left,pushed_out," + TrialCsvHeader(); }

std::string AttemptCsvRow(const ClutterAttemptRecord& a) {
  return std::to_string(a.round) + "," + std::to_string(a.step) + "," + std::to_string(a.objects_left) + "," +
         std::to_string(a.pushed_out) + "," + TrialCsvRow(a.trial);
}

ClutterAttemptRecord ParseAttemptCsvRow(const std::string& line, const std::string& where) {
  std::string rest;
  const auto f = Leading(line, 4, &rest);
  if (f.size() != 4) throw std::runtime_error(where + ": malformed attempt row: fewer than 4 leading fields");
  ClutterAttemptRecord a;
  a.round = ToInt(f[0], where, "round");
  a.step = ToInt(f[1], where, "step");
  a.objects_left = ToInt(f[2], where, "objects_left");
  a.pushed_out = ToInt(f[3], where, "pushed_out");
  a.trial = ParseTrialCsvRow(rest, where);
  return a;
}

std::string RoundCsvHeader() { return "index,detector,seed_index,round,seed,placed,cleared,attempts,ended,round_s"; }

std::string RoundCsvRow(const ClutterRoundRecord& r) {
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), "%.3f", r.round_s);
  return std::to_string(r.index) + "," + r.detector + "," + std::to_string(r.seed_index) + "," +
         std::to_string(r.round) + "," + std::to_string(r.seed) + "," + std::to_string(r.placed) + "," +
         std::to_string(r.cleared) + "," + std::to_string(r.attempts) + "," + r.ended + "," + seconds;
}

ClutterRoundRecord ParseRoundCsvRow(const std::string& line, const std::string& where) {
  std::string last;
  const auto f = Leading(line, 9, &last);
  if (f.size() != 9 || last.empty()) throw std::runtime_error(where + ": malformed round row: expected 10 fields");
  ClutterRoundRecord r;
  r.index = ToInt(f[0], where, "index");
  r.detector = f[1];
  r.seed_index = ToInt(f[2], where, "seed_index");
  r.round = ToInt(f[3], where, "round");
  try {
    r.seed = std::stoull(f[4]);
    r.round_s = std::stod(last);
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": malformed round row: column seed or round_s is not a number");
  }
  r.placed = ToInt(f[5], where, "placed");
  r.cleared = ToInt(f[6], where, "cleared");
  r.attempts = ToInt(f[7], where, "attempts");
  r.ended = f[8];
  const auto& ends = RoundEndNames();
  if (std::find(ends.begin(), ends.end(), r.ended) == ends.end()) {
    throw std::runtime_error(where + ": malformed round row: column ended = '" + r.ended +
                             "' (valid: cleared, no_grasp, failures, attempts, unstable)");
  }
  return r;
}

void ReadAttemptRows(const std::string& path, std::map<std::pair<int, int>, ClutterAttemptRecord>* rows) {
  ForEachCompleteLine(path, [&](const std::string& line, int number) {
    if (line.rfind("round,", 0) == 0) return;
    ClutterAttemptRecord a = ParseAttemptCsvRow(line, path + ":" + std::to_string(number));
    rows->emplace(std::make_pair(a.round, a.step), std::move(a));
  });
}

void ReadRoundRows(const std::string& path, std::map<int, ClutterRoundRecord>* rows) {
  ForEachCompleteLine(path, [&](const std::string& line, int number) {
    if (line.rfind("index,", 0) == 0) return;
    ClutterRoundRecord r = ParseRoundCsvRow(line, path + ":" + std::to_string(number));
    rows->emplace(r.index, std::move(r));
  });
}

void WriteAttemptsCsv(const std::string& path, const std::vector<ClutterAttemptRecord>& rows) {
  std::string text = AttemptCsvHeader() + "\n";
  for (const auto& a : rows) text += AttemptCsvRow(a) + "\n";
  WriteFileAtomically(path, text);
}

void WriteRoundsCsv(const std::string& path, const std::vector<ClutterRoundRecord>& rows) {
  std::string text = RoundCsvHeader() + "\n";
  for (const auto& r : rows) text += RoundCsvRow(r) + "\n";
  WriteFileAtomically(path, text);
}

}  // namespace nasgrasp
