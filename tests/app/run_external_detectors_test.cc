// Other people's detectors through `nasgrasp run`: a `command:` child that crashes on its 3rd
// request, one that sleeps past its timeout and one that prints invalid JSON each leave a complete
// trials.csv (that trial `no_grasp` with the reason, the others intact) that `--resume` keeps;
// the released GG-CNN gives the same trials through TorchScript and ONNX; the Python antipodal
// example gives the C++ baseline's grasps on the same frames.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "runner/trials/trial_record.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::RunNasgrasp;

std::vector<TrialRecord> ReadTrials(const fs::path& csv) {
  std::map<int, TrialRecord> rows;
  ReadTrialRows(csv.string(), &rows);
  std::vector<TrialRecord> sorted;  // by index
  for (auto& [index, row] : rows) sorted.push_back(std::move(row));
  return sorted;
}

fs::path FreshFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A child answering with one grasp across the carton's middle, misbehaving on request 3.
void WriteQuirkyDetector(const fs::path& path, const std::string& quirk) {
  std::ofstream(path) << "import json, sys, time\n"
                         "for line in sys.stdin:\n"
                         "    r = json.loads(line)\n"
                         "    c = r['crop']\n"
                         "    if r['id'] == 3:\n"
                         "        if '"
                      << quirk << "' == 'crash': sys.exit(1)\n"
                      << "        if '" << quirk << "' == 'sleep': time.sleep(60)\n"
                      << "        if '" << quirk << "' == 'garbage':\n"
                      << "            print('{not json', flush=True); continue\n"
                         "    g = {'u': c['u0'] + c['size'] / 2, 'v': c['v0'] + c['size'] / 2, 'angle_rad': 0.0,\n"
                         "         'opening_px': 80, 'quality': 1.0}\n"
                         "    print(json.dumps({'id': r['id'], 'grasps': [g]}), flush=True)\n";
}

class QuirkyCommand : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(QuirkyCommand, LeavesACompleteTrialsCsvThatResumeKeeps) {
  const auto [quirk, message] = GetParam();
  const fs::path dir = FreshFolder(std::string("nasgrasp_quirky_") + quirk);
  WriteQuirkyDetector(dir / "detector.py", quirk);
  std::ofstream(dir / "exp.yaml") << "name: quirky\nseed: 2\n"
                                  << "detector: {name: quirky, command: \"/usr/bin/python3 detector.py\", timeout_s: 10}\n"
                                  << "objects:\n  - {name: carton, poses: random, count: 5}\n"
                                  << "outputs: {strips: none}\n";
  const std::string run = "run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string() + " --jobs 1";
  const auto first = RunNasgrasp(run);
  ASSERT_EQ(first.exit_code, 0) << first.text;
  const auto rows = ReadTrials(dir / "out" / "trials.csv");
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& r : rows) {
    if (r.index == 2) {  // the 3rd request
      EXPECT_EQ(r.reason, FailureReason::kNoGrasp);
      EXPECT_THAT(r.detail, HasSubstr(message));
    } else {  // the detector answered (its grasp may still fail the finger check or the trial)
      EXPECT_THAT(r.detail, ::testing::Not(HasSubstr("detector failed"))) << r.index;
    }
  }
  const auto resumed = RunNasgrasp(run + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.text;
  const auto after = ReadTrials(dir / "out" / "trials.csv");
  ASSERT_EQ(after.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(TrialCsvRow(after[k]), TrialCsvRow(rows[k]));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Quirks, QuirkyCommand,
                         ::testing::Values(std::pair{"crash", "ended before replying (exit status 1)"},
                                           std::pair{"sleep", "gave no reply within 10.0"},
                                           std::pair{"garbage", "the reply is not JSON: '{not json'"}),
                         [](const auto& info) { return std::string(info.param.first); });

// The released GG-CNN's exported files are in the repository (results/models/), so this needs
// neither ../shared nor Python.
TEST(ExportedNetworkRun, TorchScriptAndOnnxGiveTheSameTrials) {
  const fs::path models = fs::path(NASGRASP_SOURCE_ROOT) / "results" / "models" / "ggcnn_cornell_released";
  const fs::path dir = FreshFolder("nasgrasp_ts_onnx");
  std::ofstream(dir / "exp.yaml") << "name: ts_onnx\nseed: 4\ndetectors:\n"
                                  << "  - {name: ts, torchscript: " << (models / "ggcnn_cornell.pt").string()
                                  << ", preset: ggcnn}\n"
                                  << "  - {name: onnx, onnx: " << (models / "ggcnn_cornell.onnx").string()
                                  << ", preset: ggcnn}\n"
                                  << "objects:\n  - {name: mug, poses: random, count: 2}\n"
                                  << "  - {name: banana, poses: random, count: 2}\n"
                                  << "outputs: {strips: none}\n";
  const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const auto rows = ReadTrials(dir / "out" / "trials.csv");
  ASSERT_EQ(rows.size(), 8u);
  int detected = 0;
  for (std::size_t k = 0; k + 1 < rows.size(); k += 2) {  // ts then onnx on each trial
    EXPECT_EQ(rows[k].success, rows[k + 1].success) << rows[k].index;
    EXPECT_NEAR(rows[k].grasp.u, rows[k + 1].grasp.u, 1e-9);
    EXPECT_NEAR(rows[k].grasp.v, rows[k + 1].grasp.v, 1e-9);
    EXPECT_NEAR(rows[k].grasp.angle_rad, rows[k + 1].grasp.angle_rad, 1e-3);
    detected += rows[k].detected;
  }
  EXPECT_GE(detected, 3);  // a real network finds grasps on these objects
  fs::remove_all(dir);
}

// The released GG-CNN (1 channel, 300 px) under preset grconvnet (4 channels, 224 px) is refused
// before a run folder exists, through ONNX's declared input and TorchScript's probe alike.
TEST(ExportedNetworkRun, ANetworkWhoseInputDoesNotMatchItsPresetIsRefused) {
  const fs::path models = fs::path(NASGRASP_SOURCE_ROOT) / "results" / "models" / "ggcnn_cornell_released";
  const fs::path dir = FreshFolder("nasgrasp_wrong_preset");
  const std::pair<const char*, const char*> cases[] = {
      {"onnx: ggcnn_cornell.onnx", "its input is declared [1,1,300,300]"},
      {"torchscript: ggcnn_cornell.pt", "expected input[1, 4, 224, 224] to have 1 channels"}};
  for (const auto& [entry, says] : cases) {
    std::ofstream(dir / "exp.yaml") << "name: wrong\ndetectors:\n  - {name: released, "
                                    << std::string(entry).replace(std::string(entry).find(' ') + 1, 0,
                                                                  models.string() + "/")
                                    << ", preset: grconvnet}\nobjects:\n  - {name: mug, poses: random, count: 1}\n";
    const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(run.exit_code, 2) << run.text;
    EXPECT_THAT(run.text, HasSubstr("detector 'released'"));
    EXPECT_THAT(run.text, HasSubstr(says));
    EXPECT_THAT(run.text, HasSubstr("preset grconvnet gives [1,4,224,224]"));
    EXPECT_FALSE(fs::exists(dir / "out")) << entry;
  }
  fs::remove_all(dir);
}

// A `command:` detector that never answers (here it exits 3 at once, saying why on stderr) stops
// the run with exit 2 naming it and its stderr, instead of recording every trial as no_grasp.
TEST(CommandRun, ACommandThatNeverAnswersStopsTheRun) {
  const fs::path dir = FreshFolder("nasgrasp_dead_command");
  std::ofstream(dir / "exp.yaml")
      << "name: dead\ndetectors:\n  - {name: broken, command: \"echo no module named torch >&2; exit 3\"}\n"
      << "objects:\n  - {name: can, poses: random, count: 8}\noutputs: {strips: none}\n";
  const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string() + " --jobs 2");
  EXPECT_EQ(run.exit_code, 2) << run.text;
  EXPECT_THAT(run.text, HasSubstr("detector 'broken' answered none of its first 3 requests"));
  EXPECT_THAT(run.text, HasSubstr("its stderr ends: no module named torch"));
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_LT(ReadTrials(dir / "out" / "trials.csv").size(), 8u);  // stopped, not run to the end
  fs::remove_all(dir);
}

TEST(CommandRun, PythonAntipodalGivesTheCppBaselinesGrasps) {
  if (testing::PythonWithNumpyAndCv().empty()) GTEST_SKIP() << "no /usr/bin/python3 with numpy and cv2";
  const fs::path dir = FreshFolder("nasgrasp_antipodal_py");
  const auto run = RunNasgrasp("run " + std::string(NASGRASP_SOURCE_ROOT) + "/examples/antipodal_python.yaml --out " +
                               (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  const auto rows = ReadTrials(dir / "out" / "trials.csv");
  ASSERT_EQ(rows.size(), 24u);
  for (std::size_t k = 0; k + 1 < rows.size(); k += 2) {  // antipodal_cpp then antipodal_py
    ASSERT_EQ(rows[k].detector, "antipodal_cpp");
    ASSERT_EQ(rows[k + 1].detector, "antipodal_py");
    EXPECT_EQ(rows[k].detected, rows[k + 1].detected) << rows[k].index;
    EXPECT_NEAR(rows[k].grasp.u, rows[k + 1].grasp.u, 1.0) << rows[k].index;
    EXPECT_NEAR(rows[k].grasp.v, rows[k + 1].grasp.v, 1.0) << rows[k].index;
    EXPECT_NEAR(rows[k].grasp.angle_rad, rows[k + 1].grasp.angle_rad, M_PI / 180) << rows[k].index;
    EXPECT_NEAR(rows[k].grasp.opening_px, rows[k + 1].grasp.opening_px, 1.0) << rows[k].index;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
