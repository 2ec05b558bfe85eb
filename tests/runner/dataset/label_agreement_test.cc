// `nasgrasp dataset agreement`: the 2 x 2 table adds up over the candidates the generator draws,
// the JSON and the text report the same counts, a run repeats itself, the trial-against-itself
// mode says what it compared, and impossible sizes are refused.

#include "runner/dataset/label_agreement.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

DatasetGeneratorConfig Config() {
  DatasetGeneratorConfig config;
  config.seed = 5;
  config.out_dir = (fs::temp_directory_path() / "nasgrasp_agreement_test").string();
  return config;
}

TEST(LabelAgreementTest, TheTableAddsUpAndTheReportsAgree) {
  const AgreementTable t = MeasureAgreement(Config(), TrialConfig{}, 1, 5);
  ASSERT_GT(t.size(), 0);
  EXPECT_EQ(t.size(), 5);  // the planned candidates; the unplanned ones (finger check, no depth) are counted apart
  EXPECT_EQ(t.both_success + t.both_failure + t.trial_only + t.labeller_only, t.size());
  int trial = 0, labeller = 0, both = 0;
  for (const AgreementRow& row : t.rows) {
    trial += row.trial_success;
    labeller += row.labeller_success;
    both += row.trial_success && row.labeller_success;
    EXPECT_EQ(row.trial_success, row.trial_reason == "none") << row.trial_detail;
    EXPECT_EQ(row.labeller_success, row.labeller_reason == "none") << row.labeller_detail;
    EXPECT_GT(row.trial_s, 0.0);
    EXPECT_GT(row.labeller_s, 0.0);
  }
  EXPECT_EQ(t.both_success, both);
  EXPECT_EQ(t.trial_only, trial - both);
  EXPECT_EQ(t.labeller_only, labeller - both);
  EXPECT_DOUBLE_EQ(t.agreement(), double(t.both_success + t.both_failure) / t.size());
  EXPECT_EQ(t.second, "labeller");

  const nlohmann::json j = nlohmann::json::parse(AgreementJson(t));
  EXPECT_EQ(j["candidates"].get<int>(), t.size());
  EXPECT_EQ(j["table"]["both_success"].get<int>(), t.both_success);
  EXPECT_EQ(j["table"]["trial_only_success"].get<int>(), t.trial_only);
  EXPECT_EQ(j["disagreements"].size(), static_cast<std::size_t>(t.trial_only + t.labeller_only));
  EXPECT_EQ(j["rows"].size(), static_cast<std::size_t>(t.size()));
  EXPECT_DOUBLE_EQ(j["agreement"].get<double>(), t.agreement());
  const std::string text = AgreementText(t);
  EXPECT_NE(text.find("| UR5 trial success  | " + std::to_string(t.both_success) + " | " + std::to_string(t.trial_only)),
            std::string::npos)
      << text;
}

TEST(LabelAgreementTest, ARunRepeatsItselfAndTheTrialCanBeComparedWithItself) {
  const AgreementTable a = MeasureAgreement(Config(), TrialConfig{}, 1, 3);
  const AgreementTable b = MeasureAgreement(Config(), TrialConfig{}, 1, 3);
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.rows[i].trial_reason, b.rows[i].trial_reason) << i;
    EXPECT_EQ(a.rows[i].labeller_reason, b.rows[i].labeller_reason) << i;
    EXPECT_EQ(a.rows[i].trial_detail, b.rows[i].trial_detail) << i;
  }
  const AgreementTable self = MeasureAgreement(Config(), TrialConfig{}, 1, 3, 0.0005);
  EXPECT_EQ(self.second, "trial moved 0.50 mm");
  ASSERT_EQ(self.size(), a.size());
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(self.rows[i].trial_detail, a.rows[i].trial_detail) << i;
}

TEST(LabelAgreementTest, ImpossibleSizesAreRefused) {
  EXPECT_THROW(MeasureAgreement(Config(), TrialConfig{}, 0, 4), std::invalid_argument);
  EXPECT_THROW(MeasureAgreement(Config(), TrialConfig{}, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
