#pragma once
// What a run folder shows: summary.json (trials, successes, rate, Wilson 95 % interval, per object
// and per detector), the confusion matrix (objects x outcomes) as CSV and PNG, and report.html;
// and the regression check against a stored baseline (one-sided Fisher exact tests).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/trial_runner.h"

namespace nasgrasp {

struct Wilson {
  double low = 0.0, high = 0.0;
};
/// The Wilson score interval of k successes in n trials at z (1.96 = 95 %).
Wilson WilsonInterval(int k, int n, double z = 1.96);

/// One-sided Fisher exact test: the probability of seeing k1 or fewer successes in n1 trials when
/// both samples (k1 of n1, k2 of n2) share one success rate. Small = sample 1 is worse.
double FisherLowerTail(int k1, int n1, int k2, int n2);

nlohmann::json Summarize(const std::vector<TrialRecord>& records, const std::string& name);

/// summary.json, confusion.csv/.png (one pair per detector when there are several:
/// confusion_<detector>.*), comparison.md (several detectors) and report.html.
void WriteRunOutputs(const std::string& dir, const std::vector<TrialRecord>& records, const std::string& name);

struct CheckResult {
  bool regressed = false;
  std::vector<std::string> lines;  ///< what to print
};
/// Compares a run's summary with a baseline summary.json: overall and per (detector, object),
/// flagging drops with p < alpha (per object: alpha / number of objects, Bonferroni).
CheckResult CheckAgainstBaseline(const nlohmann::json& summary, const nlohmann::json& baseline, double alpha = 0.05);

}  // namespace nasgrasp
