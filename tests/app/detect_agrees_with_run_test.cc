// `nasgrasp detect` and the trials of `nasgrasp run` give the same grasp on the same frame, for
// every detector kind that sees images: the same crop (around what stands out of the table), the
// same network path, the same antipodal sizing and the same pixel-to-robot conversion.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "runner/trials/detector.h"
#include "runner/trials/pixel_grasp_command.h"
#include "sim/render/render_output.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using nasgrasp::testing::RunNasgrasp;

// The files `nasgrasp render` wrote, as the frame and camera a trial holds.
void LoadScene(const fs::path& dir, RgbdFrame* frame, CameraConfig* camera) {
  cv::Mat rgb;
  cv::cvtColor(cv::imread((dir / "rgb.png").string(), cv::IMREAD_COLOR), rgb, cv::COLOR_BGR2RGB);
  const cv::Mat depth = cv::imread((dir / "depth.tiff").string(), cv::IMREAD_UNCHANGED);
  frame->width = rgb.cols;
  frame->height = rgb.rows;
  frame->rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  frame->depth.assign(depth.begin<float>(), depth.end<float>());
  *camera = ReadCameraJson((dir / "camera.json").string());
}

TEST(DetectAgreesWithRunTest, SameGraspOnTheSameFrameForEveryDetectorKind) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_detect_vs_run";
  fs::remove_all(dir);
  ASSERT_EQ(RunNasgrasp("render --object mug --object-pose 0.52,0.03,0.7 --out " + (dir / "scene").string()).exit_code, 0);
  RgbdFrame frame;
  CameraConfig camera;
  LoadScene(dir / "scene", &frame, &camera);
  const GripperConfig gripper;
  const std::string model = std::string(NASGRASP_SOURCE_ROOT) + "/results/models/model_ii.pt";
  DetectorSpec antipodal, model_ii;
  antipodal.name = antipodal.baseline = "antipodal";
  model_ii.name = "model_ii";
  model_ii.model = model;
  for (const DetectorSpec& spec : {antipodal, model_ii}) {
    SCOPED_TRACE(spec.name);
    const auto detector = MakeDetector(spec, 224, gripper.stroke_m);
    const Detection in_run = detector->Detect(frame, camera, false);
    ASSERT_FALSE(in_run.grasps.empty());
    const PixelGrasp& g = in_run.grasps.front();
    const auto command = PlanPixelGrasp(camera, frame, g, PixelGraspConfig{}, GripperPlanning{gripper, {}}).command;
    ASSERT_TRUE(command.has_value());

    const fs::path out = dir / spec.name;
    const auto detect = RunNasgrasp("detect --model " + (spec.model.empty() ? spec.baseline : spec.model) + " --rgb " +
                                    (dir / "scene/rgb.png").string() + " --depth " + (dir / "scene/depth.tiff").string() +
                                    " --camera " + (dir / "scene/camera.json").string() +
                                    " --center object --crop 224 --json --out " + out.string());
    ASSERT_EQ(detect.exit_code, 0) << detect.text;
    nlohmann::json j;
    std::ifstream(out / "grasps.json") >> j;
    const auto& best = j["grasps"][0];
    EXPECT_NEAR(best["u"].get<double>(), g.u, 1e-9);
    EXPECT_NEAR(best["v"].get<double>(), g.v, 1e-9);
    EXPECT_NEAR(best["angle_rad"].get<double>(), g.angle_rad, 1e-9);
    EXPECT_NEAR(best["opening_px"].get<double>(), g.opening_px, 1e-9);
    ASSERT_TRUE(best.contains("world")) << best.dump();
    EXPECT_NEAR(best["world"]["x"].get<double>(), command->p_WT.x(), 1e-9);
    EXPECT_NEAR(best["world"]["y"].get<double>(), command->p_WT.y(), 1e-9);
    EXPECT_NEAR(best["world"]["z"].get<double>(), command->p_WT.z(), 1e-9);
    EXPECT_NEAR(best["world"]["yaw"].get<double>(), command->yaw, 1e-9);
    EXPECT_NEAR(best["world"]["width_m"].get<double>(), command->width_m, 1e-9);
  }
}

}  // namespace
}  // namespace nasgrasp
