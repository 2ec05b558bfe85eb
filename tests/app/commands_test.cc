// The commands no other test runs, each through the command line as a user runs it, each checked
// on what it prints or writes: info, objects list and make-meshes, model bench, the dataset's
// stats, info, show and agreement on a generated set, train and eval on it, run --shard with
// merge (and merge's refusals), check's refusals and --compare, model info's and init's --input
// and --rsc, physics-check --quick, and results-table --check and --update.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::RunNasgrasp;
using nasgrasp::testing::JsonIn;

// A folder of its own for each test (ctest runs them as parallel processes).
class CommandsTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = nasgrasp::testing::FreshTestFolder("nasgrasp_commands_"); }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const std::string& name) const { return (root_ / name).string(); }
  // A 3-scene generated dataset (about 9 s on 2 cores); the generator's exit code.
  int Generate() const {
    return RunNasgrasp("--quiet dataset generate --out " + Dir("ds") + " --scenes 3 --seed 2 --jobs 2").exit_code;
  }
  fs::path root_;
};

TEST_F(CommandsTest, InfoNamesTheLinkedLibrariesAndTheVersions) {
  const auto out = RunNasgrasp("info");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  for (const char* line : {"bullet: 3.", "eigen: 3.", "nasgrasp: ", "physics_version: ", "look_version: "}) {
    EXPECT_THAT(out.text, HasSubstr(line));
  }
}

TEST_F(CommandsTest, ObjectsListShowsEveryCatalogueObject) {
  const auto out = RunNasgrasp("objects list");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  for (const char* name : {"carton", "hammer", "ring", "star", "sponge", "glass", "cable"}) {
    EXPECT_THAT(out.text, HasSubstr(name));
  }
}

// The procedural meshes rebuilt equal the shipped ones (to the shipped files' 6 digits).
TEST_F(CommandsTest, MakeMeshesRebuildsTheShippedMeshes) {
  const auto out = RunNasgrasp("objects make-meshes --out " + Dir("meshes"));
  ASSERT_EQ(out.exit_code, 0) << out.text;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(Dir("meshes"))) {
    const fs::path shipped = fs::path(NASGRASP_SOURCE_ROOT) / "objects" / "meshes" / entry.path().filename();
    ASSERT_TRUE(fs::exists(shipped)) << shipped;
    std::ifstream a(entry.path()), b(shipped);
    std::string la, lb;
    int vertices = 0;
    while (std::getline(a, la) && std::getline(b, lb)) {
      if (la.rfind("v ", 0) != 0) {
        EXPECT_EQ(la, lb) << entry.path().filename();
        continue;
      }
      std::istringstream va(la.substr(2)), vb(lb.substr(2));
      for (int k = 0; k < 3; ++k) {
        double x = 0, y = 0;
        va >> x;
        vb >> y;
        EXPECT_NEAR(x, y, 1e-6) << entry.path().filename() << ": " << la << " / " << lb;
      }
      ++vertices;
    }
    EXPECT_FALSE(std::getline(a, la) || std::getline(b, lb)) << entry.path().filename() << ": lengths differ";
    EXPECT_GE(vertices, 8) << entry.path().filename();  // a box has 8
    ++files;
  }
  EXPECT_EQ(files, 14);  // the 10 targets, 3 distractors and the glass
}

TEST_F(CommandsTest, ModelBenchTimesEachArchitecture) {
  const auto out = RunNasgrasp("model bench --arch ggcnn --arch B,H,SE,L,A,H,SE,K --repeats 2 --threads 1 --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const auto rows = JsonIn(out.text);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["params"], 62420);  // GG-CNN (Morrison et al. 2018): 62,420 parameters
  EXPECT_EQ(rows[0]["ratio_to_first"], 1.0);
  for (const auto& r : rows) EXPECT_GT(r["median_ms"].get<double>(), 0.0);
  EXPECT_EQ(RunNasgrasp("model bench --arch Q,Q,Q,Q,Q,Q,Q,Q").exit_code, 2);
}

// model info's --input and --rsc change exactly the layers they name, by the parameters counted
// here from the layers' definitions (model/grasp_network.cc, model/rsc_block.cc); model init
// writes a file that model info reads back as the same network.
TEST_F(CommandsTest, ModelInfoAndInitInputAndRsc) {
  auto info = [](const std::string& flags) {
    const auto out = RunNasgrasp("model info --json --arch B,H,SE,L,A,H,SE,K " + flags);
    EXPECT_EQ(out.exit_code, 0) << out.text;
    return JsonIn(out.text);
  };
  // The stem: a bias-free 3x3 convolution to 32 channels, 9 x 32 weights per input channel.
  const auto rgbd = info("--input rgbd"), rgb = info("--input rgb"), depth = info("--input depth");
  EXPECT_EQ(rgbd["params"].get<int>() - depth["params"].get<int>(), 3 * 9 * 32);
  EXPECT_EQ(rgb["params"].get<int>() - depth["params"].get<int>(), 2 * 9 * 32);
  EXPECT_EQ(depth["flops_input"], "1x1x224x224");
  EXPECT_EQ(rgb["input"], "rgb");

  // Model II's two reductions double the stem's 32 channels twice: the RSC blocks see c = 128,
  // each branch c/2 = 64. Conv branch: depthwise 3x3 (9h), pointwise 1x1 (h^2), batch norm (2h).
  // Swin branch: two layers of two layer norms (4h), qkv (3h^2 + 3h), projection and two MLP
  // layers (3h^2 + 3h), a 13 x 13 x 2 head position-bias table.
  const int h = 64;
  const int conv_branch = 9 * h + h * h + 2 * h;
  const int swin_branch = 2 * (4 * h + 6 * h * h + 6 * h + 13 * 13 * 2);
  std::map<std::string, int> rsc_params;
  for (const char* variant : {"full", "conv", "swin", "none"}) {
    const auto j = info(std::string("--rsc ") + variant);
    EXPECT_EQ(j["rsc"], variant);
    int block = -1;
    for (const auto& layer : j["layers"]) {
      if (layer["name"] != "rsc0") continue;
      block = layer["params"].get<int>();
      EXPECT_THAT(layer["structure"].get<std::string>(),
                  HasSubstr(std::string(variant) == "none" ? "identity" : std::string(variant) == "conv" ? "conv only"
                            : std::string(variant) == "swin" ? "Swin only" : "RSC: C/2 dw3x3"));
    }
    rsc_params[variant] = block;
  }
  EXPECT_EQ(rsc_params["none"], 0);
  EXPECT_EQ(rsc_params["full"] - rsc_params["swin"], conv_branch);
  EXPECT_EQ(rsc_params["full"] - rsc_params["conv"], swin_branch);
  EXPECT_EQ(rsc_params["full"], info("")["layers"][10]["params"].get<int>());  // rsc0 after stem, bn, 8 cells

  const auto init = RunNasgrasp("model init --seed 2 --input depth --rsc swin --out " + Dir("m.pt"));
  ASSERT_EQ(init.exit_code, 0) << init.text;
  const auto read = RunNasgrasp("model info --json --model " + Dir("m.pt"));
  ASSERT_EQ(read.exit_code, 0) << read.text;
  const auto file = JsonIn(read.text), flags = info("--input depth --rsc swin");
  EXPECT_EQ(file["input"], "depth");
  EXPECT_EQ(file["rsc"], "swin");
  EXPECT_EQ(file["params"], flags["params"]);
  EXPECT_EQ(file["layers"], flags["layers"]);
  for (const char* bad : {"--input rgbx", "--rsc half"}) {
    const auto refused = RunNasgrasp(std::string("model init ") + bad + " --out " + Dir("bad.pt"));
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_THAT(refused.text, HasSubstr(std::string(bad).substr(std::string(bad).find(' ') + 1))) << refused.text;
    EXPECT_FALSE(fs::exists(Dir("bad.pt")));
  }
}

// physics-check --quick: the friction law of the three primitives at 20 N per pad (held iff
// m g < 2 mu F, mu = pad 1.0 x object 0.8) and the nine light-object rows, nothing else; each passes.
TEST_F(CommandsTest, PhysicsCheckQuickRunsTheFrictionLawAndTheLightObjects) {
  const auto out = RunNasgrasp("physics-check --quick --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const auto rows = JsonIn(out.text);
  ASSERT_EQ(rows.size(), 12u);
  int friction = 0, light = 0;
  for (const auto& row : rows) {
    const std::string scenario = row["scenario"];
    EXPECT_TRUE(row["pass"].get<bool>()) << scenario;
    if (scenario.rfind("friction law: ", 0) == 0) {
      ++friction;
      EXPECT_THAT(scenario, HasSubstr(", 20 N per pad, mu 0.80"));
      EXPECT_NEAR(row["analytic"].get<double>(), 2 * 0.8 * 20.0 / 9.81, 1e-9);
    } else if (scenario.rfind("light object: ", 0) == 0) {
      ++light;
      EXPECT_EQ(row["simulated"], 3.0) << scenario;  // every grip of 3 held
    }
  }
  EXPECT_EQ(friction, 3);
  EXPECT_EQ(light, 9);
}

// results-table --check fails on a document whose table was edited and names the command that
// mends it; --update rewrites only the table, after which --check passes.
TEST_F(CommandsTest, ResultsTableCheckAndUpdate) {
  const std::string results = std::string(NASGRASP_SOURCE_ROOT) + "/results";
  const std::string readme = nasgrasp::testing::ReadText(std::string(NASGRASP_SOURCE_ROOT) + "/README.md");
  const std::string marker = "<!-- results-table";
  const auto table_at = readme.find(marker);
  ASSERT_NE(table_at, std::string::npos);
  // One count in the table edited ("96/100" read as "961/100"): a table no baseline gives.
  std::string edited = readme;
  const auto cell = edited.find("/100", table_at);
  ASSERT_NE(cell, std::string::npos);
  edited.insert(cell, "1");
  std::ofstream(Dir("doc.md")) << edited;
  const auto differs = RunNasgrasp("results-table --results " + results + " --check " + Dir("doc.md"));
  EXPECT_EQ(differs.exit_code, 1) << differs.text;
  EXPECT_THAT(differs.text, HasSubstr("results-table --update " + Dir("doc.md")));
  const auto update = RunNasgrasp("results-table --results " + results + " --update " + Dir("doc.md"));
  ASSERT_EQ(update.exit_code, 0) << update.text;
  EXPECT_EQ(nasgrasp::testing::ReadText(Dir("doc.md")), readme);
  EXPECT_EQ(RunNasgrasp("results-table --results " + results + " --check " + Dir("doc.md")).exit_code, 0);
  const auto table = RunNasgrasp("results-table --results " + results);
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(readme.find(table.text), std::string::npos) << "the printed table is the README's";
}

// dataset stats, info and show on a generated set, then train and eval on it.
TEST_F(CommandsTest, DatasetCommandsAndTrainAndEvalOnAGeneratedSet) {
  ASSERT_EQ(Generate(), 0);
  const auto stats = RunNasgrasp("dataset stats " + Dir("ds") + " --json");
  ASSERT_EQ(stats.exit_code, 0) << stats.text;
  const auto s = JsonIn(stats.text);
  EXPECT_EQ(s["scenes"], 3);
  EXPECT_EQ(s["failed_scenes"], 0);
  EXPECT_EQ(s["experiment_objects"], 0);
  EXPECT_TRUE(fs::exists(Dir("ds") + "/_stats/contact_sheet.png"));
  const auto info = RunNasgrasp("dataset info sim:" + Dir("ds") + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.text;
  const auto i = JsonIn(info.text);
  EXPECT_EQ(i["samples"], 3);
  EXPECT_EQ(i["positive_grasps"], s["positives"]);  // two readers of the same labels
  const auto show = RunNasgrasp("dataset show sim:" + Dir("ds") + " --out " + Dir("show") + " --count 2");
  ASSERT_EQ(show.exit_code, 0) << show.text;
  int images = 0;
  for (const auto& e : fs::directory_iterator(Dir("show"))) images += !cv::imread(e.path().string()).empty();
  EXPECT_EQ(images, 2);
  EXPECT_EQ(RunNasgrasp("dataset info sim:" + Dir("nowhere")).exit_code, 2);

  const auto train = RunNasgrasp("--quiet train --arch ggcnn --data sim:" + Dir("ds") +
                                 " --epochs 1 --batch 2 --split image:3:0 --out " + Dir("train"));
  ASSERT_EQ(train.exit_code, 0) << train.text;
  for (const char* f : {"model.pt", "log.csv", "loss.png", "config.json"}) {
    EXPECT_TRUE(fs::exists(Dir("train") + "/" + f)) << f;
  }
  const auto eval = RunNasgrasp("eval --model " + Dir("train") + "/model.pt --data sim:" + Dir("ds") + " --json");
  ASSERT_EQ(eval.exit_code, 0) << eval.text;
  const auto e = JsonIn(eval.text);
  ASSERT_EQ(e["models"].size(), 1u);
  EXPECT_EQ(e["models"][0]["n"], 3);
  EXPECT_EQ(e["models"][0]["params"], 62420);
  EXPECT_EQ(RunNasgrasp("eval --model " + Dir("nowhere.pt") + " --data sim:" + Dir("ds")).exit_code, 2);
}

TEST_F(CommandsTest, AgreementComparesTheLabellerWithTheTrial) {
  const auto out = RunNasgrasp("--quiet dataset agreement --scenes 1 --candidates 3 --seed 2 --json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const auto a = JsonIn(out.text);
  EXPECT_EQ(a["candidates"], 3);
  EXPECT_GE(a["agreement"].get<double>(), 0.0);
  EXPECT_LE(a["agreement"].get<double>(), 1.0);
}

// Two shards merged give one run's rows; a missing shard and a missing baseline are refused.
TEST_F(CommandsTest, ShardsMergeAndCheckRefusesWhatItCannotCompare) {
  std::ofstream(Dir("exp.yaml")) << "name: cmd\nseed: 4\ndetectors:\n  - {baseline: antipodal}\n  - {baseline: hint}\n"
                                 << "objects:\n  - {name: box, poses: random, count: 2}\noutputs: {strips: none}\n";
  for (const char* shard : {"0/2", "1/2"}) {
    const auto run = RunNasgrasp("--quiet run " + Dir("exp.yaml") + " --shard " + shard + " --out " + Dir("s") +
                                 std::string(1, shard[0]));
    ASSERT_EQ(run.exit_code, 0) << run.text;
  }
  const auto missing = RunNasgrasp("merge " + Dir("s0") + " --out " + Dir("merged"));
  EXPECT_EQ(missing.exit_code, 2) << missing.text;
  EXPECT_THAT(missing.text, HasSubstr("shard 1/2 is missing"));
  const auto merged = RunNasgrasp("merge " + Dir("s0") + " " + Dir("s1") + " --out " + Dir("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.text;
  EXPECT_THAT(merged.text, HasSubstr("cmd: "));
  const auto whole = RunNasgrasp("--quiet run " + Dir("exp.yaml") + " --out " + Dir("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.text;
  const auto rows = [](const std::string& dir) {
    nlohmann::json s;
    std::ifstream(dir + "/summary.json") >> s;
    return s["per_detector"].dump();
  };
  EXPECT_EQ(rows(Dir("merged")), rows(Dir("whole")));
  // The merged run is a baseline of the whole run: the same experiment and detectors.
  EXPECT_EQ(RunNasgrasp("check " + Dir("whole") + " --baseline " + Dir("merged") + "/summary.json").exit_code, 0);
  const auto no_baseline = RunNasgrasp("check " + Dir("whole") + " --baseline " + Dir("nowhere.json"));
  EXPECT_EQ(no_baseline.exit_code, 2);
  EXPECT_THAT(no_baseline.text, HasSubstr("nowhere.json"));
  // --compare: the hand-picked grasps are not significantly above the antipodal ones on 2 trials.
  const auto compare = RunNasgrasp("check " + Dir("whole") + " --compare hint,antipodal");
  EXPECT_EQ(compare.exit_code, 1) << compare.text;
  EXPECT_THAT(compare.text, HasSubstr("hint is not significantly above antipodal"));
  const auto unknown = RunNasgrasp("check " + Dir("whole") + " --compare hint,ggcnn");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.text, HasSubstr("detector 'ggcnn' is not in this run"));
}

// `check` of a sweep folder goes value by value (SweepTest has the decisions); --compare needs a
// value's own run.
TEST_F(CommandsTest, CheckOfASweepGoesValueByValue) {
  std::ofstream(Dir("sweep.yaml")) << "name: cmd_sweep\nseed: 4\ndetector: {baseline: hint}\n"
                                   << "objects:\n  - {name: box, poses: random, count: 1}\noutputs: {strips: none}\n"
                                   << "sweep: {field: trial.force_limit_n, values: [10, 40]}\n";
  ASSERT_EQ(RunNasgrasp("--quiet run " + Dir("sweep.yaml") + " --out " + Dir("sw")).exit_code, 0);
  const auto check = RunNasgrasp("check " + Dir("sw") + " --baseline " + Dir("sw"));
  EXPECT_EQ(check.exit_code, 0) << check.text;
  EXPECT_THAT(check.text, HasSubstr("trial.force_limit_n = 40:"));
  EXPECT_THAT(check.text, HasSubstr("no significant drop at any value"));
  const auto compare = RunNasgrasp("check " + Dir("sw") + " --compare hint,antipodal");
  EXPECT_EQ(compare.exit_code, 2);
  EXPECT_THAT(compare.text, HasSubstr("is a sweep; compare within one value's run"));
}

}  // namespace
}  // namespace nasgrasp
