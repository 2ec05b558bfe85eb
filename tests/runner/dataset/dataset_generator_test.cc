// The simulated dataset: scenes written in Jacquard's format that the loader reads back, every
// successful grasp centred on an object, the same seed giving the same files whatever the number
// of workers, a rerun skipping what is done and redoing what a kill left half-written, a scene
// rebuilt from its saved description giving the same labels, no experiment object by default.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/grasp_dataset.h"
#include "runner/dataset/dataset_generator.h"
#include "sim/physics/world.h"
#include "tests/support/small_dataset.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

DatasetGeneratorConfig Small(const fs::path& out) { return testing::SmallDatasetConfig(out.string()); }

TEST(DatasetGeneratorTest, ScenesReadBackWithGraspsOnTheObject) {
  const fs::path a = fs::temp_directory_path() / "nasgrasp_gen_a", b = fs::temp_directory_path() / "nasgrasp_gen_b";
  fs::remove_all(a);
  fs::remove_all(b);
  EXPECT_EQ(GenerateDataset(Small(a), 2), 2);
  EXPECT_EQ(GenerateDataset(Small(b), 1), 2);  // one worker instead of two: same files
  const auto refs = IndexDataset("sim:" + a.string());
  ASSERT_EQ(refs.size(), 2u);
  for (const auto& ref : refs) {
    const GraspSample s = LoadSample(ref);
    EXPECT_EQ(s.rgb.size(), cv::Size(640, 480));
    ASSERT_FALSE(s.mask.empty());
    for (const auto& g : s.positives) {
      EXPECT_GT(s.mask.at<uchar>(static_cast<int>(std::lround(g.v)), static_cast<int>(std::lround(g.u))), 0)
          << ref.id << " grasp at " << g.u << ", " << g.v;
    }
    const fs::path folder = fs::path(ref.grasps_path).parent_path();
    const std::string stem = fs::path(ref.grasps_path).filename().string();
    const std::string attempts_file = stem.substr(0, stem.size() - 11) + "_attempts.csv";
    const std::string text = ReadAll(folder / attempts_file);
    // Six planned candidates, each with its outcome; at most two positives re-tested.
    int executed = 0, retests = 0, rows = 0;
    std::stringstream lines(text);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      ++rows;
      retests += line.find(",1,success,") != std::string::npos || line.find(",1,failure,") != std::string::npos;
      executed += line.find(",0,failure,none,") == std::string::npos;
    }
    EXPECT_LE(retests, 2);
    EXPECT_TRUE(executed - retests == 6 || rows == 30 + retests) << text;
    EXPECT_EQ(ReadAll(ref.grasps_path),
              ReadAll(b / fs::relative(ref.grasps_path, a)));  // deterministic in the seed
    EXPECT_EQ(text, ReadAll(b / fs::relative(folder / attempts_file, a)));
  }
  // A rerun finds everything done.
  const auto before = fs::last_write_time(refs[0].grasps_path);
  EXPECT_EQ(GenerateDataset(Small(a), 2), 2);
  EXPECT_EQ(fs::last_write_time(refs[0].grasps_path), before);
}

TEST(DatasetGeneratorTest, AKilledRunResumesWithEverySceneExactlyOnce) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_gen_kill", whole = fs::temp_directory_path() / "nasgrasp_gen_whole";
  fs::remove_all(dir);
  fs::remove_all(whole);
  DatasetGeneratorConfig config = Small(dir);
  config.scenes = 3;
  ASSERT_EQ(GenerateDataset(config, 2), 3);
  DatasetGeneratorConfig uninterrupted = Small(whole);
  uninterrupted.scenes = 3;
  ASSERT_EQ(GenerateDataset(uninterrupted, 1), 3);
  // What a kill while scene 1 was being written leaves: its images, no grasps, no marker, a
  // temporary file.
  const auto refs = IndexDataset("sim:" + dir.string());
  ASSERT_EQ(refs.size(), 3u);
  const GraspSampleRef& killed = refs[1];
  const std::string text = ReadAll(killed.grasps_path);
  fs::remove(killed.grasps_path);
  const std::string name = fs::path(killed.grasps_path).filename().string();
  ASSERT_TRUE(fs::remove(dir / "_done" / name.substr(0, name.find('_'))));
  const fs::path stale = fs::path(killed.grasps_path).parent_path() / (".tmp_123_" + fs::path(killed.grasps_path).filename().string());
  { std::ofstream(stale) << "half"; }
  EXPECT_EQ(IndexDataset("sim:" + dir.string()).size(), 2u);
  EXPECT_EQ(GenerateDataset(config, 2), 3);
  const auto resumed = IndexDataset("sim:" + dir.string());
  ASSERT_EQ(resumed.size(), 3u);
  for (const auto& ref : resumed) {
    EXPECT_EQ(ReadAll(ref.grasps_path), ReadAll(whole / fs::relative(ref.grasps_path, dir))) << ref.id;
  }
  EXPECT_EQ(ReadAll(killed.grasps_path), text);
}

// A folder records the settings its labels depend on; a resume with others (another seed, the
// footprint rule sim_v2 was labelled with) is refused naming the field, before anything is written.
TEST(DatasetGeneratorTest, AResumeWithOtherSettingsIsRefusedNamingTheField) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_gen_settings";
  fs::remove_all(dir);
  const DatasetGeneratorConfig config = Small(dir);
  RecordOrCheckSettings(config);
  const std::string recorded = ReadAll(dir / "_dataset.yaml");
  EXPECT_NE(recorded.find("footprint_filter: median"), std::string::npos) << recorded;
  RecordOrCheckSettings(config);  // the same settings: fine
  DatasetGeneratorConfig other = config;
  other.seed = 12;
  other.pixel_grasp.footprint_filter = "none";
  try {
    GenerateDataset(other, 1);
    ADD_FAILURE() << "a resume with another seed was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("_dataset.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("seed: 11 -> 12"), std::string::npos) << what;
    EXPECT_NE(what.find("footprint_filter: median -> none"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "_done"));
  EXPECT_EQ(ReadAll(dir / "_dataset.yaml"), recorded);
  // Scenes without the file: the settings are unknown.
  fs::remove(dir / "_dataset.yaml");
  fs::create_directories(dir / "_done");
  { std::ofstream(dir / "_done" / "0") << "ok"; }
  EXPECT_THROW(RecordOrCheckSettings(config), std::runtime_error);
}

TEST(DatasetGeneratorTest, APhysicsBlowUpFailsOnlyItsSceneAndIsNotRetried) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_gen_nan";
  fs::remove_all(dir);
  DatasetGeneratorConfig config = Small(dir);
  config.scenes = 3;
  config.inject_nan_scenes = {1};
  EXPECT_EQ(GenerateDataset(config, 2), 3);  // all three are done: two written, one failed
  const auto failed = FailedScenes(config);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].first, 1);
  EXPECT_NE(failed[0].second.find("not finite"), std::string::npos) << failed[0].second;
  EXPECT_EQ(IndexDataset("sim:" + dir.string()).size(), 2u);
  // A resume does not try the failed scene again.
  const SceneSummary again = GenerateScene(config, 1, nullptr);
  EXPECT_TRUE(again.skipped);
}

TEST(DatasetGeneratorTest, ADatasetReachedThroughSymbolicLinksLoads) {
  const fs::path real = fs::temp_directory_path() / "nasgrasp_gen_real";
  const fs::path linked = fs::temp_directory_path() / "nasgrasp_gen_linked";
  fs::remove_all(real);
  fs::remove_all(linked);
  EXPECT_EQ(GenerateDataset(Small(real), 2), 2);
  // The layout people make by hand: a folder of links to object folders elsewhere.
  fs::create_directories(linked);
  for (const auto& e : fs::directory_iterator(real)) {
    if (e.is_directory() && e.path().filename().string()[0] != '_') {
      fs::create_directory_symlink(e.path(), linked / e.path().filename());
    }
  }
  EXPECT_EQ(IndexDataset("sim:" + linked.string()).size(), 2u);
  fs::remove_all(linked);
  fs::create_directory_symlink(real, linked);  // and the dataset folder itself a link
  EXPECT_EQ(IndexDataset("sim:" + linked.string()).size(), 2u);
  EXPECT_EQ(IndexDataset("jacquard:" + linked.string()).size(), 2u);
}

// `text` without its line that starts with `key` (a settings file as an older build wrote it).
std::string WithoutLine(std::string text, const std::string& key) {
  const std::size_t start = text.find(key);
  return start == std::string::npos ? text : text.erase(start, text.find('\n', start) - start + 1);
}

// `--textures` draws each scene's look from a stream of its own: the same scene, the same depth
// and the same labels, other colours; the look is saved with the scene.
TEST(DatasetGeneratorTest, TexturesChangeTheColoursOnly) {
  const fs::path plain_dir = fs::temp_directory_path() / "nasgrasp_gen_plain",
                 textured_dir = fs::temp_directory_path() / "nasgrasp_gen_textured";
  fs::remove_all(plain_dir);
  fs::remove_all(textured_dir);
  DatasetGeneratorConfig plain = Small(plain_dir), textured = Small(textured_dir);
  plain.scenes = textured.scenes = 1;
  textured.draw.textures = true;
  ASSERT_EQ(GenerateDataset(plain, 1), 1);
  ASSERT_EQ(GenerateDataset(textured, 1), 1);
  const auto a = IndexDataset("sim:" + plain_dir.string()), b = IndexDataset("sim:" + textured_dir.string());
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(fs::relative(a[0].grasps_path, plain_dir), fs::relative(b[0].grasps_path, textured_dir));
  EXPECT_EQ(ReadAll(a[0].grasps_path), ReadAll(b[0].grasps_path));
  EXPECT_EQ(ReadAll(a[0].depth_path), ReadAll(b[0].depth_path));
  EXPECT_NE(ReadAll(a[0].rgb_path), ReadAll(b[0].rgb_path));
  const std::string stem = b[0].grasps_path.substr(0, b[0].grasps_path.size() - 11);
  const DatasetScene scene = ReadSceneJson(stem + "_scene.json");
  EXPECT_TRUE(scene.look.textures);
  EXPECT_EQ(scene.materials.size(), scene.objects.size());
  EXPECT_EQ(SceneJson(scene), ReadAll(stem + "_scene.json"));  // reads back what it wrote
  const std::string recorded = ReadAll(textured_dir / "_dataset.yaml");
  EXPECT_NE(recorded.find("textures: true"), std::string::npos) << recorded;
  EXPECT_NE(recorded.find("look_version: " + std::to_string(kLookVersion)), std::string::npos) << recorded;
  EXPECT_NE(ReadAll(plain_dir / "_dataset.yaml").find("look_version: 0"), std::string::npos);
  // A textured folder of look version 1 has no look_version line: its shadows and ambient
  // occlusion came from another renderer, and a resume is refused.
  { std::ofstream(textured_dir / "_dataset.yaml") << WithoutLine(recorded, "look_version"); }
  EXPECT_THROW(RecordOrCheckSettings(textured), std::runtime_error);
  // So is a plain folder labelled before setting 11's physics (no physics_version line).
  const std::string plain_recorded = ReadAll(plain_dir / "_dataset.yaml");
  ASSERT_NE(plain_recorded.find("physics_version: " + std::to_string(kPhysicsVersion)), std::string::npos)
      << plain_recorded;
  EXPECT_NO_THROW(RecordOrCheckSettings(plain));
  { std::ofstream(plain_dir / "_dataset.yaml") << WithoutLine(plain_recorded, "physics_version"); }
  EXPECT_THROW(RecordOrCheckSettings(plain), std::runtime_error);
}

// Last in the file: it renders in this process, and a worker forked after that would inherit
// llvmpipe's state without its threads and hang (ctest runs every test in a process of its own).
TEST(DatasetGeneratorTest, ASceneRebuiltFromItsSavedDescriptionGivesTheSameLabels) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_gen_rebuild";
  fs::remove_all(dir);
  DatasetGeneratorConfig config = Small(dir);
  config.scenes = 1;
  ASSERT_EQ(GenerateDataset(config, 1), 1);
  const auto refs = IndexDataset("sim:" + dir.string());
  ASSERT_EQ(refs.size(), 1u);
  const std::string stem = refs[0].grasps_path.substr(0, refs[0].grasps_path.size() - 11);
  RendererCache renderers;
  const PreparedScene scene = RebuildScene(config, stem + "_scene.json", &renderers);
  ASSERT_FALSE(scene.problem);
  std::stringstream lines(ReadAll(stem + "_attempts.csv"));
  std::string line;
  std::getline(lines, line);
  int compared = 0;
  for (const DenseCandidate& c : scene.candidates) {
    do {
      ASSERT_TRUE(std::getline(lines, line));
    } while (line.find(",1,success,") != std::string::npos || line.find(",1,failure,") != std::string::npos);
    if (!c.plan.command) continue;
    const TrialResult result = scene.labeller->Label(*c.plan.command, c.target);
    EXPECT_NE(line.find(result.grasp.success ? ",success," : ",failure,"), std::string::npos) << line;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
  // The objects are procedural ones, saved with the dataset; none is an experiment object.
  for (const auto& o : scene.scene.objects) EXPECT_EQ(o.source.rfind("procedural:", 0), 0u) << o.source;
}

}  // namespace
}  // namespace nasgrasp
