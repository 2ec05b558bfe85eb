#include "runner/runs/report.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/statistics.h"
#include "common/text_format.h"
#include "runner/runs/calibration_report.h"
#include "runner/runs/run_identity.h"
#include "sim/robot/grasp_outcome.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

struct Counts {
  int trials = 0, successes = 0;
  std::map<std::string, int> reasons;  ///< failures by reason
};

// Outcome columns: success, then every failure reason in the enum's order.
std::vector<std::string> OutcomeColumns() {
  std::vector<std::string> columns{"success"};
  for (const auto& name : ReasonNames()) {
    if (name != "none") columns.push_back(name);
  }
  return columns;
}

std::vector<std::string> Detectors(const std::vector<TrialRecord>& records) {
  std::vector<std::string> names;
  for (const auto& r : records) {
    if (std::find(names.begin(), names.end(), r.detector) == names.end()) names.push_back(r.detector);
  }
  return names;
}

std::vector<std::string> Objects(const std::vector<TrialRecord>& records) {
  std::vector<std::string> names;
  for (const auto& r : records) {
    if (std::find(names.begin(), names.end(), r.object) == names.end()) names.push_back(r.object);
  }
  return names;
}

nlohmann::json CountsJson(const Counts& c) {
  const Wilson w = WilsonInterval(c.successes, c.trials);
  nlohmann::json j{{"trials", c.trials}, {"successes", c.successes},
                   {"rate", c.trials > 0 ? static_cast<double>(c.successes) / c.trials : 0.0},
                   {"ci95", {w.low, w.high}}};
  j["failures"] = nlohmann::json::object();
  for (const auto& [reason, n] : c.reasons) j["failures"][reason] = n;
  return j;
}

void Add(Counts* c, const TrialRecord& r) {
  ++c->trials;
  c->successes += r.success;
  if (!r.success) ++c->reasons[ReasonName(r.reason)];
}

void WriteConfusion(const fs::path& dir, const std::string& stem, const std::vector<TrialRecord>& records,
                    const std::string& title) {
  const auto objects = Objects(records);
  const auto columns = OutcomeColumns();
  std::map<std::string, Counts> by_object;
  for (const auto& r : records) Add(&by_object[r.object], r);
  std::ostringstream csv;
  csv << "object,trials";
  for (const auto& c : columns) csv << "," << c;
  csv << ",success_rate\n";
  for (const auto& o : objects) {
    const Counts& c = by_object[o];
    csv << o << "," << c.trials << "," << c.successes;
    for (std::size_t k = 1; k < columns.size(); ++k) {
      const auto f = c.reasons.find(columns[k]);
      csv << "," << (f == c.reasons.end() ? 0 : f->second);
    }
    csv << "," << (c.trials ? static_cast<double>(c.successes) / c.trials : 0.0) << "\n";
  }
  WriteFileAtomically((dir / (stem + ".csv")).string(), csv.str());
  // PNG: objects x outcomes, cells shaded by their share of the row, with counts.
  const int cell_w = 78, cell_h = 30, left = 150, top = 70;
  const int W = left + cell_w * static_cast<int>(columns.size()) + 100, H = top + cell_h * static_cast<int>(objects.size()) + 20;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar black(0, 0, 0);
  cv::putText(img, title, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    // Alternate rows, so long names ("unreachable" beside "collision") do not run into each other.
    const int row = (k % 2 == 0) ? top - 24 : top - 8;
    cv::putText(img, columns[k], {left + static_cast<int>(k) * cell_w + 4, row}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                black, 1, cv::LINE_AA);
  }
  cv::putText(img, "success/trials", {left + static_cast<int>(columns.size()) * cell_w + 4, top - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Counts& c = by_object[objects[i]];
    const int y = top + static_cast<int>(i) * cell_h;
    cv::putText(img, objects[i], {8, y + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const int n = k == 0 ? c.successes : (c.reasons.count(columns[k]) ? c.reasons.at(columns[k]) : 0);
      const double share = c.trials ? static_cast<double>(n) / c.trials : 0.0;
      const cv::Scalar colour = k == 0 ? cv::Scalar(255 - 155 * share, 255 - 55 * share, 255 - 155 * share)
                                       : cv::Scalar(255 - 155 * share, 255 - 155 * share, 255 - 25 * share);
      const cv::Rect cell(left + static_cast<int>(k) * cell_w, y, cell_w - 2, cell_h - 2);
      cv::rectangle(img, cell, colour, cv::FILLED);
      if (n > 0) {
        cv::putText(img, std::to_string(n), {cell.x + cell_w / 2 - 8, y + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
                    cv::LINE_AA);
      }
    }
    cv::putText(img, std::to_string(c.successes) + "/" + std::to_string(c.trials),
                {left + static_cast<int>(columns.size()) * cell_w + 10, y + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black,
                1, cv::LINE_AA);
  }
  const std::string png = (dir / (stem + ".png")).string();
  WriteAtomically(png, [&](const std::string& tmp) { return cv::imwrite(tmp, img); });
}

std::string Percent(double rate) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f%%", 100 * rate);
  return text;
}

// The line both checks print for two summary entries, "what  k1/n1 vs[ baseline] k2/n2  p = ...",
// and its p: the one-sided Fisher test that `first`'s rate is below `second`'s (`first_below`)
// or above it.
std::pair<std::string, double> CountsLine(const std::string& what, const nlohmann::json& first,
                                          const nlohmann::json& second, const char* versus, bool first_below) {
  const int k1 = first["successes"], n1 = first["trials"], k2 = second["successes"], n2 = second["trials"];
  const double p = first_below ? FisherLowerTail(k1, n1, k2, n2) : FisherLowerTail(k2, n2, k1, n1);
  char text[256];
  std::snprintf(text, sizeof(text), "%-28s %3d/%-3d %s %3d/%-3d  p = %.4f", what.c_str(), k1, n1, versus, k2, n2, p);
  return {text, p};
}

}  // namespace

nlohmann::json Summarize(const std::vector<TrialRecord>& records, const std::string& name) {
  Counts all;
  std::map<std::string, Counts> by_object, by_detector;
  std::map<std::string, std::map<std::string, Counts>> by_detector_object;
  double detect_s = 0.0, trial_s = 0.0;
  for (const auto& r : records) {
    Add(&all, r);
    Add(&by_object[r.object], r);
    Add(&by_detector[r.detector], r);
    Add(&by_detector_object[r.detector][r.object], r);
    detect_s += r.detect_s;
    trial_s += r.trial_s;
  }
  nlohmann::json j = CountsJson(all);
  j["name"] = name;
  j["per_object"] = nlohmann::json::object();
  for (const auto& o : Objects(records)) j["per_object"][o] = CountsJson(by_object[o]);
  j["per_detector"] = nlohmann::json::object();
  std::map<std::string, std::vector<TrialRecord>> trials_of;
  for (const auto& r : records) trials_of[r.detector].push_back(r);
  for (const auto& d : Detectors(records)) {
    j["per_detector"][d] = CountsJson(by_detector[d]);
    j["per_detector"][d]["calibration"] = CalibrationJson(trials_of[d]);
    j["per_detector"][d]["per_object"] = nlohmann::json::object();
    for (const auto& o : Objects(records)) j["per_detector"][d]["per_object"][o] = CountsJson(by_detector_object[d][o]);
  }
  j["mean_detect_s"] = records.empty() ? 0.0 : detect_s / records.size();
  j["mean_trial_s"] = records.empty() ? 0.0 : trial_s / records.size();
  return j;
}

// comparison.md: the detectors side by side, as the paper's tables 6 and 7.
static void WriteComparison(const fs::path& dir, const std::vector<TrialRecord>& records, const nlohmann::json& summary,
                            const std::vector<std::string>& detectors) {
  std::ostringstream md;
  md << "| object |";
  for (const auto& d : detectors) md << " " << d << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < detectors.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& o : Objects(records)) {
    md << "| " << o << " |";
    for (const auto& d : detectors) {
      const auto& c = summary["per_detector"][d]["per_object"][o];
      md << " " << c["successes"].get<int>() << "/" << c["trials"].get<int>() << " |";
    }
    md << "\n";
  }
  md << "| **all** |";
  for (const auto& d : detectors) {
    const auto& c = summary["per_detector"][d];
    md << " **" << c["successes"].get<int>() << "/" << c["trials"].get<int>() << "** ("
       << Percent(c["rate"].get<double>()) << ") |";
  }
  md << "\n";
  WriteFileAtomically((dir / "comparison.md").string(), md.str());
}

void WriteRunOutputs(const std::string& dir_text, const std::vector<TrialRecord>& records, const std::string& name,
                     int max_strips) {
  const fs::path dir = dir_text;
  nlohmann::json summary = Summarize(records, name);
  // A run folder's summary says what made it, so that it can serve as a baseline (run_identity.h).
  if (fs::exists(dir / "experiment.yaml") && fs::exists(dir / "provenance.json")) {
    summary["identity"] = IdentityJson(ReadRunIdentity(dir.string()));
  }
  WriteFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  const auto detectors = Detectors(records);
  std::vector<std::string> confusion_files;
  if (detectors.size() <= 1) {
    WriteConfusion(dir, "confusion", records, name + (detectors.empty() ? "" : " (" + detectors[0] + ")"));
    confusion_files.push_back("confusion.png");
  } else {
    for (const auto& d : detectors) {
      std::vector<TrialRecord> mine;
      for (const auto& r : records) {
        if (r.detector == d) mine.push_back(r);
      }
      WriteConfusion(dir, "confusion_" + d, mine, name + " (" + d + ")");
      confusion_files.push_back("confusion_" + d + ".png");
    }
    WriteComparison(dir, records, summary, detectors);
  }
  // report.html: the summary, the confusion matrices and the strips.
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>" << name
       << "</title><style>body{font-family:sans-serif;margin:2em}td,th{padding:2px 10px;text-align:right}"
          "img{max-width:100%}</style></head><body>\n";
  html << "<h1>" << name << "</h1>\n<p>" << summary["successes"].get<int>() << " of " << summary["trials"].get<int>()
       << " trials succeeded (" << Percent(summary["rate"].get<double>()) << ", 95% Wilson interval "
       << Percent(summary["ci95"][0].get<double>()) << " - " << Percent(summary["ci95"][1].get<double>())
       << ").</p>\n<table><tr><th>detector</th><th>object</th><th>successes</th><th>trials</th><th>rate</th></tr>\n";
  for (const auto& d : detectors) {
    for (const auto& [o, c] : summary["per_detector"][d]["per_object"].items()) {
      html << "<tr><td>" << d << "</td><td>" << o << "</td><td>" << c["successes"].get<int>() << "</td><td>"
           << c["trials"].get<int>() << "</td><td>" << Percent(c["rate"].get<double>()) << "</td></tr>\n";
    }
  }
  html << "</table>\n";
  for (const auto& f : confusion_files) html << "<p><img src=\"" << f << "\"></p>\n";
  std::vector<std::string> diagrams;
  for (const auto& d : detectors) {
    std::vector<TrialRecord> mine;
    for (const auto& r : records) {
      if (r.detector == d) mine.push_back(r);
    }
    const std::string file = WriteReliabilityDiagram(dir.string(), d, mine);
    if (!file.empty()) diagrams.push_back(file);
  }
  html << CalibrationHtml(summary, diagrams);
  html << StripsHtml(dir.string(), "Trials (RGB | depth | predicted grasp | CAM)", max_strips);
  html << "<p>Files: trials.csv, summary.json, experiment.yaml, log.txt.</p></body></html>\n";
  WriteFileAtomically((dir / "report.html").string(), html.str());
}

std::string StripsHtml(const std::string& dir, const std::string& title, int max_strips) {
  const fs::path folder = fs::path(dir) / "strips";
  if (!fs::is_directory(folder)) return "";
  std::vector<std::string> strips;
  for (const auto& e : fs::directory_iterator(folder)) strips.push_back(e.path().filename().string());
  std::sort(strips.begin(), strips.end());
  std::ostringstream html;
  html << "<h2>" << title << "</h2>\n";
  for (std::size_t i = 0; i < strips.size() && static_cast<int>(i) < max_strips; ++i) {
    html << "<p><img src=\"strips/" << strips[i] << "\" loading=\"lazy\"></p>\n";
  }
  return html.str();
}

CheckResult CheckAgainstBaseline(const nlohmann::json& summary, const nlohmann::json& baseline, double alpha) {
  CheckResult out;
  auto line = [&](const std::string& what, const nlohmann::json& now, const nlohmann::json& base, double level) {
    const auto [text, p] = CountsLine(what, now, base, "vs baseline", true);
    out.lines.push_back(p < level ? text + "  REGRESSED" : text);
    return p < level;
  };
  out.regressed = line("all", summary, baseline, alpha);
  const double drop = DetectableDrop(summary["trials"], baseline["successes"], baseline["trials"], alpha, 0.8);
  out.lines.push_back(drop < 0 ? "no drop is detectable with " + std::to_string(summary["trials"].get<int>()) +
                                     " trials against this baseline (one-sided Fisher, alpha " + FormatFixed(alpha, 2) + ")"
                               : "smallest drop detectable with power 0.8 (one-sided Fisher, alpha " +
                                     FormatFixed(alpha, 2) + ", " + std::to_string(summary["trials"].get<int>()) +
                                     " trials): " + FormatFixed(100.0 * drop, 1) + " points");
  int count = 0;
  for (const auto& [d, det] : baseline["per_detector"].items()) count += static_cast<int>(det["per_object"].size());
  for (const auto& [d, det] : baseline["per_detector"].items()) {
    if (!summary["per_detector"].contains(d)) {
      out.lines.push_back(d + ": not in this run");
      continue;
    }
    for (const auto& [o, base] : det["per_object"].items()) {
      if (!summary["per_detector"][d]["per_object"].contains(o)) {
        out.lines.push_back(d + "/" + o + ": not in this run");
        continue;
      }
      const bool drop = line(d + "/" + o, summary["per_detector"][d]["per_object"][o], base, alpha / std::max(1, count));
      out.regressed = out.regressed || drop;
    }
  }
  return out;
}

GapResult CompareDetectors(const nlohmann::json& summary, const std::string& better, const std::string& worse,
                           double alpha) {
  const nlohmann::json& detectors = summary.at("per_detector");
  for (const std::string& d : {better, worse}) {
    if (!detectors.contains(d)) {
      std::string names;
      for (const auto& [name, unused] : detectors.items()) names += (names.empty() ? "" : ", ") + name;
      throw std::runtime_error("detector '" + d + "' is not in this run (it has: " + names + ")");
    }
  }
  GapResult out;
  auto line = [&](const std::string& what, const nlohmann::json& a, const nlohmann::json& b) {
    const auto [text, p] = CountsLine(what, a, b, "vs", false);
    out.lines.push_back(text);
    return p;
  };
  const nlohmann::json &a = detectors[better], &b = detectors[worse];
  out.significant = line(better + " > " + worse, a, b) < alpha;
  for (const auto& [o, ao] : a["per_object"].items()) {
    if (b["per_object"].contains(o)) line("  " + o, ao, b["per_object"][o]);
  }
  return out;
}

}  // namespace nasgrasp
