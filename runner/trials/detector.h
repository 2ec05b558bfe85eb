#pragma once
// Grasp detectors as the trials use them: an RGB-D frame and its camera in, ranked grasps in image
// pixels out. A network sees a square crop centred on what stands out of the table (found from the
// depth and the camera model, without labels), resized to its input; the antipodal baseline looks
// at the whole depth image.

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"
#include "model/grasp_network.h"
#include "model/grasp_rectangle.h"
#include "model/preprocess.h"
#include "sim/render/renderer.h"

namespace nasgrasp {

struct Detection {
  std::vector<PixelGrasp> grasps;  ///< best first, image pixels
  CropBox crop;                    ///< what the network saw (the whole image for baselines)
  cv::Mat cam;                     ///< CV_32FC1 Grad-CAM over the crop, [0, 1]; empty if not asked
  double seconds = 0.0;            ///< detection time (network + post-processing)
};

class Detector {
 public:
  virtual ~Detector() = default;
  /// @throws std::runtime_error / std::invalid_argument on a detector failure.
  virtual Detection Detect(const RgbdFrame& frame, const CameraConfig& camera, bool want_cam) = 0;
  /// Networks crop around this point of W (a clutter workspace's centre) instead of around
  /// what stands on the table (ObjectCentre).
  void set_crop_centre_W(const Eigen::Vector3d& p_W) { crop_centre_W_ = p_W; }

 protected:
  /// The image point a network's crop is centred on.
  Point2 CropCentre(const RgbdFrame& frame, const CameraConfig& camera) const;

 private:
  std::optional<Eigen::Vector3d> crop_centre_W_;
};

class ExportedNetwork;
struct CommandDetectorConfig;

/// The network of a `torchscript:` or `onnx:` entry. @throws std::runtime_error naming the file.
std::unique_ptr<ExportedNetwork> LoadExportedNetwork(const DetectorSpec& spec);
/// The image crop's side such an entry's network sees: its conventions' crop_px, else `crop_size`.
int ExportedCropSize(const DetectorSpec& spec, int crop_size);
/// How a `command:` entry's child is run (its folder, timeout), asked for `crop_size` crops.
CommandDetectorConfig CommandConfig(const DetectorSpec& spec, int crop_size);

/// A detector for `spec` (a model file of this project, a TorchScript or ONNX file, an external
/// command, or the antipodal baseline sized for a gripper of `stroke_m`; not `hint`, which needs
/// the scene). A command's child starts at its first detection.
/// @throws std::runtime_error naming a bad model file.
std::unique_ptr<Detector> MakeDetector(const DetectorSpec& spec, int crop_size, double stroke_m);

/// Loads every model, TorchScript and ONNX detector of `detectors` once, so that a file that does
/// not load or a network whose input does not match its preset stops a run before its first
/// trial (commands are tried by their first trials: DetectorNeverAnsweredError).
/// @throws std::invalid_argument or std::runtime_error naming the detector and the file.
void CheckDetectorsLoad(const std::vector<DetectorSpec>& detectors, int crop_size, double stroke_m);

/// Image centre of the pixels more than `height_m` above the table plane z = 0 inside the
/// ObjectRegion (runner/trials/pixel_grasp_command.h); the image centre when there are none.
Point2 ObjectCentre(const RgbdFrame& frame, const CameraConfig& camera, double height_m = 0.005);

/// RGB and depth of a frame as OpenCV images (views of the frame's storage).
cv::Mat FrameRgb(const RgbdFrame& frame);
cv::Mat FrameDepth(const RgbdFrame& frame);

}  // namespace nasgrasp
