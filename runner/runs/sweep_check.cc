#include "runner/runs/sweep_check.h"

#include <filesystem>
#include <stdexcept>

#include "common/text_format.h"
#include "runner/runs/json_file.h"
#include "runner/runs/run_identity.h"
#include "runner/runs/sweep_run.h"

namespace nasgrasp {
namespace {

nlohmann::json ReadSummary(const std::string& folder) {
  return ReadJsonFile(folder + "/summary.json", "a value's summary (a value of the sweep that did not finish?)");
}

std::string Join(const std::vector<std::string>& values) {
  std::string text;
  for (const auto& v : values) text += (text.empty() ? "" : ", ") + v;
  return "[" + text + "]";
}

}  // namespace

bool IsSweepFolder(const std::string& dir) { return std::filesystem::exists(dir + "/sweep.json"); }

CheckResult CheckSweepAgainstBaseline(const std::string& dir, const std::string& baseline_dir, double alpha,
                                      bool allow_different) {
  const Sweep run = ReadSweepJson(dir);
  const Sweep base = ReadSweepJson(baseline_dir);
  if (run.field != base.field || run.values != base.values) {
    throw std::invalid_argument(baseline_dir + " is a sweep of " + base.field + " over " + Join(base.values) +
                                ", the run in " + dir + " one of " + run.field + " over " + Join(run.values) +
                                ": a sweep is checked against a baseline of the same field and values");
  }
  const auto run_folders = SweepValueFolders(dir, run);
  const auto base_folders = SweepValueFolders(baseline_dir, base);
  const double per_value_alpha = alpha / static_cast<double>(run.values.size());
  CheckResult result;
  result.lines.push_back("sweep of " + run.field + " over " + std::to_string(run.values.size()) +
                         " values, each at alpha " + FormatFixed(per_value_alpha, 4) + " (Bonferroni)");
  for (std::size_t k = 0; k < run_folders.size(); ++k) {
    const nlohmann::json baseline = ReadSummary(base_folders[k]);
    const auto differences = BaselineDifferences(baseline, ReadRunIdentity(run_folders[k]));
    std::string text;
    for (const auto& d : differences) text += "\n  " + d;
    if (!differences.empty() && !allow_different) {
      throw std::invalid_argument(base_folders[k] + " is not a baseline of the run in " + run_folders[k] +
                                  " (baseline -> run):" + text);
    }
    result.lines.push_back(run.field + " = " + run.values[k] + ":" + text);
    const CheckResult value = CheckAgainstBaseline(ReadSummary(run_folders[k]), baseline, per_value_alpha);
    for (const auto& line : value.lines) result.lines.push_back("  " + line);
    result.regressed = result.regressed || value.regressed;
  }
  return result;
}

}  // namespace nasgrasp
