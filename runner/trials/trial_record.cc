#include "runner/trials/trial_record.h"

#include <cstdio>
#include <functional>
#include <stdexcept>

#include "common/atomic_file.h"

namespace nasgrasp {
namespace {

struct Column {
  const char* name;
  std::function<std::string(const TrialRecord&)> write;
  std::function<void(const std::string&, TrialRecord*)> read;
};

std::string Format(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

// A column of a double member reached through `get`, printed with `format`.
Column Number(const char* name, const char* format, double* (*get)(TrialRecord*)) {
  return {name, [=](const TrialRecord& r) { return Format(format, *get(const_cast<TrialRecord*>(&r))); },
          [=](const std::string& text, TrialRecord* r) { *get(r) = std::stod(text); }};
}

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns{
      {"index", [](const TrialRecord& r) { return std::to_string(r.index); },
       [](const std::string& t, TrialRecord* r) { r->index = std::stoi(t); }},
      {"seed", [](const TrialRecord& r) { return std::to_string(r.seed); },
       [](const std::string& t, TrialRecord* r) { r->seed = std::stoull(t); }},
      {"detector", [](const TrialRecord& r) { return r.detector; },
       [](const std::string& t, TrialRecord* r) { r->detector = t; }},
      {"object", [](const TrialRecord& r) { return r.object; },
       [](const std::string& t, TrialRecord* r) { r->object = t; }},
      Number("x", "%.4f", [](TrialRecord* r) { return &r->x; }),
      Number("y", "%.4f", [](TrialRecord* r) { return &r->y; }),
      Number("yaw", "%.4f", [](TrialRecord* r) { return &r->yaw; }),
      {"detected", [](const TrialRecord& r) { return std::string(r.detected ? "1" : "0"); },
       [](const std::string& t, TrialRecord* r) { r->detected = t == "1"; }},
      Number("u", "%.2f", [](TrialRecord* r) { return &r->grasp.u; }),
      Number("v", "%.2f", [](TrialRecord* r) { return &r->grasp.v; }),
      Number("angle_rad", "%.4f", [](TrialRecord* r) { return &r->grasp.angle_rad; }),
      Number("opening_px", "%.2f", [](TrialRecord* r) { return &r->grasp.opening_px; }),
      Number("grasp_x", "%.4f", [](TrialRecord* r) { return &r->command.p_WT.x(); }),
      Number("grasp_y", "%.4f", [](TrialRecord* r) { return &r->command.p_WT.y(); }),
      Number("grasp_z", "%.4f", [](TrialRecord* r) { return &r->command.p_WT.z(); }),
      Number("grasp_yaw", "%.4f", [](TrialRecord* r) { return &r->command.yaw; }),
      Number("width_m", "%.4f", [](TrialRecord* r) { return &r->command.width_m; }),
      {"outcome", [](const TrialRecord& r) { return std::string(r.success ? "success" : "failure"); },
       [](const std::string& t, TrialRecord* r) {
         if (t != "success" && t != "failure") throw std::invalid_argument("expected success or failure");
         r->success = t == "success";
       }},
      {"reason", [](const TrialRecord& r) { return ReasonName(r.reason); },
       [](const std::string& t, TrialRecord* r) { r->reason = ParseReason(t); }},
      Number("lift_m", "%.4f", [](TrialRecord* r) { return &r->lift_m; }),
      Number("peak_force_n", "%.2f", [](TrialRecord* r) { return &r->peak_force_n; }),
      Number("detect_s", "%.4f", [](TrialRecord* r) { return &r->detect_s; }),
      Number("trial_s", "%.3f", [](TrialRecord* r) { return &r->trial_s; }),
      Number("score", "%.4f", [](TrialRecord* r) { return &r->grasp.quality; }),
      {"detail",
       [](const TrialRecord& r) {
         std::string detail = r.detail;
         for (char& c : detail) {
           if (c == ',' || c == '\n' || c == '\r') c = ';';
         }
         return detail;
       },
       [](const std::string& t, TrialRecord* r) { r->detail = t; }},
  };
  return columns;
}

// The first `fields - 1` comma-separated fields, then the rest of the line (the detail).
std::vector<std::string> SplitCsv(const std::string& line, std::size_t fields) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() + 1 < fields) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) break;
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  out.push_back(line.substr(start));
  return out;
}

}  // namespace

std::string TrialCsvHeader() {
  std::string header;
  for (const auto& c : Columns()) header += (header.empty() ? "" : ",") + std::string(c.name);
  return header;
}

void WriteTrialsCsv(const std::string& path, const std::vector<TrialRecord>& records) {
  std::string text = TrialCsvHeader() + "\n";
  for (const auto& r : records) text += TrialCsvRow(r) + "\n";
  WriteFileAtomically(path, text);
}

std::string TrialCsvRow(const TrialRecord& record) {
  std::string row;
  for (const auto& c : Columns()) row += (row.empty() ? "" : ",") + c.write(record);
  return row;
}

TrialRecord ParseTrialCsvRow(const std::string& line, const std::string& where) {
  const auto& columns = Columns();
  const auto fields = SplitCsv(line, columns.size());
  if (fields.size() != columns.size()) {
    throw std::runtime_error(where + ": expected " + std::to_string(columns.size()) + " fields, got " +
                             std::to_string(fields.size()));
  }
  TrialRecord r;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    try {
      columns[i].read(fields[i], &r);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": malformed trial row: column " + columns[i].name + " = '" + fields[i] +
                               "' (" + e.what() + ")");
    }
  }
  return r;
}

void ReadTrialRows(const std::string& path, std::map<int, TrialRecord>* rows) {
  ForEachCompleteLine(path, [&](const std::string& line, int line_number) {
    if (line.rfind(TrialCsvHeader(), 0) == 0) return;
    TrialRecord r = ParseTrialCsvRow(line, path + ":" + std::to_string(line_number));
    rows->emplace(r.index, std::move(r));
  });
}

}  // namespace nasgrasp
