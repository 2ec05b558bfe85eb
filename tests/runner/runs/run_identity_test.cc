// A run folder's summary.json says what made it (runner/runs/run_identity.h): the same experiment and
// detector bytes from another checkout compare equal; another seed, another model file's bytes or
// a baseline without an identity are differences, each named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "runner/runs/experiment_run.h"
#include "runner/runs/run_identity.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

const fs::path& Root() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("nasgrasp_identity_" + std::to_string(getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    return r;
  }();
  return root;
}

// A checkout-like folder holding `model` as net.pt and an experiment naming it relatively; run
// into CHECKOUT/out. Returns the run's summary.json.
nlohmann::json RunIn(const std::string& checkout, const std::string& model, int seed) {
  const fs::path dir = Root() / checkout;
  fs::create_directories(dir);
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "results/models" / model, dir / "net.pt",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "exp.yaml") << "name: identity\nseed: " << seed << "\ndetectors:\n  - {model: net.pt}\n"
                                  << "objects:\n  - {name: box, poses: random, count: 1}\noutputs: {strips: none}\n";
  RunOptions options;
  options.out_dir = (dir / "out").string();
  options.progress = false;
  RunExperiment(LoadExperiment((dir / "exp.yaml").string()), options);
  nlohmann::json summary;
  std::ifstream(dir / "out" / "summary.json") >> summary;
  return summary;
}

class RunIdentityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { baseline_ = new nlohmann::json(RunIn("a", "ggcnn.pt", 8)); }
  static void TearDownTestSuite() { delete baseline_; }
  static nlohmann::json* baseline_;
};
nlohmann::json* RunIdentityTest::baseline_ = nullptr;

TEST_F(RunIdentityTest, TheSummaryRecordsTheExperimentAndTheDetectorBytes) {
  ASSERT_TRUE(baseline_->contains("identity"));
  const auto& files = (*baseline_)["identity"]["detector_files"];
  ASSERT_EQ(files.size(), 1u);
  EXPECT_TRUE(files.contains("net model")) << files.dump();
  const std::string experiment = (*baseline_)["identity"]["experiment"];
  EXPECT_THAT(experiment, HasSubstr("seed: 8"));
  EXPECT_THAT(experiment, ::testing::Not(HasSubstr(Root().string())));  // no checkout paths
  EXPECT_THAT(experiment, ::testing::Not(HasSubstr("strips")));          // outputs leave trials alone
}

TEST_F(RunIdentityTest, TheSameRunFromAnotherCheckoutMatches) {
  RunIn("b", "ggcnn.pt", 8);
  EXPECT_THAT(BaselineDifferences(*baseline_, ReadRunIdentity((Root() / "b" / "out").string())), IsEmpty());
}

TEST_F(RunIdentityTest, AnotherSeedIsNamed) {
  RunIn("c", "ggcnn.pt", 9);
  // The seed, and the random poses it drew (written out in experiment.yaml).
  const auto differences = BaselineDifferences(*baseline_, ReadRunIdentity((Root() / "c" / "out").string()));
  EXPECT_THAT(differences, Contains("seed: 8 -> 9"));
  EXPECT_THAT(differences, Contains(HasSubstr("objects[0].poses[0]")));
}

TEST_F(RunIdentityTest, AnotherModelUnderTheSameNameIsNamed) {
  RunIn("d", "grconvnet.pt", 8);
  const auto differences = BaselineDifferences(*baseline_, ReadRunIdentity((Root() / "d" / "out").string()));
  ASSERT_FALSE(differences.empty());
  bool named = false;
  for (const auto& d : differences) named = named || d.rfind("detector file net model: ", 0) == 0;
  EXPECT_TRUE(named) << ::testing::PrintToString(differences);
}

TEST_F(RunIdentityTest, ABaselineWithoutIdentityIsADifference) {
  nlohmann::json old = *baseline_;
  old.erase("identity");
  const auto differences = BaselineDifferences(old, ReadRunIdentity((Root() / "a" / "out").string()));
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_THAT(differences[0], HasSubstr("records no experiment or detector files"));
}

}  // namespace
}  // namespace nasgrasp
