#pragma once
// What a run folder shows: summary.json (trials, successes, rate, Wilson 95 % interval, per object
// and per detector), the confusion matrix (objects x outcomes) as CSV and PNG, and report.html;
// and the regression check against a stored baseline (one-sided Fisher exact tests).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/statistics.h"
#include "runner/trials/trial_runner.h"

namespace nasgrasp {

nlohmann::json Summarize(const std::vector<TrialRecord>& records, const std::string& name);

/// summary.json, confusion.csv/.png (one pair per detector when there are several:
/// confusion_<detector>.*), comparison.md (several detectors) and report.html (showing the first
/// `max_strips` strips). @throws std::runtime_error naming the file that cannot be written.
void WriteRunOutputs(const std::string& dir, const std::vector<TrialRecord>& records, const std::string& name,
                     int max_strips = 200);

/// The <h2> `title` and the first `max_strips` images of <dir>/strips/ in name order, for a
/// report.html in `dir` ("" without strips).
std::string StripsHtml(const std::string& dir, const std::string& title, int max_strips);

struct CheckResult {
  bool regressed = false;
  std::vector<std::string> lines;  ///< what to print
};
/// Compares a run's summary with a baseline summary.json: overall and per (detector, object),
/// flagging drops with p < alpha (per object: alpha / number of objects, Bonferroni), and the
/// smallest overall drop the run's trial count detects with power 0.8 (DetectableDrop).
CheckResult CheckAgainstBaseline(const nlohmann::json& summary, const nlohmann::json& baseline, double alpha = 0.05);

struct GapResult {
  bool significant = false;        ///< `better` above `worse` overall with p < alpha
  std::vector<std::string> lines;  ///< overall, then per object (p for information only)
};
/// Whether detector `better` succeeded significantly more often than `worse` in one run's summary
/// (the same trials for both): one-sided Fisher exact test, p = P(`worse` doing this badly or worse
/// if both shared one success rate). @throws std::runtime_error naming a detector not in the run.
GapResult CompareDetectors(const nlohmann::json& summary, const std::string& better, const std::string& worse,
                           double alpha = 0.05);

}  // namespace nasgrasp
