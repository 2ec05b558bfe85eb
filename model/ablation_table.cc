#include "model/ablation_table.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/statistics.h"

namespace nasgrasp {

std::vector<AblationRow> Ablations(const std::vector<StudyRecord>& records, const std::string& reference, int given) {
  std::map<int, std::map<int, double>> accuracy;  // arch -> replicate -> accuracy
  std::map<int, std::string> genome;
  for (const auto& r : records) {
    if (r.budget != reference) continue;
    accuracy[r.arch][r.replicate] = r.accuracy;
    genome[r.arch] = r.genome;
  }
  std::vector<AblationRow> rows;
  std::vector<double> p;
  for (int a = 1; a <= given; ++a) {
    AblationRow row;
    row.genome = genome.count(a) ? genome.at(a) : "";
    std::vector<double> variant, base;
    for (const auto& [replicate, value] : accuracy[a]) {
      if (!accuracy[0].count(replicate)) continue;
      variant.push_back(value);
      base.push_back(accuracy[0].at(replicate));
    }
    row.pairs = static_cast<int>(variant.size());
    const MeanStd v = ComputeMeanStd(variant), b = ComputeMeanStd(base);
    row.mean = v.mean;
    row.std = v.std;
    row.reference_mean = b.mean;
    row.reference_std = b.std;
    row.difference = v.mean - b.mean;
    if (row.pairs >= 2) {
      const TTestResult t = PairedTTest(variant, base);
      row.t = t.t;
      row.p = t.p_two_sided;
    }
    rows.push_back(row);
    p.push_back(row.p);
  }
  const auto adjusted = HolmAdjust(p);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].p_holm = adjusted[i];
  return rows;
}

void WriteAblations(const std::string& dir, const std::vector<StudyRecord>& records, const std::string& reference,
                    int given) {
  if (given <= 0) return;
  const auto rows = Ablations(records, reference, given);
  std::string reference_genome;
  for (const auto& r : records) {
    if (r.arch == 0) reference_genome = r.genome;
  }
  std::ostringstream md, csv;
  md << "Swap-one-cell ablations of " << reference_genome << " at the budget `" << reference
     << "`: validation accuracy over the seeds both trained at, mean +- std; the paired difference "
        "(variant - reference), its two-sided paired t-test and Holm's adjustment over the "
     << rows.size() << " variants.\n\n| variant | seeds | accuracy | reference | difference | t | p | Holm p |\n"
        "|---|---|---|---|---|---|---|---|\n";
  csv << "genome,pairs,mean,std,reference_mean,reference_std,difference,t,p,p_holm\n";
  for (const auto& r : rows) {
    char line[320];
    std::snprintf(line, sizeof(line), "| %s | %d | %.3f +- %.3f | %.3f +- %.3f | %+.3f | %.2f | %.3g | %.3g |\n",
                  r.genome.c_str(), r.pairs, r.mean, r.std, r.reference_mean, r.reference_std, r.difference, r.t, r.p,
                  r.p_holm);
    md << line;
    csv << '"' << r.genome << "\"," << r.pairs << "," << r.mean << "," << r.std << "," << r.reference_mean << ","
        << r.reference_std << "," << r.difference << "," << r.t << "," << r.p << "," << r.p_holm << "\n";
  }
  WriteFileAtomically(dir + "/ablations.md", md.str());
  WriteFileAtomically(dir + "/ablations.csv", csv.str());
}

}  // namespace nasgrasp
