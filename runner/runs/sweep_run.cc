#include "runner/runs/sweep_run.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/progress_line.h"
#include "common/statistics.h"
#include "common/text_format.h"
#include "model/line_plot.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

std::string SweepJson(const Sweep& sweep) {
  return nlohmann::json{{"field", sweep.field}, {"values", sweep.values}}.dump(2) + "\n";
}

// A value as one CSV field: commas (in a list value) become semicolons.
std::string CsvValue(std::string text) {
  for (char& c : text) {
    if (c == ',') c = ';';
  }
  return text;
}

// The values as numbers when every one is a number (for the plot's x axis); empty otherwise.
std::vector<double> NumericValues(const Sweep& sweep) {
  std::vector<double> x;
  for (const auto& text : sweep.values) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return {};
    x.push_back(v);
  }
  return x;
}

void WritePlotOfRates(const std::string& path, const Sweep& sweep,
                      const std::map<std::string, std::vector<Wilson>>& bands,
                      const std::map<std::string, std::vector<double>>& rates) {
  static const unsigned char palette[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
                                             {255, 127, 14}, {140, 86, 75}};
  std::vector<double> x = NumericValues(sweep);
  const bool numeric = !x.empty();
  for (std::size_t k = 0; !numeric && k < sweep.values.size(); ++k) x.push_back(static_cast<double>(k));
  std::vector<PlotSeries> series;
  int colour = 0;
  for (const auto& [d, r] : rates) {
    PlotSeries line(d), low, high;  // the bounds unlabelled: one legend line per detector
    for (PlotSeries* s : {&line, &low, &high}) {
      for (int c = 0; c < 3; ++c) s->rgb[c] = palette[colour % 6][c];
      s->x = x;
    }
    line.y = r;
    for (const auto& w : bands.at(d)) {
      low.y.push_back(w.low);
      high.y.push_back(w.high);
    }
    low.points = high.points = true;
    series.push_back(line);
    series.push_back(low);
    series.push_back(high);
    ++colour;
  }
  PlotConfig config;
  config.title = "success against " + sweep.field + " (points: Wilson 95 % bounds)";
  config.x_label = sweep.field + (numeric ? "" : " (value number, sweep.json)");
  config.y_label = "success rate";
  WritePlot(path, series, config);
}

// Per detector: the first value (the nominal one) and the first later value whose success falls
// below 90 % of the nominal's, the drift it tolerates; "-" when none does.
std::string ToleranceCsv(const Sweep& sweep, const std::map<std::string, std::vector<double>>& rates,
                         const std::map<std::string, std::vector<Wilson>>& bands) {
  std::string csv = "detector,nominal,nominal_rate,nominal_ci_low,nominal_ci_high,below_90_percent_at,rate_there,"
                    "ci_low_there,ci_high_there\n";
  for (const auto& [d, r] : rates) {
    const Wilson& w0 = bands.at(d)[0];
    csv += d + "," + CsvValue(sweep.values[0]) + "," + FormatFixed(r[0], 4) + "," + FormatFixed(w0.low, 4) + "," +
           FormatFixed(w0.high, 4);
    std::size_t k = 1;
    while (k < r.size() && !(r[k] < 0.9 * r[0])) ++k;
    if (k < r.size()) {
      const Wilson& w = bands.at(d)[k];
      csv += "," + CsvValue(sweep.values[k]) + "," + FormatFixed(r[k], 4) + "," + FormatFixed(w.low, 4) + "," +
             FormatFixed(w.high, 4) + "\n";
    } else {
      csv += ",-,,,\n";
    }
  }
  return csv;
}

}  // namespace

std::vector<std::string> SweepValueFolders(const std::string& out_dir, const Sweep& sweep) {
  std::vector<std::string> dirs;
  for (std::size_t k = 0; k < sweep.values.size(); ++k) {
    char name[24];  // room for any size_t: no truncation warning
    std::snprintf(name, sizeof(name), "%02zu", k);
    dirs.push_back((fs::path(out_dir) / "values" / name).string());
  }
  return dirs;
}

Sweep ReadSweepJson(const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / "sweep.json").string();
  if (!fs::exists(path)) throw std::runtime_error(path + ": missing (not a sweep's run folder)");
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(path));
    return Sweep{j.at("field").get<std::string>(), j.at("values").get<std::vector<std::string>>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a sweep (field, values): " + e.what());
  }
}

void RunSweep(const std::string& path, const Sweep& sweep, const RunOptions& options) {
  const fs::path out = options.out_dir;
  fs::create_directories(out);
  if (fs::exists(out / "sweep.json")) {
    const Sweep before = ReadSweepJson(out.string());
    if (before.field != sweep.field || before.values != sweep.values) {
      throw std::runtime_error(out.string() + " holds another sweep (" + before.field + ", " +
                               std::to_string(before.values.size()) + " values): use another --out");
    }
  }
  // Every value's experiment loads before any trial runs: a bad value costs nothing.
  std::vector<Experiment> experiments;
  for (std::size_t k = 0; k < sweep.values.size(); ++k) experiments.push_back(SweptExperiment(path, sweep, k));
  WriteFileAtomically((out / "sweep.json").string(), SweepJson(sweep));
  const auto folders = SweepValueFolders(out.string(), sweep);
  for (std::size_t k = 0; k < experiments.size(); ++k) {
    RunOptions value = options;
    value.out_dir = folders[k];
    if (options.progress && !ProgressQuiet()) std::fprintf(stderr, "%s = %s\n", sweep.field.c_str(), sweep.values[k].c_str());
    RunExperiment(experiments[k], value);
  }
  WriteSweepOutputs(out.string(), sweep);
}

void WriteSweepOutputs(const std::string& out_dir, const Sweep& sweep) {
  const fs::path out = out_dir;
  std::string trials = "value," + TrialCsvHeader() + "\n";
  std::string table = "value,detector,successes,trials,rate,ci_low,ci_high\n";
  std::map<std::string, std::vector<Wilson>> bands;
  std::map<std::string, std::vector<double>> rates;
  const auto folders = SweepValueFolders(out_dir, sweep);
  for (std::size_t k = 0; k < folders.size(); ++k) {
    if (!fs::exists(fs::path(folders[k]) / "summary.json")) {
      throw std::runtime_error(folders[k] + ": no finished run (rerun the sweep with --resume)");
    }
    std::map<std::string, std::pair<int, int>> counts;  // detector -> successes, trials
    for (const auto& r : ReadRunTrials(folders[k])) {
      trials += CsvValue(sweep.values[k]) + "," + TrialCsvRow(r) + "\n";
      counts[r.detector].first += r.success;
      counts[r.detector].second += 1;
    }
    for (const auto& [d, c] : counts) {
      const Wilson w = WilsonInterval(c.first, c.second);
      const double rate = static_cast<double>(c.first) / c.second;
      table += CsvValue(sweep.values[k]) + "," + d + "," + std::to_string(c.first) + "," + std::to_string(c.second) +
               "," + FormatFixed(rate, 4) + "," + FormatFixed(w.low, 4) + "," + FormatFixed(w.high, 4) + "\n";
      bands[d].resize(folders.size());
      rates[d].resize(folders.size(), std::nan(""));
      bands[d][k] = w;
      rates[d][k] = rate;
    }
  }
  WriteFileAtomically((out / "sweep.json").string(), SweepJson(sweep));
  WriteFileAtomically((out / "tolerance.csv").string(), ToleranceCsv(sweep, rates, bands));
  WriteFileAtomically((out / "trials.csv").string(), trials);
  WriteFileAtomically((out / "sweep.csv").string(), table);
  WritePlotOfRates((out / "sweep.png").string(), sweep, bands, rates);
}

void MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::invalid_argument("merge: no run folders given");
  const Sweep sweep = ReadSweepJson(dirs.front());
  for (const auto& d : dirs) {
    const Sweep other = ReadSweepJson(d);
    if (other.field != sweep.field || other.values != sweep.values) {
      throw std::runtime_error("merge: " + d + " is another sweep than " + dirs.front() + " (" + other.field + " / " +
                               sweep.field + ")");
    }
  }
  const auto outs = SweepValueFolders(out_dir, sweep);
  for (std::size_t k = 0; k < outs.size(); ++k) {
    std::vector<std::string> parts;
    for (const auto& d : dirs) parts.push_back(SweepValueFolders(d, sweep)[k]);
    MergeRuns(parts, outs[k]);
  }
  WriteSweepOutputs(out_dir, sweep);
}

}  // namespace nasgrasp
