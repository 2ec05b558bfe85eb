// The proxy-validation table on records whose rankings are known, and the budget's text form.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "model/ablation_table.h"
#include "model/proxy_validation.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

StudyRecord Trained(int arch, const std::string& budget, double accuracy, double seconds, int replicate = 0) {
  StudyRecord r;
  r.arch = arch;
  r.budget = budget;
  r.accuracy = accuracy;
  r.seconds = seconds;
  r.replicate = replicate;
  return r;
}

// Ten architectures whose reference accuracy rises with the index. "same" ranks them exactly so
// (at another scale), "reversed" the other way round, "swap" exchanges the two best; params
// rise with the index but for two swapped pairs, FLOPs fall; grad_norm is the reference itself.
std::vector<StudyRecord> Records() {
  std::vector<StudyRecord> out;
  for (int a = 0; a < 10; ++a) {
    out.push_back(Trained(a, "reference", 0.1 * a, 100));
    out.push_back(Trained(a, "same", 0.01 * a, 20));
    out.push_back(Trained(a, "reversed", 1.0 - 0.1 * a, 10));
    out.push_back(Trained(a, "swap", a == 8 ? 0.9 : a == 9 ? 0.8 : 0.1 * a, 50));
    if (a < 5) out.push_back(Trained(a, "reference", 0.1 * a + (a == 0 ? 0.25 : 0.0), 100, 1));
    StudyRecord z;
    z.arch = a;
    z.budget = "zero_cost";
    z.grad_norm = 0.1 * a;
    z.log10_synflow = 5.0;  // constant: no ranking at all
    z.jacob_cov = -a;
    z.params = a == 2 ? 3 : a == 3 ? 2 : a == 6 ? 7 : a == 7 ? 6 : a;
    z.flops = 100 - a;
    z.seconds = 4;
    out.push_back(z);
  }
  return out;
}

const ProxyRow& Row(const ProxyValidation& v, const std::string& name) {
  const auto it = std::find_if(v.rows.begin(), v.rows.end(), [&](const ProxyRow& r) { return r.proxy == name; });
  if (it == v.rows.end()) throw std::runtime_error("no row " + name);
  return *it;
}

TEST(ProxyValidationTest, RanksEachProxyAgainstTheReference) {
  const ProxyValidation v = ValidateProxies(Records(), "reference");
  EXPECT_EQ(v.rows.front().proxy, "ceiling") << "the seed ceiling comes first";
  EXPECT_EQ(Row(v, "ceiling").n, 5);
  // The second seed moves architecture 0 from 0.0 to 0.25, between 2 (0.2) and 3 (0.3): ranks
  // 3,1,2,4,5 against 1..5, rho = 1 - 6 * (4 + 1 + 1) / (5 * 24) = 0.7.
  EXPECT_NEAR(Row(v, "ceiling").spearman, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(Row(v, "same").spearman, 1.0);
  EXPECT_DOUBLE_EQ(Row(v, "same").kendall, 1.0);
  EXPECT_DOUBLE_EQ(Row(v, "same").top_overlap, 1.0);
  EXPECT_DOUBLE_EQ(Row(v, "reversed").spearman, -1.0);
  EXPECT_DOUBLE_EQ(Row(v, "reversed").top_overlap, 0.0);
  // One adjacent swap among 10: rho = 1 - 6 * 2 / 990, tau = 1 - 2 / 45; the top 2 stay the top 2.
  EXPECT_NEAR(Row(v, "swap").spearman, 1.0 - 12.0 / 990, 1e-12);
  EXPECT_NEAR(Row(v, "swap").kendall, 1.0 - 2.0 / 45, 1e-12);
  EXPECT_DOUBLE_EQ(Row(v, "swap").top_overlap, 1.0);
  EXPECT_NEAR(Row(v, "params").spearman, 1.0 - 6.0 * 4 / 990, 1e-12);
  EXPECT_DOUBLE_EQ(Row(v, "flops").spearman, -1.0);
  EXPECT_DOUBLE_EQ(Row(v, "log10_synflow").spearman, 0.0) << "a constant score ranks nothing";
  EXPECT_DOUBLE_EQ(Row(v, "jacob_cov").spearman, -1.0);
  EXPECT_LE(Row(v, "swap").spearman_low, Row(v, "swap").spearman);
  EXPECT_GE(Row(v, "swap").spearman_high, Row(v, "swap").spearman);
  EXPECT_DOUBLE_EQ(Row(v, "same").seconds, 20.0);
  EXPECT_TRUE(Row(v, "same").trained);
  EXPECT_FALSE(Row(v, "grad_norm").trained);
  // grad_norm ranks perfectly at 4 s an architecture: the cheapest above 0.7 and above params.
  EXPECT_EQ(v.chosen, "grad_norm");
  EXPECT_TRUE(v.chosen_meets_target);
}

TEST(ProxyValidationTest, ChoosesTheBestWhenNoneBeatsParametersAndSaysSo) {
  std::vector<StudyRecord> records;
  for (const auto& r : Records()) {
    if (r.budget == "zero_cost") {
      StudyRecord z = r;
      z.grad_norm = -z.grad_norm;  // now reversed
      z.params = r.arch;           // params rank perfectly: nothing can beat them
      records.push_back(z);
    } else if (r.budget == "reference" || r.budget == "swap") {
      records.push_back(r);
    }
  }
  const ProxyValidation v = ValidateProxies(records, "reference");
  EXPECT_EQ(v.chosen, "swap");
  EXPECT_FALSE(v.chosen_meets_target);
  EXPECT_THAT(ErrorOf([&] { ValidateProxies(records, "missing"); }), HasSubstr("reference budget missing"));
}

TEST(ProxyBudgetTest, ReadsBackWhatItWritesAndNamesBadFields) {
  const ProxyBudget b = ProxyBudget::Parse("ref:fraction=0.25,epochs=6,size=224,decay,archs=31,seeds=2,seed_archs=10");
  EXPECT_EQ(b.name, "ref");
  EXPECT_DOUBLE_EQ(b.fraction, 0.25);
  EXPECT_EQ(b.epochs, 6);
  EXPECT_EQ(b.size, 224);
  EXPECT_TRUE(b.decay);
  EXPECT_EQ(b.archs, 31);
  EXPECT_EQ(b.seeds, 2);
  EXPECT_EQ(b.seed_archs, 10);
  EXPECT_EQ(ProxyBudget::Parse(b.Serialize()).Serialize(), b.Serialize());
  EXPECT_THAT(ErrorOf([] { ProxyBudget::Parse("ref:fraction=0.5,epoch=3"); }), HasSubstr("bad field 'epoch=3'"));
  EXPECT_THAT(ErrorOf([] { ProxyBudget::Parse("ref:fraction=1.5"); }), HasSubstr("fraction must be in (0, 1]"));
  EXPECT_THAT(ErrorOf([] { ProxyBudget::Parse("ref:size=100"); }), HasSubstr("size must be a multiple of 8"));
  EXPECT_THAT(ErrorOf([] { ProxyBudget::Parse("fraction=1"); }), HasSubstr("expected NAME:"));
  EXPECT_THAT(ErrorOf([] { ProxyBudget::Parse("zero_cost:epochs=1"); }), HasSubstr("reserved"));
}

// Model II at four seeds; variant 1 gains 0.10, 0.10, 0.10 and 0.12 (mean 0.105, sd 0.01: t =
// 0.105 / (0.01 / 2) = 21 with 3 dof); variant 2 swings +-0.05 around it (t = 0); variant 3 ran
// one seed only.
TEST(AblationTest, PairsEachVariantWithTheReferenceBySeed) {
  std::vector<StudyRecord> records;
  const double base[4] = {0.5, 0.6, 0.7, 0.8};
  for (int r = 0; r < 4; ++r) {
    records.push_back(Trained(0, "reference", base[r], 100, r));
    records.push_back(Trained(1, "reference", base[r] + (r == 3 ? 0.12 : 0.10), 100, r));
    records.push_back(Trained(2, "reference", base[r] + (r % 2 ? -0.05 : 0.05), 100, r));
    records.push_back(Trained(2, "short", 0.0, 10, r));  // another budget: not an ablation
  }
  records.push_back(Trained(3, "reference", 0.9, 100, 0));
  const auto rows = Ablations(records, "reference", 3);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].pairs, 4);
  EXPECT_NEAR(rows[0].difference, 0.105, 1e-12);
  EXPECT_NEAR(rows[0].t, 21.0, 1e-9);
  EXPECT_LT(rows[0].p, 0.001);
  EXPECT_NEAR(rows[0].reference_mean, 0.65, 1e-12);
  EXPECT_NEAR(rows[1].difference, 0.0, 1e-12);
  EXPECT_NEAR(rows[1].p, 1.0, 1e-9);
  EXPECT_EQ(rows[2].pairs, 1);
  EXPECT_DOUBLE_EQ(rows[2].p, 1.0) << "one pair gives no test";
  EXPECT_NEAR(rows[0].p_holm, std::min(1.0, 3 * rows[0].p), 1e-12);
}

}  // namespace
}  // namespace nasgrasp
