#pragma once
// Grasp networks exported by other people: a TorchScript file run by LibTorch's JIT, or an ONNX
// file run by OpenCV's DNN module. Both take the [1,C,S,S] input of PrepareMapInput and return
// the maps of MapOutputConfig; the grasps come out of the same post-processing as this project's
// networks (model/grasp_postprocess.h).

#include <memory>
#include <string>
#include <vector>

#include "model/detect_in_crop.h"
#include "model/map_conventions.h"

namespace nasgrasp {

class ExportedNetwork {
 public:
  virtual ~ExportedNetwork() = default;
  /// The network's raw output maps, in its output order: a tuple or list of tensors is taken
  /// in order (an ONNX file's outputs in the graph's order, not OpenCV's sorted one), a
  /// [1,K,H,W] tensor channel by channel. input: [1,C,S,S] float32.
  /// @throws std::runtime_error naming the file when the network fails or returns something
  ///   that is not maps.
  virtual std::vector<FloatImage> Run(const torch::Tensor& input) = 0;
  /// Whether the network takes a [1,channels,size,size] input: "" when it does, else what it
  /// takes instead. An ONNX file is read for its declared input shape (free dimensions accept
  /// anything); a TorchScript module, which declares none, is run once on zeros of that shape.
  virtual std::string InputMismatch(int channels, int size) = 0;
  const std::string& path() const { return path_; }

 protected:
  explicit ExportedNetwork(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

/// @throws std::runtime_error naming the file when it cannot be read as TorchScript.
std::unique_ptr<ExportedNetwork> LoadTorchScriptNetwork(const std::string& path);
/// @throws std::runtime_error naming the file when OpenCV cannot read it as ONNX.
std::unique_ptr<ExportedNetwork> LoadOnnxNetwork(const std::string& path);

/// The four maps of model/grasp_postprocess.h from the raw ones: reordered, the angle turned
/// into cos/sin of 2 theta, the quality through its activation. The width map stays in the
/// network's units (PostprocessConfig::width_scale_px converts it).
/// @throws std::runtime_error when the count or the sizes of the maps do not match `output`.
GraspMaps DecodeMaps(const std::vector<FloatImage>& raw, const MapOutputConfig& output);

/// The grasps of an exported network in the crop, mapped to image pixels, as DetectInCrop.
/// `post`: the project's post-processing; its width scale is replaced by the conventions' one.
CropDetection DetectWithExportedNetwork(ExportedNetwork& network, const MapConventions& conventions,
                                        const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                                        PostprocessConfig post = {});

}  // namespace nasgrasp
