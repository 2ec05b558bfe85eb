// Experiment files: the shipped ones load; a malformed file, unknown objects and detectors, a
// missing model file and impossible poses are all rejected at once, naming the file and field.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/experiment_file.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

std::string Write(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ExperimentFileTest, RandomPosesAreDeterministicAndInRange) {
  const std::string path = Write("exp_ok.yaml", R"(name: t
seed: 7
detector: {baseline: antipodal}
objects:
  - {name: box, poses: random, count: 5, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [0, 1]}
  - {name: mug, poses: [[0.5, 0.0, 0.3], [0.52, 0.01, 1.0]]}
trial: {force_limit_n: 20}
)");
  const Experiment a = LoadExperiment(path), b = LoadExperiment(path);
  ASSERT_EQ(a.objects.size(), 2u);
  ASSERT_EQ(a.objects[0].poses.list.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(a.objects[0].poses.list[k].x, b.objects[0].poses.list[k].x);
    EXPECT_GE(a.objects[0].poses.list[k].x, 0.45);
    EXPECT_LE(a.objects[0].poses.list[k].yaw, 1.0);
  }
  EXPECT_EQ(a.TrialCount(), 7);
  EXPECT_EQ(a.trial.robot.gripper.force_limit_n, 20.0);
  EXPECT_EQ(a.detectors[0].name, "antipodal");
  EXPECT_NE(ResolvedYaml(a).find("poses"), std::string::npos);
}

TEST(ExperimentFileTest, EveryProblemIsNamedWithTheFileAndField) {
  const std::string path = Write("exp_bad.yaml", R"(name: bad
detectors:
  - {name: a, model: no_such_model.pt}
  - {name: b, baseline: oracle}
objects:
  - {name: teapot, count: 3}
  - {name: box, poses: [[3.0, 0.0, 0.0]]}
trial: {force_limit_n: -1, lift: 0.2}
)");
  const std::string message = ErrorOf([&] { LoadExperiment(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("detectors[0].model: no such model file"));
  EXPECT_THAT(message, HasSubstr("detectors[1].baseline: unknown baseline 'oracle' (valid: antipodal, hint)"));
  EXPECT_THAT(message, HasSubstr("objects[0].name: unknown object 'teapot' (valid: box, cylinder, sphere, carton"));
  EXPECT_THAT(message, HasSubstr("objects[1].poses[0]: impossible pose"));
  EXPECT_THAT(message, HasSubstr("trial.force_limit_n: must be in (0, 250] (got -1)"));
  EXPECT_THAT(message, HasSubstr("trial.lift: unknown field (valid: force_limit_n, lift_height_m"));
}

TEST(ExperimentFileTest, MalformedYamlNamesTheLine) {
  const std::string path = Write("exp_malformed.yaml", "name: x\nobjects: [\n");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(path); }), HasSubstr("malformed YAML at line"));
}

TEST(ExperimentFileTest, ShippedExperimentsLoad) {
  for (const char* name : {"targets", "targets_hint", "distractors", "deformables", "unseen", "compare", "compare_300",
                           "ggcnn_released",
                           "ggcnn_released_cornell_kinect", "ggcnn_released_oblique_d435"}) {
    const fs::path path = fs::path(NASGRASP_SOURCE_ROOT) / "experiments" / (std::string(name) + ".yaml");
    EXPECT_EQ(ErrorOf([&] { LoadExperiment(path.string()); }), "") << name;
  }
  // 5 objects x 10 poses, model II as predicted and with the planner.
  const Experiment soft = LoadExperiment((fs::path(NASGRASP_SOURCE_ROOT) / "experiments/deformables.yaml").string());
  EXPECT_EQ(soft.TrialCount(), 100);
  EXPECT_EQ(PixelGraspFor(soft, soft.detectors[0]).grasp_centre, "pixel");
  EXPECT_FALSE(PixelGraspFor(soft, soft.detectors[0]).finger_check);
  // The example that needs no generated files (grconvnet_style.yaml names exported ones).
  const Experiment example =
      LoadExperiment((fs::path(NASGRASP_SOURCE_ROOT) / "examples" / "antipodal_python.yaml").string());
  EXPECT_EQ(example.detectors[1].workdir, (fs::path(NASGRASP_SOURCE_ROOT) / "examples").lexically_normal().string());
}

// Every field away from its default, the ones the old writer dropped among them.
Experiment Unusual() {
  const std::string path = Write("exp_unusual.yaml", R"(name: unusual
seed: 12345678901234
crop_size: 200
detectors:
  - {name: a, baseline: antipodal}
  - {baseline: hint}
camera:
  position: [0.45, 0.05, 0.8]
  target: [0.5, 0.0, 0.01]
  intrinsics: {width: 320, height: 240, fx: 300.5, fy: 301.25, near: 0.07, far: 3.5}
  noise: {enabled: true, sigma_base_m: 0.0015, sigma_per_m2: 0.003, edge_jump_m: 0.02, edge_hole_probability: 0.25,
          invalid_fraction: 0.01, transparent: behind}
trial: {force_limit_n: 25.5, lift_height_m: 0.15, hold_time_s: 0.5, shake_amplitude_m: 0.01, shake_frequency_hz: 3,
        approach_height_m: 0.2, settle_time_s: 0.3, descend_m: 0.03, grasp_depth: centre,
        finger_clearance_m: 0.004, finger_check: false, finger_check_top_k: 3}
objects:
  - {name: box, scale: 1.2, mass_kg: 0.2, poses: random, count: 3, x: [0.45, 0.5], y: [0.0, 0.02], yaw: [0, 0.1]}
  - {name: mug, poses: [[0.5, 0.0, 0.3]]}
outputs: {strips: all, max_strips: 7}
)");
  return LoadExperiment(path);
}

TEST(ExperimentFileTest, WhatARunWritesReadsBackToTheSameExperiment) {
  const Experiment a = Unusual();
  // The fields the old writer dropped or renamed are read as given...
  EXPECT_EQ(a.camera.noise.edge_jump_m, 0.02);
  EXPECT_EQ(a.camera.noise.edge_hole_probability, 0.25);
  EXPECT_EQ(a.camera.noise.transparent, DepthSensorConfig::Transparent::kBehind);
  EXPECT_EQ(a.camera.intrinsics.near_m, 0.07);
  EXPECT_EQ(a.camera.intrinsics.far_m, 3.5);
  EXPECT_EQ(a.camera.intrinsics.cx, 159.5);  // the default follows the width
  EXPECT_EQ(a.pixel_grasp.descend_m, 0.03);
  EXPECT_EQ(a.pixel_grasp.grasp_depth, "centre");
  EXPECT_FALSE(a.pixel_grasp.finger_check);
  EXPECT_EQ(a.pixel_grasp.finger_check_top_k, 3);
  EXPECT_EQ(a.outputs.max_strips, 7);
  // ... and survive a write and a read, exactly.
  const std::string written = Write("exp_unusual_written.yaml", ResolvedYaml(a));
  const Experiment b = LoadExperiment(written);
  EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty());
  EXPECT_EQ(ResolvedYaml(b), ResolvedYaml(a));
  EXPECT_EQ(b.camera.noise.edge_jump_m, 0.02);
  EXPECT_EQ(b.camera.noise.transparent, DepthSensorConfig::Transparent::kBehind);
  EXPECT_EQ(b.camera.intrinsics.far_m, 3.5);
  EXPECT_EQ(b.pixel_grasp.descend_m, 0.03);
  EXPECT_EQ(b.trial.sequence.shake_frequency_hz, 3.0);
  ASSERT_EQ(b.objects[0].poses.list.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(b.objects[0].poses.list[k].yaw, a.objects[0].poses.list[k].yaw);
  EXPECT_TRUE(b.camera.Config().X_WC.isApprox(a.camera.Config().X_WC, 0.0));
  EXPECT_EQ(b.detectors[1].name, "hint");
}

TEST(ExperimentFileTest, DifferencesNameEveryChangedField) {
  const Experiment a = Unusual();
  Experiment b = a;
  b.camera.noise.edge_jump_m = 0.05;
  b.trial.robot.gripper.force_limit_n = 30;
  b.objects[1].poses.list[0].x = 0.51;
  const auto d = ExperimentDifferences(a, b);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_THAT(d, ::testing::Contains(HasSubstr("camera.noise.edge_jump_m: 0.02 -> 0.05")));
  EXPECT_THAT(d, ::testing::Contains(HasSubstr("trial.force_limit_n: 25.5 -> 30")));
  EXPECT_THAT(d, ::testing::Contains(HasSubstr("objects[1].poses[0][0]: 0.5 -> 0.51")));
}

// `make run` loads experiments/targets.yaml by a relative path and writes the resolved file into
// runs/targets/; a second `make run` reads that file back from there. Its model path used to be
// written relative to the working folder, so the second run failed ("no such model file").
TEST(ExperimentFileTest, AFileLoadedByARelativePathReadsBackFromTheRunFolder) {
  const fs::path cwd = fs::current_path();
  fs::current_path(NASGRASP_SOURCE_ROOT);
  const Experiment a = LoadExperiment("experiments/targets.yaml");
  const fs::path run = fs::temp_directory_path() / "nasgrasp_relative_run";
  fs::create_directories(run);
  const std::string written = (run / "experiment.yaml").string();
  std::ofstream(written) << ResolvedYaml(a);
  fs::current_path(fs::temp_directory_path());
  Experiment b;
  const std::string error = ErrorOf([&] { b = LoadExperiment(written); });
  fs::current_path(cwd);
  ASSERT_EQ(error, "");
  EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty());
  EXPECT_TRUE(fs::path(b.detectors[0].model).is_absolute()) << b.detectors[0].model;
  EXPECT_TRUE(fs::exists(b.detectors[0].model));
}

TEST(ExperimentFileTest, ShippedExperimentsRoundTrip) {
  for (const char* name : {"targets", "targets_hint", "distractors", "deformables", "unseen", "compare", "compare_300",
                           "ggcnn_released",
                           "ggcnn_released_cornell_kinect", "ggcnn_released_oblique_d435"}) {
    const Experiment a = LoadExperiment((fs::path(NASGRASP_SOURCE_ROOT) / "experiments" / (std::string(name) + ".yaml")).string());
    const Experiment b = LoadExperiment(Write(std::string("exp_rt_") + name + ".yaml", ResolvedYaml(a)));
    EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty()) << name;
  }
}

TEST(ExperimentFileTest, BadFieldValuesAreNamed) {
  const std::string path = Write("exp_bad_values.yaml", R"(detector: {baseline: antipodal}
camera: {noise: {transparent: glassy, edge_hole_probability: 2}, intrinsics: {width: wide}}
objects:
  - {name: box, poses: [[0.5, 0.0]], count: 2}
outputs: {strips: some}
)");
  const std::string message = ErrorOf([&] { LoadExperiment(path); });
  EXPECT_THAT(message, HasSubstr("camera.noise.transparent: must be one of holes, behind (got 'glassy')"));
  EXPECT_THAT(message, HasSubstr("camera.noise.edge_hole_probability: must be in [0, 1] (got 2)"));
  EXPECT_THAT(message, HasSubstr("camera.intrinsics.width: bad value 'wide' (expected a whole number)"));
  EXPECT_THAT(message, HasSubstr("objects[0].poses[0]: bad value a list (expected 3 numbers)"));
  EXPECT_THAT(message, HasSubstr("objects[0].count: unknown field"));
  EXPECT_THAT(message, HasSubstr("outputs.strips: must be one of all, failures, none (got 'some')"));
}

// `planner:` on a detector entry overrides the trial block's planning for that detector alone,
// reads back from what a run writes, and is refused where it means nothing.
TEST(ExperimentFileTest, APlannerPerDetectorOverridesTheTrialBlock) {
  const std::string path = Write("exp_planner.yaml", R"(detectors:
  - {name: as_predicted, baseline: antipodal, planner: off}
  - {name: planned, baseline: antipodal, planner: on}
  - {name: block, baseline: antipodal}
trial: {finger_check: false, grasp_centre: view_middle}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)");
  const Experiment e = LoadExperiment(path);
  const PixelGraspConfig off = PixelGraspFor(e, e.detectors[0]);
  EXPECT_FALSE(off.finger_check);
  EXPECT_EQ(off.grasp_centre, "pixel");
  const PixelGraspConfig on = PixelGraspFor(e, e.detectors[1]);
  EXPECT_TRUE(on.finger_check);
  EXPECT_EQ(on.grasp_centre, "closing_middle");
  const PixelGraspConfig block = PixelGraspFor(e, e.detectors[2]);
  EXPECT_FALSE(block.finger_check);
  EXPECT_EQ(block.grasp_centre, "view_middle");
  const Experiment again = ExperimentFromYaml(YAML::Load(ResolvedYaml(e)), path);
  EXPECT_EQ(again.detectors[0].planner, "off");
  EXPECT_EQ(again.detectors[2].planner, "");
  EXPECT_TRUE(ExperimentDifferences(e, again).empty());
  const std::string bad = Write("exp_planner_bad.yaml", R"(detectors:
  - {baseline: antipodal, planner: maybe}
  - {baseline: hint, planner: on}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)");
  const std::string message = ErrorOf([&] { LoadExperiment(bad); });
  EXPECT_THAT(message, HasSubstr("detectors[0].planner: must be one of on, off (got 'maybe')"));
  EXPECT_THAT(message, HasSubstr("detectors[1].planner: the hand-picked grasp is not planned"));
}

// A camera under the table or looking sideways would make every trial a detector failure.
TEST(ExperimentFileTest, ACameraThatCannotSeeTheTableFromAboveIsRefused) {
  const std::string below = Write("exp_camera_below.yaml", R"(detector: {baseline: antipodal}
camera: {position: [0.5, 0.0, -0.2], target: [0.5, 0.0, 0.0]}
objects:
  - {name: box}
)");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(below); }),
              HasSubstr("camera.position: z = -0.200 m: the camera must be above the table"));
  const std::string sideways = Write("exp_camera_sideways.yaml", R"(detector: {baseline: antipodal}
camera: {position: [0.0, 0.0, 0.3], target: [1.0, 0.0, 0.35]}
objects:
  - {name: box}
)");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(sideways); }),
              HasSubstr("camera.target: the camera looks 93 degrees from straight down; at most 75"));
  // The oblique preset (35 degrees) is a camera from above.
  const std::string oblique = Write("exp_camera_oblique.yaml", R"(detector: {baseline: antipodal}
camera: {preset: oblique_d435}
objects:
  - {name: box}
)");
  EXPECT_EQ(ErrorOf([&] { LoadExperiment(oblique); }), "");
}

TEST(ExperimentFileTest, RandomPoseRangesMustBeLowToHigh) {
  const std::string path = Write("exp_bad_ranges.yaml", R"(detector: {baseline: antipodal}
objects:
  - {name: box, poses: random, count: 2, x: [0.55, 0.45], y: [0.0]}
)");
  const std::string message = ErrorOf([&] { LoadExperiment(path); });
  EXPECT_THAT(message, HasSubstr("objects[0].x: expected [low, high] with low <= high (got [0.55, 0.45])"));
  EXPECT_THAT(message, HasSubstr("objects[0].y: expected [low, high] (got 1 values)"));
}


// Other people's detectors: a TorchScript file with a preset and an override, an ONNX file with
// its own output order, a command; the preset's fields are kept where the file does not override
// them, and everything reads back from what a run writes.
TEST(ExperimentFileTest, ExternalDetectorKindsResolveAndRoundTrip) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_exp_external";
  fs::create_directories(dir);
  std::ofstream(dir / "net.pt") << "x";
  std::ofstream(dir / "net.onnx") << "x";
  std::ofstream(dir / "mine.py") << "x";
  std::ofstream(dir / "exp.yaml") << R"(detectors:
  - {torchscript: net.pt, preset: ggcnn, input: {size: 320}}
  - {name: net_onnx, onnx: net.onnx, preset: grconvnet, output: {order: [width, quality, sin2, cos2], quality_activation: sigmoid}}
  - {command: "/usr/bin/python3 mine.py --fast", timeout_s: 5}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)";
  const Experiment a = LoadExperiment((dir / "exp.yaml").string());
  ASSERT_EQ(a.detectors.size(), 3u);
  EXPECT_EQ(a.detectors[0].name, "net");
  EXPECT_EQ(a.detectors[0].torchscript, (dir / "net.pt").string());
  EXPECT_EQ(a.detectors[0].conventions.input.size, 320);                 // overridden
  EXPECT_EQ(a.detectors[0].conventions.input.crop_px, 300);              // from the preset
  EXPECT_EQ(a.detectors[0].conventions.input.channels, std::vector<std::string>{"depth"});
  EXPECT_EQ(a.detectors[1].conventions.output.order, (std::vector<std::string>{"width", "quality", "sin2", "cos2"}));
  EXPECT_EQ(a.detectors[1].conventions.input.rgb_mean_mode, "image");
  EXPECT_EQ(a.detectors[2].name, "mine");
  EXPECT_EQ(a.detectors[2].timeout_s, 5.0);
  EXPECT_EQ(a.detectors[2].workdir, dir.string());
  const Experiment b = LoadExperiment(Write("exp_external_rt.yaml", ResolvedYaml(a)));
  EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty());
  EXPECT_EQ(b.detectors[0].conventions.input.size, 320);
  // What a baseline writes has no fields of the newer kinds.
  EXPECT_THAT(ResolvedYaml(Unusual()), ::testing::Not(HasSubstr("torchscript")));
  EXPECT_THAT(ResolvedYaml(Unusual()), ::testing::Not(HasSubstr("preset")));
}

TEST(ExperimentFileTest, BadExternalDetectorsAreNamed) {
  const std::string path = Write("exp_bad_external.yaml", R"(detectors:
  - {torchscript: a.pt, onnx: b.onnx}
  - {baseline: antipodal, preset: ggcnn}
  - {command: "python3 x.py", input: {size: 100}}
  - {onnx: c.onnx, preset: yolo, timeout_s: 3, input: {channels: [depth, depth]}, output: {order: [quality, angle]}}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)");
  const std::string e = ErrorOf([&] { LoadExperiment(path); });
  EXPECT_THAT(e, HasSubstr("detectors[0].model: give exactly one of `model`, `torchscript`, `onnx`"));
  EXPECT_THAT(e, HasSubstr("detectors[0].torchscript: no such model file"));
  EXPECT_THAT(e, HasSubstr("detectors[1].preset: only for `torchscript` and `onnx` detectors"));
  EXPECT_THAT(e, HasSubstr("detectors[2].input: only for `torchscript` and `onnx` detectors"));
  EXPECT_THAT(e, HasSubstr("detectors[3].preset: must be one of ggcnn, grconvnet (got 'yolo')"));
  EXPECT_THAT(e, HasSubstr("detectors[3].timeout_s: only for `command` detectors"));
  EXPECT_THAT(e, HasSubstr("detectors[3].input.channels: must list depth, r, g, b"));
  EXPECT_THAT(e, HasSubstr("detectors[3].output.order: must be a permutation"));
}

// A run writes its experiment.yaml into the run folder: a `command:` detector read back from there
// still runs in the folder of the file it came from, or in its own `workdir`.
TEST(ExperimentFileTest, ACommandsFolderReadsBackFromTheRunFolder) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_exp_workdir";
  fs::create_directories(dir / "scripts");
  fs::create_directories(dir / "run");
  std::ofstream(dir / "a.py") << "x";
  std::ofstream(dir / "scripts" / "b.py") << "x";
  std::ofstream(dir / "exp.yaml") << R"(detectors:
  - {command: "python3 a.py"}
  - {command: "python3 b.py", workdir: scripts}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)";
  const Experiment a = LoadExperiment((dir / "exp.yaml").string());
  ASSERT_EQ(a.detectors.size(), 2u);
  EXPECT_EQ(a.detectors[0].workdir, dir.string());
  EXPECT_EQ(a.detectors[1].workdir, (dir / "scripts").string());
  EXPECT_EQ(a.detectors[1].name, "b");  // the script found in its folder
  const std::string written = (dir / "run" / "experiment.yaml").string();
  std::ofstream(written) << ResolvedYaml(a);
  const Experiment b = LoadExperiment(written);
  EXPECT_EQ(b.detectors[0].workdir, dir.string());
  EXPECT_EQ(b.detectors[1].workdir, (dir / "scripts").string());
  EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty());
  const std::string bad = Write("exp_bad_workdir.yaml", R"(detectors:
  - {command: "python3 a.py", workdir: nasgrasp_no_such_folder}
  - {baseline: antipodal, workdir: scripts}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)");
  const std::string e = ErrorOf([&] { LoadExperiment(bad); });
  EXPECT_THAT(e, HasSubstr("detectors[0].workdir: no such folder: " +
                           (fs::temp_directory_path() / "nasgrasp_no_such_folder").string()));
  EXPECT_THAT(e, HasSubstr("detectors[1].workdir: only for `command` detectors"));
}

TEST(ExperimentFileTest, OneDetectorEntryParsesInline) {
  const DetectorSpec spec = ParseDetectorSpec("{command: 'sh -c true', timeout_s: 2}");
  EXPECT_EQ(spec.command, "sh -c true");
  EXPECT_EQ(spec.timeout_s, 2.0);
  EXPECT_THAT(ErrorOf([] { ParseDetectorSpec("{onnx: missing.onnx, input: {size: 1}}"); }),
              ::testing::AllOf(HasSubstr("--detector: invalid detector"), HasSubstr("onnx: no such model file"),
                               HasSubstr("input.size: must be in [8, 2048]")));
  EXPECT_THAT(ErrorOf([] { ParseDetectorSpec("[1, 2]"); }), HasSubstr("expected a map"));
}


TEST(ExperimentFileTest, CameraPresetWithOverridesRoundTrips) {
  const std::string path = Write("exp_camera_preset.yaml", R"(detector: {baseline: antipodal}
camera: {preset: cornell_kinect, intrinsics: {fx: 530}, room: true, shadows: true,
         look: {textures: true, srgb: true, table: {pattern: checks, scale_m: 0.05}}}
objects:
  - {name: box, poses: [[0.5, 0.0, 0.0]]}
)");
  const Experiment a = LoadExperiment(path);
  const CameraView kinect = CameraPresetView("cornell_kinect");
  EXPECT_TRUE(a.camera.position.isApprox(kinect.position));
  EXPECT_EQ(a.camera.intrinsics.fx, 530.0);  // overridden
  EXPECT_EQ(a.camera.intrinsics.fy, 525.0);  // from the preset
  EXPECT_TRUE(a.camera.room);
  EXPECT_TRUE(a.camera.shadows);
  EXPECT_TRUE(a.camera.look.textures && a.camera.look.srgb);
  EXPECT_EQ(a.camera.look.table.pattern, Material::Pattern::kChecks);
  EXPECT_EQ(a.camera.look.table.scale_m, 0.05);
  EXPECT_EQ(a.camera.look.ambient_occlusion, 0.0);  // not given: the default
  const Experiment b = LoadExperiment(Write("exp_camera_preset_rt.yaml", ResolvedYaml(a)));
  EXPECT_THAT(ExperimentDifferences(a, b), ::testing::IsEmpty());
  EXPECT_THAT(ErrorOf([] { LoadExperiment(Write("exp_bad_preset.yaml", "detector: {baseline: antipodal}\ncamera: {preset: webcam}\nobjects:\n  - {name: box, poses: [[0.5, 0.0, 0.0]]}\n")); }),
              HasSubstr("camera.preset: must be one of overhead_d435, cornell_kinect, oblique_d435 (got 'webcam')"));
  EXPECT_THAT(ErrorOf([] { LoadExperiment(Write("exp_bad_look.yaml", "detector: {baseline: antipodal}\ncamera: {look: {gloss: 1}}\nobjects:\n  - {name: box, poses: [[0.5, 0.0, 0.0]]}\n")); }),
              HasSubstr("camera.look.gloss"));
}

}  // namespace
}  // namespace nasgrasp
