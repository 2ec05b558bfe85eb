#include "runner/runs/results_table.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.h"
#include "common/text_format.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// "collision 3, missed 1": the reasons, most frequent first.
std::string Failures(const nlohmann::json& failures) {
  std::vector<std::pair<int, std::string>> counts;
  for (const auto& [reason, n] : failures.items()) counts.push_back({-n.get<int>(), reason});
  std::sort(counts.begin(), counts.end());
  std::string out;
  for (const auto& [n, reason] : counts) out += (out.empty() ? "" : ", ") + reason + " " + std::to_string(-n);
  return out.empty() ? "-" : out;
}

std::string Rows(const fs::path& file) {
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(ReadWholeFile(file.string()));
    std::vector<std::pair<int, std::string>> order;  // most successes first
    for (const auto& [d, c] : summary.at("per_detector").items()) order.push_back({-c.at("successes").get<int>(), d});
    std::sort(order.begin(), order.end());
    std::string rows;
    for (const auto& [unused, d] : order) {
      const nlohmann::json& c = summary["per_detector"][d];
      // A clutter run's successes are over attempts (GSR); its DR is over the objects placed.
      std::string dr;
      if (summary.contains("clutter")) {
        const nlohmann::json& r = summary["clutter"].at("per_detector").at(d).at("dr");
        dr = " attempts (DR " + std::to_string(r.at("successes").get<int>()) + "/" + std::to_string(r.at("n").get<int>()) +
             " objects)";
      }
      rows += "| `" + file.filename().string() + "` | " + summary.at("name").get<std::string>() + " | " + d + " | " +
              std::to_string(c.at("successes").get<int>()) + "/" + std::to_string(c.at("trials").get<int>()) + dr + " | " +
              FormatFixed(100 * c.at("ci95")[0].get<double>(), 1) + "-" +
              FormatFixed(100 * c.at("ci95")[1].get<double>(), 1) + " % | " + Failures(c.at("failures")) + " |\n";
    }
    return rows;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not a run summary (name, per_detector with successes, trials, ci95, "
                             "failures): " + e.what());
  }
}

// Where the table starts (after the begin marker's line) and ends (at the end marker).
std::pair<std::size_t, std::size_t> Block(const std::string& document, const std::string& path) {
  const std::size_t begin = document.find(kResultsTableBegin);
  const std::size_t end = document.find(kResultsTableEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    throw std::runtime_error(path + ": no results table between '" + kResultsTableBegin + "' and '" +
                             kResultsTableEnd + "'");
  }
  const std::size_t start = document.find('\n', begin);
  return {start == std::string::npos ? end : std::min(end, start + 1), end};
}

}  // namespace

std::string ResultsTable(const std::string& results_dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(results_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  if (files.empty()) throw std::runtime_error(results_dir + ": no baselines (*.json)");
  std::sort(files.begin(), files.end());
  std::string table = "| baseline | experiment | detector | succeeded | 95 % CI | failures |\n|---|---|---|---|---|---|\n";
  for (const auto& f : files) table += Rows(f);
  return table;
}

std::string TableInDocument(const std::string& document, const std::string& path) {
  const auto [start, end] = Block(document, path);
  return document.substr(start, end - start);
}

std::string WithTable(const std::string& document, const std::string& path, const std::string& table) {
  const auto [start, end] = Block(document, path);
  return document.substr(0, start) + table + document.substr(end);
}

}  // namespace nasgrasp
