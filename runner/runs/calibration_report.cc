#include "runner/runs/calibration_report.h"

#include <cmath>
#include <sstream>

#include "common/calibration.h"
#include "common/text_format.h"
#include "model/line_plot.h"

namespace nasgrasp {
namespace {

std::vector<ScoredOutcome> Scored(const std::vector<TrialRecord>& trials) {
  std::vector<ScoredOutcome> out;
  for (const auto& r : trials) {
    if (r.detected && r.reason != FailureReason::kNoGrasp && std::isfinite(r.grasp.quality)) {
      out.push_back({r.grasp.quality, r.success});
    }
  }
  return out;
}

nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string Figure(const nlohmann::json& v, int decimals) {
  return v.is_number() ? FormatFixed(v.get<double>(), decimals) : std::string("-");
}

}  // namespace

nlohmann::json CalibrationJson(const std::vector<TrialRecord>& trials) {
  const Calibration c = Calibrate(Scored(trials));
  nlohmann::json j = {{"scored_trials", c.trials}, {"ece", NumberOrNull(c.ece)}, {"auroc", NumberOrNull(c.auroc)}};
  j["bins"] = nlohmann::json::array();
  for (const auto& b : c.bins) {
    j["bins"].push_back({{"low", b.low}, {"high", b.high}, {"trials", b.count}, {"successes", b.successes},
                         {"mean_score", b.mean_score}});
  }
  j["selective"] = nlohmann::json::array();
  for (const auto& s : c.selective) j["selective"].push_back({{"skipped", s.skipped}, {"success_rate", s.success_rate}});
  return j;
}

std::string WriteReliabilityDiagram(const std::string& dir, const std::string& detector,
                                    const std::vector<TrialRecord>& trials) {
  const Calibration c = Calibrate(Scored(trials));
  if (c.trials == 0) return "";
  PlotSeries ideal("calibrated"), observed("per score bin"), kept("skip the lowest");
  ideal.x = {0.0, 1.0};
  ideal.y = {0.0, 1.0};
  ideal.rgb[0] = ideal.rgb[1] = ideal.rgb[2] = 150;
  observed.points = true;
  for (const auto& b : c.bins) {
    if (b.count == 0) continue;
    observed.x.push_back(b.mean_score);
    observed.y.push_back(static_cast<double>(b.successes) / b.count);
  }
  kept.rgb[0] = 214;
  kept.rgb[1] = 39;
  kept.rgb[2] = 40;
  for (const auto& s : c.selective) {
    kept.x.push_back(s.skipped);
    kept.y.push_back(s.success_rate);
  }
  PlotConfig config;
  config.title = detector + ": ECE " + (std::isfinite(c.ece) ? FormatFixed(c.ece, 3) : "-") + ", AUROC " +
                 (std::isfinite(c.auroc) ? FormatFixed(c.auroc, 3) : "-") + " (" + std::to_string(c.trials) +
                 " scored trials)";
  config.x_label = "score (points); share of trials skipped (red line)";
  config.y_label = "success rate";
  const std::string name = "calibration_" + detector + ".png";
  WritePlot(dir + "/" + name, {ideal, observed, kept}, config);
  return name;
}

std::string CalibrationHtml(const nlohmann::json& summary, const std::vector<std::string>& images) {
  std::ostringstream html;
  html << "<h2>Does the score predict success?</h2>\n<table><tr><th>detector</th><th>scored trials</th><th>ECE</th>"
          "<th>AUROC</th><th>success, lowest 20 % skipped</th></tr>\n";
  for (const auto& [d, det] : summary["per_detector"].items()) {
    const nlohmann::json& c = det["calibration"];
    const nlohmann::json& skip20 = c["selective"].size() > 2 ? c["selective"][2]["success_rate"] : nlohmann::json();
    html << "<tr><td>" << d << "</td><td>" << c["scored_trials"].get<int>() << "</td><td>" << Figure(c["ece"], 3)
         << "</td><td>" << Figure(c["auroc"], 3) << "</td><td>" << Figure(skip20, 3) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (const auto& f : images) html << "<p><img src=\"" << f << "\"></p>\n";
  return html.str();
}

}  // namespace nasgrasp
