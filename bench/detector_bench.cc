// Detector benchmark: the per-request cost of the `command:` protocol and the latency of exported
// networks, each against a baseline measured in the same run.
// - protocol: the C++ antipodal baseline in process (baseline) and the same code behind the
//   protocol (bench/protocol_antipodal_server.cc); the difference of the medians is the
//   protocol's overhead (target <= 15 ms). The Python antipodal (examples/) for information.
// - exported networks: the released GG-CNN (results/models/ggcnn_cornell_released) through
//   TorchScript (LibTorch) and ONNX (OpenCV DNN) on 2 threads, median per image.
// All on one rendered frame of the mug. Usage: detector_bench [--repeats N]

#include <torch/torch.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <vector>

#include "objects/catalogue.h"
#include "runner/trials/command_detector.h"
#include "runner/trials/detector.h"
#include "common/memory_tuning.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double MedianMs(int repeats, const std::function<void()>& work) {
  work();  // warm-up: starts a child, loads a network, fills caches
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

RgbdFrame MugFrame(const CameraConfig& camera) {
  TrialConfig config;
  ObjectPlacement placement;
  placement.y = 0.02;
  placement.yaw = 0.7;
  TrialScene scene = SetUpTrialScene(config, ResolveObject("mug", 0.0, 0.0), placement);
  Renderer renderer(camera.intrinsics);
  RgbdFrame frame;
  renderer.RenderInto(*scene.world, camera.X_WC, &frame);
  return frame;
}

void Row(const char* name, double ms, double base_ms, const char* note = "") {
  std::printf("%-46s %10.1f %10.2f   %s\n", name, ms, ms / base_ms, note);
}

}  // namespace
}  // namespace nasgrasp

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int repeats = 30;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(3, std::atoi(argv[i + 1]));
  }
  const CameraConfig camera;
  const RgbdFrame frame = MugFrame(camera);
  DetectorSpec antipodal;
  antipodal.baseline = "antipodal";
  const auto in_process = MakeDetector(antipodal, 224, 0.085);
  const double base = MedianMs(repeats, [&] { in_process->Detect(frame, camera, false); });
  std::printf("%-46s %10s %10s\n", "case (one 640x480 frame of the mug)", "median ms", "vs base");
  Row("baseline: C++ antipodal, in process", base, base);

  CommandDetectorConfig server;
  server.command = std::string(NASGRASP_BENCH_DIR) + "/protocol_antipodal_server";
  CommandDetector protocol(server);
  const double through = MedianMs(repeats, [&] { protocol.Detect(frame, camera, false); });
  char note[96];
  std::snprintf(note, sizeof(note), "protocol overhead %.1f ms (target <= 15)", through - base);
  Row("the same C++ antipodal through command:", through, base, note);
  if (fs::exists("/usr/bin/python3")) {
    CommandDetectorConfig python;
    python.command = "/usr/bin/python3 " + std::string(NASGRASP_SOURCE_DIR) + "/examples/antipodal_detector.py";
    try {
      CommandDetector py(python);
      Row("examples/antipodal_detector.py through command:", MedianMs(repeats, [&] { py.Detect(frame, camera, false); }),
          base, "numpy + OpenCV, not the same code");
    } catch (const std::exception& e) {
      std::printf("examples/antipodal_detector.py: %s\n", e.what());
    }
  }

  torch::set_num_threads(2);
  cv::setNumThreads(2);
  const fs::path models = fs::path(NASGRASP_SOURCE_DIR) / "results" / "models" / "ggcnn_cornell_released";
  for (const char* kind : {"torchscript", "onnx"}) {
    DetectorSpec spec;
    (std::strcmp(kind, "onnx") == 0 ? spec.onnx : spec.torchscript) =
        (models / (std::strcmp(kind, "onnx") == 0 ? "ggcnn_cornell.onnx" : "ggcnn_cornell.pt")).string();
    spec.preset = "ggcnn";
    spec.conventions = MapPreset("ggcnn");
    const auto detector = MakeDetector(spec, 224, 0.085);
    const std::string name = std::string("released GG-CNN, ") + kind + ", 2 threads";
    Row(name.c_str(), MedianMs(repeats, [&] { detector->Detect(frame, camera, false); }), base,
        "crop, inpainting, network, post-processing");
  }
  return 0;
}
