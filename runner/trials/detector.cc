#include "runner/trials/detector.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "model/antipodal_detector.h"
#include "model/cam.h"
#include "model/detect_in_crop.h"
#include "model/exported_network.h"
#include "model/model_file.h"
#include "runner/trials/command_detector.h"
#include "runner/trials/pixel_grasp_command.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

class NetworkDetector : public Detector {
 public:
  NetworkDetector(const std::string& path, int crop_size) : network_(LoadModel(path)), crop_size_(crop_size) {}

  Detection Detect(const RgbdFrame& frame, const CameraConfig& camera, bool want_cam) override {
    Detection d;
    const auto t0 = Clock::now();
    const Point2 c = CropCentre(frame, camera);
    d.crop = CropAround(frame.width, frame.height, c.u, c.v, crop_size_);
    const CropDetection found = DetectInCrop(*network_, FrameRgb(frame), FrameDepth(frame), d.crop, pre_, post_);
    d.grasps = found.grasps;
    d.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (want_cam && !network_->LayerNames().empty()) {
      const FloatImage cam = GradCam(*network_, found.input, network_->LayerNames().back());
      d.cam = cv::Mat(cam.height, cam.width, CV_32FC1, const_cast<float*>(cam.data.data())).clone();
    }
    return d;
  }

 private:
  std::shared_ptr<GraspNetworkImpl> network_;
  int crop_size_;
  PreprocessConfig pre_;
  PostprocessConfig post_;
};

// A TorchScript or ONNX network with its conventions (model/map_conventions.h).
class ExportedMapDetector : public Detector {
 public:
  /// @throws std::invalid_argument when the network does not take what its conventions give it.
  ExportedMapDetector(const DetectorSpec& spec, int crop_size)
      : network_(LoadExportedNetwork(spec)), conventions_(spec.conventions), crop_size_(ExportedCropSize(spec, crop_size)) {
    const MapInputConfig& in = conventions_.input;
    const std::string mismatch = network_->InputMismatch(static_cast<int>(in.channels.size()), in.size);
    if (mismatch.empty()) return;
    std::string channels;
    for (const auto& c : in.channels) channels += (channels.empty() ? "" : ",") + c;
    throw std::invalid_argument("detector '" + spec.name + "' (" + network_->path() + "): " + mismatch + ", but " +
                                (spec.preset.empty() ? std::string("its input") : "preset " + spec.preset) + " gives [1," +
                                std::to_string(in.channels.size()) + "," + std::to_string(in.size) + "," +
                                std::to_string(in.size) + "] (channels " + channels + ", " + std::to_string(in.size) +
                                " px): name the preset it was trained with, or set input: {channels, size}");
  }

  Detection Detect(const RgbdFrame& frame, const CameraConfig& camera, bool) override {
    Detection d;
    const auto t0 = Clock::now();
    const Point2 c = CropCentre(frame, camera);
    d.crop = CropAround(frame.width, frame.height, c.u, c.v, crop_size_);
    d.grasps = DetectWithExportedNetwork(*network_, conventions_, FrameRgb(frame), FrameDepth(frame), d.crop).grasps;
    d.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return d;
  }

 private:
  std::unique_ptr<ExportedNetwork> network_;
  MapConventions conventions_;
  int crop_size_;
};

class AntipodalBaseline : public Detector {
 public:
  explicit AntipodalBaseline(double stroke_m) : stroke_m_(stroke_m) {}

  Detection Detect(const RgbdFrame& frame, const CameraConfig& camera, bool) override {
    Detection d;
    const auto t0 = Clock::now();
    d.crop = CropBox{0, 0, std::min(frame.width, frame.height)};
    d.grasps = DetectAntipodalGraspsForStroke(FloatImage{frame.width, frame.height, frame.depth},
                                              camera.intrinsics.fx, stroke_m_);
    d.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return d;
  }

 private:
  double stroke_m_;
};

}  // namespace

cv::Mat FrameRgb(const RgbdFrame& frame) {
  return cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
}

cv::Mat FrameDepth(const RgbdFrame& frame) {
  return cv::Mat(frame.height, frame.width, CV_32FC1, const_cast<float*>(frame.depth.data()));
}

Point2 Detector::CropCentre(const RgbdFrame& frame, const CameraConfig& camera) const {
  if (!crop_centre_W_) return ObjectCentre(frame, camera);
  const Eigen::Vector2d uv = Project(camera.intrinsics, camera.X_WC.inverse() * *crop_centre_W_);
  return {uv.x(), uv.y()};
}

Point2 ObjectCentre(const RgbdFrame& frame, const CameraConfig& camera, double height_m) {
  // Only what stands in the robot's workspace counts: an oblique camera also sees the arm.
  const ObjectRegion region;
  double su = 0.0, sv = 0.0;
  long n = 0;
  for (int v = 0; v < frame.height; v += 2) {
    for (int u = 0; u < frame.width; u += 2) {
      const double z = frame.depth_at(u, v);
      if (!(z > 0)) continue;
      const Eigen::Vector3d p_W = BackProjectToWorld(camera, u, v, z);
      if (p_W.z() > height_m && region.Contains(p_W)) {
        su += u;
        sv += v;
        ++n;
      }
    }
  }
  if (n == 0) return {(frame.width - 1) / 2.0, (frame.height - 1) / 2.0};
  return {su / n, sv / n};
}

std::unique_ptr<ExportedNetwork> LoadExportedNetwork(const DetectorSpec& spec) {
  return spec.torchscript.empty() ? LoadOnnxNetwork(spec.onnx) : LoadTorchScriptNetwork(spec.torchscript);
}

int ExportedCropSize(const DetectorSpec& spec, int crop_size) {
  return spec.conventions.input.crop_px > 0 ? spec.conventions.input.crop_px : crop_size;
}

CommandDetectorConfig CommandConfig(const DetectorSpec& spec, int crop_size) {
  CommandDetectorConfig config;
  config.name = spec.name;
  config.command = spec.command;
  config.working_dir = spec.workdir;
  config.timeout_s = spec.timeout_s;
  config.crop_size = crop_size;
  return config;
}

void CheckDetectorsLoad(const std::vector<DetectorSpec>& detectors, int crop_size, double stroke_m) {
  for (const DetectorSpec& spec : detectors) {
    if (!spec.model.empty() || spec.is_map_file()) MakeDetector(spec, crop_size, stroke_m);
  }
}

std::unique_ptr<Detector> MakeDetector(const DetectorSpec& spec, int crop_size, double stroke_m) {
  if (!spec.model.empty()) return std::make_unique<NetworkDetector>(spec.model, crop_size);
  if (spec.is_map_file()) return std::make_unique<ExportedMapDetector>(spec, crop_size);
  if (!spec.command.empty()) return std::make_unique<CommandDetector>(CommandConfig(spec, crop_size));
  if (spec.baseline == "antipodal") return std::make_unique<AntipodalBaseline>(stroke_m);
  throw std::invalid_argument("detector '" + spec.name + "': no image detector for baseline '" + spec.baseline + "'");
}

}  // namespace nasgrasp
