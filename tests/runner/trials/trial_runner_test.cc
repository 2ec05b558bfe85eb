// Trials (runner/trials/trial_runner.h) with a camera that is not where the robot believes it is
// (camera.pose_error_m / pose_error_deg): the frames come from the true pose and are read through
// the believed one, so what the robot locates is off by the error.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "objects/catalogue.h"
#include "runner/trials/trial_runner.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

Experiment OneBox(const std::string& camera_extra) {
  const fs::path path = fs::temp_directory_path() / ("nasgrasp_trial_runner_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << "name: one_box\nseed: 2\ndetector: {baseline: antipodal}\n"
                         "camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0]" << camera_extra << "}\n"
                         "objects: [{name: box, poses: [[0.5, 0.0, 0.3]]}]\noutputs: {strips: none}\n";
  return LoadExperiment(path.string());
}

// Where the believed camera puts what stands on the table in the worker's frame of `world`:
// the mean of its pixels more than 5 mm above the table, back-projected through the believed pose.
Eigen::Vector3d SeenCentre(TrialWorker* worker, const World& world) {
  RgbdFrame frame;
  worker->See(world, Appearance{}, {}, 1, &frame);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const double z = frame.depth_at(u, v);
      if (!(z > 0)) continue;
      const Eigen::Vector3d p_W = BackProjectToWorld(worker->camera(), u, v, z);
      if (p_W.z() > 0.005) sum += p_W, ++n;
    }
  }
  return sum / std::max(1, n);
}

TEST(TrialRunnerTest, ACameraPoseErrorMovesWhatTheRobotBelievesItSees) {
  const Experiment exact = OneBox("");
  const TrialScene scene = SetUpTrialScene(exact.trial, ResolveObject("box", 0.0, 0.0), ObjectPlacement{});
  TrialWorker a(exact);
  const Eigen::Vector3d p_exact = SeenCentre(&a, *scene.world);
  EXPECT_NEAR(p_exact.x(), 0.5, 0.003);
  EXPECT_NEAR(p_exact.y(), 0.0, 0.003);
  // The true camera 1 cm further along +X sees the box 1 cm nearer -X than the believed one says.
  const Experiment shifted = OneBox(", pose_error_m: [0.01, 0.0, 0.0]");
  TrialWorker b(shifted);
  const Eigen::Vector3d p_shifted = SeenCentre(&b, *scene.world);
  EXPECT_NEAR(p_shifted.x() - p_exact.x(), -0.01, 0.001);
  EXPECT_NEAR(p_shifted.y() - p_exact.y(), 0.0, 0.001);
  // Turned 1 degree about its own X, the view moves across the table by about the box top's
  // distance (0.65 m) x tan(1 deg) = 11 mm.
  const Experiment turned = OneBox(", pose_error_deg: [1.0, 0.0, 0.0]");
  TrialWorker c(turned);
  const double moved = (SeenCentre(&c, *scene.world) - p_exact).head<2>().norm();
  EXPECT_NEAR(moved, 0.65 * std::tan(M_PI / 180.0), 0.002);
}

TEST(TrialRunnerTest, ThePoseErrorIsWrittenOnlyWhenUsedAndBounded) {
  const Experiment exact = OneBox("");
  EXPECT_EQ(ResolvedYaml(exact).find("pose_error"), std::string::npos);
  EXPECT_TRUE(exact.camera.TrueX_WC().isApprox(exact.camera.Config().X_WC));
  const Experiment shifted = OneBox(", pose_error_m: [0.0, 0.02, 0.0], pose_error_deg: [0.0, 0.0, 20.0]");
  EXPECT_NE(ResolvedYaml(shifted).find("pose_error_m"), std::string::npos);
  const Eigen::Isometry3d X_true = shifted.camera.TrueX_WC(), X_believed = shifted.camera.Config().X_WC;
  EXPECT_TRUE((X_true.translation() - X_believed.translation()).isApprox(Eigen::Vector3d(0.0, 0.02, 0.0)));
  // 20 degrees about the optical axis: the axis stays, the image's x turns by 20 degrees.
  EXPECT_TRUE(X_true.linear().col(2).isApprox(X_believed.linear().col(2)));
  EXPECT_NEAR(X_true.linear().col(0).dot(X_believed.linear().col(0)), std::cos(20.0 * M_PI / 180.0), 1e-9);
  EXPECT_THROW(OneBox(", pose_error_m: [0.5, 0.0, 0.0]"), std::runtime_error);
  EXPECT_THROW(OneBox(", pose_error_deg: [45.0, 0.0, 0.0]"), std::runtime_error);
}

}  // namespace
}  // namespace nasgrasp
