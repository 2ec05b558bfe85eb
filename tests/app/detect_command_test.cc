// End-to-end test of `nasgrasp model init`, `model info`, `detect` on a rendered scene.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

using ::testing::HasSubstr;

using Output = nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;

TEST(DetectCommandTest, RendersDetectsAndWritesGraspsOverlayAndCam) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_detect_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string model = (dir / "m.pt").string();
  ASSERT_EQ(RunNasgrasp("model init --seed 3 --out " + model).exit_code, 0);
  const Output info = RunNasgrasp("model info --json --model " + model);
  ASSERT_EQ(info.exit_code, 0) << info.text;
  const auto j = nlohmann::json::parse(info.text);
  EXPECT_EQ(j["arch"], "B,H,SE,L,A,H,SE,K");
  // Independent of this count: the shipped, trained model II has the same architecture, and the
  // paper gives about 0.41 M.
  const Output shipped = RunNasgrasp(std::string("model info --json --model ") + NASGRASP_SOURCE_ROOT +
                                     "/results/models/model_ii.pt");
  ASSERT_EQ(shipped.exit_code, 0) << shipped.text;
  EXPECT_EQ(j["params"], nlohmann::json::parse(shipped.text)["params"]);
  EXPECT_NEAR(j["params"].get<double>(), 0.41e6, 0.02e6);
  EXPECT_EQ(j["params"], 418593);  // docs/search_space.md
  const std::string scene = (dir / "scene").string();
  ASSERT_EQ(RunNasgrasp("render --object can --object-pose 0.5,0,0 --out " + scene).exit_code, 0);
  const std::string out = (dir / "detect").string();
  const Output detect = RunNasgrasp("detect --model " + model + " --rgb " + scene + "/rgb.png --depth " +
                                    scene + "/depth.tiff --camera " + scene + "/camera.json --mask " +
                                    scene + "/mask.png --out " + out);
  ASSERT_EQ(detect.exit_code, 0) << detect.text;
  for (const char* name : {"grasps.json", "overlay.png", "network_view.png", "cam.png", "grasp_depth.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  std::ifstream file(out + "/grasps.json");
  const auto grasps = nlohmann::json::parse(file);
  ASSERT_FALSE(grasps["grasps"].empty());
  ASSERT_TRUE(grasps.contains("cam_object_fraction"));
  EXPECT_GE(grasps["cam_object_fraction"].get<double>(), 0.0);
  EXPECT_LE(grasps["cam_object_fraction"].get<double>(), 1.0);
  const auto& g = grasps["grasps"][0];
  EXPECT_GE(g["u"].get<double>(), 0.0);
  EXPECT_LT(g["u"].get<double>(), 640.0);
  EXPECT_GT(g["angle_rad"].get<double>(), -M_PI / 2 - 1e-6);
  ASSERT_TRUE(g.contains("world"));  // the camera turns pixels into a top-down grasp in W
  EXPECT_NEAR(g["world"]["x"].get<double>(), 0.5, 0.2);  // inside the default camera's view
  // The non-learned baseline, through the same command: its best grasp is on the can.
  const std::string anti = (dir / "antipodal").string();
  ASSERT_EQ(RunNasgrasp("detect --model antipodal --depth " + scene + "/depth.tiff --camera " + scene +
                        "/camera.json --out " + anti).exit_code, 0);
  std::ifstream anti_file(anti + "/grasps.json");
  const auto anti_grasps = nlohmann::json::parse(anti_file);
  ASSERT_FALSE(anti_grasps["grasps"].empty());
  const auto& w = anti_grasps["grasps"][0]["world"];
  EXPECT_NEAR(w["x"].get<double>(), 0.5, 0.02);
  EXPECT_NEAR(w["y"].get<double>(), 0.0, 0.02);
  EXPECT_NEAR(w["width_m"].get<double>(), 0.066 + 0.01, 0.015);  // can diameter + jaw margins
  // The depth scaling can be overridden, and an unknown one is named.
  const Output support = RunNasgrasp("detect --model " + model + " --rgb " + scene + "/rgb.png --depth " + scene +
                                     "/depth.tiff --depth-scaling support --json --out " + out);
  ASSERT_EQ(support.exit_code, 0) << support.text;
  EXPECT_THAT(support.text, HasSubstr("depth=support"));
  const Output unknown = RunNasgrasp("detect --model " + model + " --rgb " + scene + "/rgb.png --depth " + scene +
                                     "/depth.tiff --depth-scaling plane --out " + out);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.text, HasSubstr("unknown depth scaling 'plane' (valid: crop, support)"));
  std::filesystem::remove_all(dir);
}

TEST(DetectCommandTest, MissingAndCorruptModelFilesAreReported) {
  const Output missing = RunNasgrasp("detect --model /nonexistent/m.pt --rgb x.png --out /tmp/x");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.text, HasSubstr("/nonexistent/m.pt: model file not found"));
  const auto bad = std::filesystem::temp_directory_path() / "nasgrasp_bad_model.pt";
  std::ofstream(bad) << "garbage";
  const Output corrupt = RunNasgrasp("model info --model " + bad.string());
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_THAT(corrupt.text, HasSubstr("truncated or corrupt"));
  std::filesystem::remove(bad);
}

// --cam-layer picks the layer the CAM is taken at (the default is the last RSC block, an unknown
// one is refused with the valid names); --object-id picks whose share of the CAM is reported: the
// shares of the ids in the crop (background, table, can; the robot is out of view) add up to 1.
// --top keeps that many grasps.
TEST(DetectCommandTest, CamLayerObjectIdAndTop) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_detect_cam_test";
  std::filesystem::remove_all(dir);
  const std::string scene = (dir / "scene").string();
  ASSERT_EQ(RunNasgrasp("render --object can --object-pose 0.5,0,0 --out " + scene).exit_code, 0);
  std::ifstream labels_file(scene + "/labels.json");
  const auto labels = nlohmann::json::parse(labels_file);
  int can_id = -1;
  for (const auto& [id, name] : labels.items()) {
    if (name == "can") can_id = std::stoi(id);
  }
  ASSERT_GT(can_id, 1);
  const std::string model = std::string(NASGRASP_SOURCE_ROOT) + "/results/models/model_ii.pt";
  auto detect = [&](const std::string& flags, const std::string& out) {
    const Output o = RunNasgrasp("detect --model " + model + " --rgb " + scene + "/rgb.png --depth " + scene +
                                 "/depth.tiff --camera " + scene + "/camera.json --center object --mask " + scene +
                                 "/mask.png --json --out " + (dir / out).string() + " " + flags);
    EXPECT_EQ(o.exit_code, 0) << o.text;
    return nasgrasp::testing::JsonIn(o.text);
  };
  auto bytes = [&](const std::string& out) { return nasgrasp::testing::ReadText(dir / out / "cam.png"); };
  const auto plain = detect("", "plain");
  EXPECT_EQ(plain["cam_layer"], "rsc2");
  const auto early = detect("--cam-layer cell3_L", "early");
  EXPECT_EQ(early["cam_layer"], "cell3_L");
  EXPECT_NE(bytes("early"), bytes("plain"));
  EXPECT_EQ(early["grasps"], plain["grasps"]);  // the CAM explains; it does not change the grasps
  const Output unknown = RunNasgrasp("detect --model " + model + " --rgb " + scene + "/rgb.png --depth " + scene +
                                     "/depth.tiff --cam-layer cell9_Q --out " + (dir / "unknown").string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.text, HasSubstr("unknown layer 'cell9_Q' (valid: "));
  EXPECT_THAT(unknown.text, HasSubstr("rsc2"));

  // --top: the best grasps, best first; fewer asked for gives the same first ones.
  const auto three = detect("--top 3", "top3");
  const auto one = detect("--top 1", "top1");
  ASSERT_EQ(three["grasps"].size(), 3u);
  ASSERT_EQ(one["grasps"].size(), 1u);
  EXPECT_EQ(one["grasps"][0], three["grasps"][0]);
  for (int i = 1; i < 3; ++i) {
    EXPECT_GE(three["grasps"][i - 1]["quality"].get<double>(), three["grasps"][i]["quality"].get<double>());
  }

  const double can = detect("--object-id " + std::to_string(can_id), "can")["cam_object_fraction"].get<double>();
  EXPECT_DOUBLE_EQ(can, plain["cam_object_fraction"].get<double>());  // the can is the only id > 1 in view
  const double table = detect("--object-id 1", "table")["cam_object_fraction"].get<double>();
  const double background = detect("--object-id 0", "background")["cam_object_fraction"].get<double>();
  EXPECT_GT(can, 0.0);
  EXPECT_GT(table, 0.0);
  EXPECT_NEAR(can + table + background, 1.0, 1e-9);
  EXPECT_EQ(detect("--object-id 99", "none")["cam_object_fraction"], 0.0);
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// `detect --detector`: the experiment file's entry for other people's detectors. The released
// GG-CNN (exported into results/models) through TorchScript and ONNX finds the same best grasp on
// the mug, within the mug's outline in the image; the Python antipodal example through the
// command protocol finds the C++ baseline's best grasp.
TEST(DetectCommandTest, OtherPeoplesDetectorsThroughDetector) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_detect_external_test";
  std::filesystem::remove_all(dir);
  const std::string scene = (dir / "scene").string();
  ASSERT_EQ(RunNasgrasp("render --object mug --object-pose 0.5,0.02,0.7 --out " + scene).exit_code, 0);
  const std::string frame = " --rgb " + scene + "/rgb.png --depth " + scene + "/depth.tiff --camera " + scene +
                            "/camera.json --center object --json --out ";
  const std::string models = std::string(NASGRASP_SOURCE_ROOT) + "/results/models/ggcnn_cornell_released/";
  auto best = [&](const std::string& detector, const std::string& out) {
    const Output o = RunNasgrasp("detect --detector \"" + detector + "\"" + frame + (dir / out).string());
    EXPECT_EQ(o.exit_code, 0) << o.text;
    const auto j = nlohmann::json::parse(o.text.substr(o.text.find('{')));
    EXPECT_FALSE(j["grasps"].empty()) << o.text;
    return j["grasps"].empty() ? nlohmann::json() : j["grasps"][0];
  };
  const auto ts = best("{torchscript: " + models + "ggcnn_cornell.pt, preset: ggcnn}", "ts");
  const auto onnx = best("{onnx: " + models + "ggcnn_cornell.onnx, preset: ggcnn}", "onnx");
  EXPECT_EQ(ts["u"], onnx["u"]);
  EXPECT_EQ(ts["v"], onnx["v"]);
  EXPECT_NEAR(ts["angle_rad"].get<double>(), onnx["angle_rad"].get<double>(), 1e-3);
  EXPECT_TRUE(std::filesystem::exists(dir / "ts" / "network_view.png"));
  EXPECT_NEAR(ts["world"]["x"].get<double>(), 0.5, 0.06);  // on the mug (8 cm across, with handle)
  EXPECT_NEAR(ts["world"]["y"].get<double>(), 0.02, 0.06);
  if (nasgrasp::testing::PythonWithNumpyAndCv().empty()) GTEST_SKIP() << "no /usr/bin/python3 with numpy and cv2";
  const auto py = best("{command: '/usr/bin/python3 " + std::string(NASGRASP_SOURCE_ROOT) +
                           "/examples/antipodal_detector.py'}",
                       "py");
  const auto c = best("{baseline: antipodal}", "cpp");
  EXPECT_NEAR(py["u"].get<double>(), c["u"].get<double>(), 1.0);
  EXPECT_NEAR(py["v"].get<double>(), c["v"].get<double>(), 1.0);
  EXPECT_NEAR(py["angle_rad"].get<double>(), c["angle_rad"].get<double>(), M_PI / 180);
}

}  // namespace
