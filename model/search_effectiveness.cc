#include "model/search_effectiveness.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "model/grasp_network.h"
#include "common/atomic_file.h"
#include "common/statistics.h"

namespace nasgrasp {

const char* PositionType(int position) {
  static const char* types[8] = {"normal", "normal", "attention", "reduction",
                                 "normal", "normal", "attention", "reduction"};
  return types[position];
}

std::vector<std::map<std::string, double>> Effectiveness(const std::vector<Candidate>& top) {
  std::vector<std::map<std::string, double>> eff(8);
  for (const auto& c : top) {
    const auto cells = ParseGenome(c.genome);
    for (int p = 0; p < 8; ++p) eff[p][cells[p]] += 1.0 / top.size();
  }
  return eff;
}

std::vector<CellTest> TestEffectiveness(const std::vector<Candidate>& top, const std::vector<Candidate>& all,
                                        const CellPools& pools) {
  if (top.size() > all.size()) throw std::invalid_argument("effectiveness: the top set is larger than all candidates");
  auto counts = [](const std::vector<Candidate>& set) {
    std::vector<std::map<std::string, int>> n(8);
    for (const auto& c : set) {
      const auto cells = ParseGenome(c.genome);
      for (int p = 0; p < 8; ++p) ++n[p][cells[p]];
    }
    return n;
  };
  const auto in_top = counts(top), in_all = counts(all);
  const int K = static_cast<int>(top.size()), N = static_cast<int>(all.size());
  std::vector<CellTest> tests;
  for (int p = 0; p < 8; ++p) {
    const std::string type = PositionType(p);
    const auto& pool = type == "normal" ? pools.normal : type == "attention" ? pools.attention : pools.reduction;
    for (const auto& cell : pool) {
      CellTest t;
      t.position = p;
      t.type = type;
      t.cell = cell;
      t.top_n = K;
      t.all_n = N;
      t.top_count = in_top[p].count(cell) ? in_top[p].at(cell) : 0;
      t.all_count = in_all[p].count(cell) ? in_all[p].at(cell) : 0;
      // The top K against the other N - K: k or more of the cell's draws among the top.
      t.p = FisherUpperTail(t.top_count, K, t.all_count - t.top_count, N - K);
      tests.push_back(t);
    }
  }
  std::vector<double> p;
  for (const auto& t : tests) p.push_back(t.p);
  const auto adjusted = HolmAdjust(p);
  for (std::size_t i = 0; i < tests.size(); ++i) tests[i].p_holm = adjusted[i];
  return tests;
}

void WriteEffectiveness(const std::string& dir, const std::vector<CellTest>& tests, double alpha) {
  const int K = tests.empty() ? 0 : tests.front().top_n, N = tests.empty() ? 0 : tests.front().all_n;
  std::ostringstream md, csv;
  md << "Effectiveness probabilities (paper table 2): each cell's share at each position among the top " << K
     << " candidates, beside its share among all " << N
     << ". p: the one-sided hypergeometric probability of the cell being drawn this often or more among the top "
        "by chance; Holm: adjusted over all "
     << tests.size() << " tests. Effective: Holm p < " << alpha << ".\n\n"
     << "| position | type | cell | share among the top | share among all | p | Holm p | effective |\n"
        "|---|---|---|---|---|---|---|---|\n";
  csv << "position,type,cell,probability,share_all,top_count,all_count,p,p_holm,effective\n";
  std::vector<const CellTest*> sorted;
  for (const auto& t : tests) sorted.push_back(&t);
  std::stable_sort(sorted.begin(), sorted.end(), [](const CellTest* a, const CellTest* b) {
    return a->position != b->position ? a->position < b->position : a->share_top() > b->share_top();
  });
  for (const CellTest* t : sorted) {
    const bool effective = t->p_holm < alpha;
    char line[256];
    std::snprintf(line, sizeof(line), "| %d | %s | %s | %.2f (%d) | %.2f (%d) | %.3g | %.3g | %s |\n", t->position + 1,
                  t->type.c_str(), t->cell.c_str(), t->share_top(), t->top_count, t->share_all(), t->all_count, t->p,
                  t->p_holm, effective ? "yes" : "");
    md << line;
    csv << t->position + 1 << "," << t->type << "," << t->cell << "," << t->share_top() << "," << t->share_all() << ","
        << t->top_count << "," << t->all_count << "," << t->p << "," << t->p_holm << "," << (effective ? 1 : 0) << "\n";
  }
  WriteFileAtomically(dir + "/effectiveness.md", md.str());
  WriteFileAtomically(dir + "/effectiveness.csv", csv.str());
}

}  // namespace nasgrasp
