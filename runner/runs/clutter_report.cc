// What a clutter run folder shows (runner/runs/clutter_run.h): summary.json with GSR and DR, and
// report.html with the table per detector, the failures by reason and the round strips.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/statistics.h"
#include "common/text_format.h"
#include "runner/runs/clutter_run.h"
#include "runner/runs/report.h"
#include "runner/runs/run_identity.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

struct DetectorTally {
  int rounds = 0, placed = 0, cleared = 0, attempts = 0;
  double round_s = 0.0;
  std::map<int, std::pair<int, int>> gsr_by_seed, dr_by_seed;  ///< seed index -> (successes, n)
  std::map<std::string, int> ended, failures;
};

// Mean and sample standard deviation of k/n over seeds (std 0 for one seed).
std::pair<double, double> SeedMeanStd(const std::map<int, std::pair<int, int>>& by_seed) {
  std::vector<double> rates;
  for (const auto& [s, kn] : by_seed) {
    if (kn.second > 0) rates.push_back(static_cast<double>(kn.first) / kn.second);
  }
  if (rates.empty()) return {0.0, 0.0};
  double mean = 0.0, var = 0.0;
  for (double r : rates) mean += r / rates.size();
  for (double r : rates) var += (r - mean) * (r - mean);
  return {mean, rates.size() > 1 ? std::sqrt(var / (rates.size() - 1)) : 0.0};
}

nlohmann::json RateJson(int k, int n) {
  const Wilson w = WilsonInterval(k, n);
  return {{"successes", k}, {"n", n}, {"rate", n > 0 ? static_cast<double>(k) / n : 0.0}, {"ci95", {w.low, w.high}}};
}

std::string Percent(double rate) { return FormatFixed(100.0 * rate, 1) + "%"; }

// The strips of the rounds that hold a failure of each of the three commonest reasons.
std::string FailureStripsHtml(const ClutterRun& run, const fs::path& dir) {
  std::map<std::string, int> count;
  std::map<std::string, std::vector<int>> rounds_of;
  for (const auto& a : run.attempts) {
    if (!a.trial.detected || a.trial.success) continue;
    const std::string reason = ReasonName(a.trial.reason);
    ++count[reason];
    auto& list = rounds_of[reason];
    if (std::find(list.begin(), list.end(), a.round) == list.end()) list.push_back(a.round);
  }
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [reason, n] : count) ranked.push_back({-n, reason});
  std::sort(ranked.begin(), ranked.end());
  std::ostringstream html;
  html << "<h2>Failed attempts by reason</h2>\n<table><tr><th>reason</th><th>attempts</th></tr>\n";
  for (const auto& [n, reason] : ranked) html << "<tr><td>" << reason << "</td><td>" << -n << "</td></tr>\n";
  html << "</table>\n";
  for (std::size_t k = 0; k < ranked.size() && k < 3; ++k) {
    const std::string& reason = ranked[k].second;
    html << "<h3>" << reason << "</h3>\n";
    int shown = 0;
    for (const int round : rounds_of[reason]) {
      char name[64];
      std::snprintf(name, sizeof(name), "strips/round_%05d.png", round);
      if (!fs::exists(dir / name) || shown >= 3) continue;
      html << "<p><img src=\"" << name << "\" loading=\"lazy\"></p>\n";
      ++shown;
    }
  }
  return html.str();
}

}  // namespace

std::vector<TrialRecord> AttemptTrials(const ClutterRun& run, const std::string& scenario) {
  std::vector<TrialRecord> trials;
  for (const auto& a : run.attempts) {
    if (!a.trial.detected) continue;  // a round that found no grasp ends without an attempt
    TrialRecord r = a.trial;
    r.object = scenario;
    trials.push_back(r);
  }
  return trials;
}

nlohmann::json SummarizeClutter(const ClutterRun& run, const std::string& name, const std::string& scenario) {
  nlohmann::json j = Summarize(AttemptTrials(run, scenario), name);
  std::vector<std::string> order;
  std::map<std::string, DetectorTally> tally;
  for (const auto& r : run.rounds) {
    if (!tally.count(r.detector)) order.push_back(r.detector);
    DetectorTally& t = tally[r.detector];
    ++t.rounds;
    t.placed += r.placed;
    t.cleared += r.cleared;
    t.attempts += r.attempts;
    t.round_s += r.round_s;
    t.gsr_by_seed[r.seed_index].first += r.cleared;
    t.gsr_by_seed[r.seed_index].second += r.attempts;
    t.dr_by_seed[r.seed_index].first += r.cleared;
    t.dr_by_seed[r.seed_index].second += r.placed;
    ++t.ended[r.ended];
  }
  for (const auto& a : run.attempts) {
    if (a.trial.detected && !a.trial.success) ++tally[a.trial.detector].failures[ReasonName(a.trial.reason)];
  }
  nlohmann::json c{{"scenario", scenario}, {"per_detector", nlohmann::json::object()}};
  for (const auto& d : order) {
    const DetectorTally& t = tally[d];
    const auto [gsr_mean, gsr_std] = SeedMeanStd(t.gsr_by_seed);
    const auto [dr_mean, dr_std] = SeedMeanStd(t.dr_by_seed);
    nlohmann::json& e = c["per_detector"][d];
    e["rounds"] = t.rounds;
    e["placed"] = t.placed;
    e["cleared"] = t.cleared;
    e["attempts"] = t.attempts;
    e["gsr"] = RateJson(t.cleared, t.attempts);
    e["dr"] = RateJson(t.cleared, t.placed);
    e["seeds"] = static_cast<int>(t.gsr_by_seed.size());
    e["gsr_mean"] = gsr_mean;
    e["gsr_std"] = gsr_std;
    e["dr_mean"] = dr_mean;
    e["dr_std"] = dr_std;
    e["ended"] = t.ended;
    e["failures"] = t.failures;
    e["mean_round_s"] = t.rounds > 0 ? t.round_s / t.rounds : 0.0;
  }
  j["clutter"] = c;
  return j;
}

void WriteClutterOutputs(const std::string& dir_text, const ClutterRun& run, const std::string& name,
                         const std::string& scenario, int max_strips) {
  const fs::path dir = dir_text;
  nlohmann::json summary = SummarizeClutter(run, name, scenario);
  if (fs::exists(dir / "experiment.yaml") && fs::exists(dir / "provenance.json")) {
    summary["identity"] = IdentityJson(ReadRunIdentity(dir.string()));
  }
  WriteFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>" << name
       << "</title><style>body{font-family:sans-serif;margin:2em}td,th{padding:2px 10px;text-align:right}"
          "img{max-width:100%}</style></head><body>\n<h1>"
       << name << " (clutter removal, " << scenario << ")</h1>\n"
       << "<p>GSR: successful grasps / attempts; DR: objects removed / objects placed; 95% Wilson intervals.</p>\n"
       << "<table><tr><th>detector</th><th>rounds</th><th>GSR</th><th>GSR 95%</th><th>DR</th><th>DR 95%</th>"
          "<th>placed</th><th>cleared</th><th>attempts</th><th>s/round</th></tr>\n";
  for (const auto& [d, c] : summary["clutter"]["per_detector"].items()) {
    const auto &g = c["gsr"], &r = c["dr"];
    html << "<tr><td>" << d << "</td><td>" << c["rounds"].get<int>() << "</td><td>" << Percent(g["rate"]) << "</td><td>"
         << Percent(g["ci95"][0]) << " - " << Percent(g["ci95"][1]) << "</td><td>" << Percent(r["rate"]) << "</td><td>"
         << Percent(r["ci95"][0]) << " - " << Percent(r["ci95"][1]) << "</td><td>" << c["placed"].get<int>()
         << "</td><td>" << c["cleared"].get<int>() << "</td><td>" << c["attempts"].get<int>() << "</td><td>"
         << FormatFixed(c["mean_round_s"].get<double>(), 2) << "</td></tr>\n";
  }
  html << "</table>\n" << FailureStripsHtml(run, dir);
  html << StripsHtml(dir.string(), "Rounds (one frame per attempt, the executed grasp drawn)", max_strips);
  html << "<p>Files: rounds.csv, attempts.csv, summary.json, experiment.yaml, log.txt.</p></body></html>\n";
  WriteFileAtomically((dir / "report.html").string(), html.str());
}

}  // namespace nasgrasp
