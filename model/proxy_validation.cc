#include "model/proxy_validation.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/line_plot.h"
#include "common/atomic_file.h"
#include "common/rank_correlation.h"

namespace nasgrasp {
namespace {

constexpr double kTopFraction = 0.2, kTarget = 0.7;
constexpr int kResamples = 2000;

// A proxy's value per architecture, and its mean job time.
struct Scores {
  std::map<int, double> value;
  double seconds = 0.0;
  int jobs = 0;
  bool trained = false;
};

ProxyRow Compare(const std::string& name, const std::map<int, double>& truth, const Scores& proxy) {
  std::vector<double> a, b;
  for (const auto& [arch, v] : truth) {
    if (proxy.value.count(arch)) {
      a.push_back(v);
      b.push_back(proxy.value.at(arch));
    }
  }
  ProxyRow row;
  row.proxy = name;
  row.n = static_cast<int>(a.size());
  row.trained = proxy.trained;
  row.seconds = proxy.jobs ? proxy.seconds / proxy.jobs : 0.0;
  if (row.n < 3) return row;
  const BootstrapInterval s = Bootstrap(a, b, SpearmanRho, kResamples, 1);
  const BootstrapInterval k = Bootstrap(a, b, KendallTau, kResamples, 2);
  row.spearman = s.estimate;
  row.spearman_low = s.low;
  row.spearman_high = s.high;
  row.kendall = k.estimate;
  row.kendall_low = k.low;
  row.kendall_high = k.high;
  row.top_overlap = TopOverlap(a, b, kTopFraction);
  return row;
}

// Every proxy's scores, keyed by name; the reference's second seed as "ceiling".
std::map<std::string, Scores> CollectScores(const std::vector<StudyRecord>& records, const std::string& reference) {
  std::map<std::string, Scores> out;
  auto add = [&](const std::string& name, int arch, double v, double seconds, bool trained) {
    Scores& s = out[name];
    s.value[arch] = v;
    s.seconds += seconds;
    ++s.jobs;
    s.trained = trained;
  };
  for (const auto& r : records) {
    if (r.budget == "zero_cost") {
      add("grad_norm", r.arch, r.grad_norm, r.seconds, false);
      add("log10_synflow", r.arch, r.log10_synflow, r.seconds, false);
      add("jacob_cov", r.arch, r.jacob_cov, r.seconds, false);
      add("params", r.arch, static_cast<double>(r.params), 0.0, false);
      add("flops", r.arch, r.flops, 0.0, false);
    } else if (r.replicate == 0) {
      add(r.budget, r.arch, r.accuracy, r.seconds, true);
    } else if (r.budget == reference && r.replicate == 1) {
      add("ceiling", r.arch, r.accuracy, r.seconds, true);
    }
  }
  return out;
}

}  // namespace

ProxyValidation ValidateProxies(const std::vector<StudyRecord>& records, const std::string& reference) {
  const auto scores = CollectScores(records, reference);
  if (!scores.count(reference) || scores.at(reference).value.size() < 3) {
    throw std::invalid_argument("proxy validation needs the reference budget " + reference +
                                " for at least 3 architectures");
  }
  const auto& truth = scores.at(reference).value;
  ProxyValidation v;
  for (const auto& [name, s] : scores) {
    if (name != reference) v.rows.push_back(Compare(name, truth, s));
  }
  std::stable_sort(v.rows.begin(), v.rows.end(), [](const ProxyRow& a, const ProxyRow& b) {
    if ((a.proxy == "ceiling") != (b.proxy == "ceiling")) return a.proxy == "ceiling";
    return a.spearman > b.spearman;
  });
  double baseline = -1.0;
  for (const auto& r : v.rows) {
    if (r.proxy == "params" || r.proxy == "flops") baseline = std::max(baseline, r.spearman);
  }
  const ProxyRow* chosen = nullptr;
  for (const auto& r : v.rows) {
    if (r.proxy == "ceiling" || r.proxy == "params" || r.proxy == "flops") continue;
    if (r.spearman >= kTarget && r.spearman > baseline && (!chosen || r.seconds < chosen->seconds)) chosen = &r;
  }
  v.chosen_meets_target = chosen != nullptr;
  for (const auto& r : v.rows) {
    if (chosen) break;
    if (r.proxy != "ceiling" && r.proxy != "params" && r.proxy != "flops") chosen = &r;
  }
  if (chosen) v.chosen = chosen->proxy;
  return v;
}

void WriteProxyValidation(const std::string& dir, const std::vector<StudyRecord>& records, const std::string& reference) {
  const auto scores = CollectScores(records, reference);  // for the plot; ValidateProxies ranks them
  if (!scores.count(reference) || scores.at(reference).value.size() < 3) return;
  const ProxyValidation v = ValidateProxies(records, reference);
  std::ostringstream md, csv;
  md << "Proxies against the reference budget `" << reference << "` (" << scores.at(reference).value.size()
     << " architectures): Spearman's rho and Kendall's tau-b with 95 % bootstrap intervals (" << kResamples
     << " resamples of the architectures), the share of the reference's top 20 % also in the proxy's, and the mean "
        "time per architecture. `ceiling`: the reference at a second seed against the first.\n\n"
        "| proxy | n | Spearman | Kendall tau | top 20 % | s / arch |\n|---|---|---|---|---|---|\n";
  csv << "proxy,n,spearman,spearman_low,spearman_high,kendall,kendall_low,kendall_high,top_overlap,seconds,trained\n";
  for (const auto& r : v.rows) {
    char line[320];
    std::snprintf(line, sizeof(line), "| %s | %d | %.2f [%.2f, %.2f] | %.2f [%.2f, %.2f] | %.2f | %.0f |\n",
                  r.proxy.c_str(), r.n, r.spearman, r.spearman_low, r.spearman_high, r.kendall, r.kendall_low,
                  r.kendall_high, r.top_overlap, r.seconds);
    md << line;
    csv << r.proxy << "," << r.n << "," << r.spearman << "," << r.spearman_low << "," << r.spearman_high << ","
        << r.kendall << "," << r.kendall_low << "," << r.kendall_high << "," << r.top_overlap << "," << r.seconds << ","
        << (r.trained ? 1 : 0) << "\n";
  }
  md << "\nChosen: **" << v.chosen << "**"
     << (v.chosen_meets_target ? ", the cheapest proxy with a Spearman of 0.7 or more above parameters and FLOPs.\n"
                               : ". No proxy reached a Spearman of 0.7 above parameters and FLOPs; this is the best one.\n");
  WriteFileAtomically(dir + "/proxy_validation.md", md.str());
  WriteFileAtomically(dir + "/proxy_validation.csv", csv.str());

  std::vector<PlotSeries> series;
  const unsigned char colours[][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}};
  for (const auto& [name, s] : scores) {
    if (!s.trained || name == reference) continue;
    PlotSeries p(name);
    p.points = true;
    std::copy(colours[series.size() % 5], colours[series.size() % 5] + 3, p.rgb);
    for (const auto& [arch, value] : s.value) {
      if (!scores.at(reference).value.count(arch)) continue;
      p.x.push_back(scores.at(reference).value.at(arch));
      p.y.push_back(value);
    }
    if (!p.x.empty()) series.push_back(p);
  }
  if (series.empty()) return;
  PlotConfig plot;
  plot.title = "proxy accuracy against the reference (" + reference + ")";
  plot.x_label = "reference validation accuracy";
  plot.y_label = "proxy validation accuracy";
  WritePlot(dir + "/proxy_vs_reference.png", series, plot);
}

}  // namespace nasgrasp
