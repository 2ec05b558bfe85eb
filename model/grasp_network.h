#pragma once
// Grasp detectors as LibTorch modules with one interface: an image [N,in,H,W] in, four maps
// [N,1,H,W] out (grasp quality, cos 2theta, sin 2theta, opening width).
// The searched network: stem, 8 cells from a genome (normal, normal, attention, reduction,
// normal, normal, attention, reduction), three RSC blocks, bilinear up-sampling, three 1x1 heads.
// Baselines: GG-CNN (Morrison et al. 2018) and GR-ConvNet (Kumra et al. 2020).

#include <torch/torch.h>

#include <string>
#include <vector>

#include "model/rsc_block.h"

namespace nasgrasp {

/// How depth becomes [0, 1] (model/preprocess.h): kCrop, "crop", min..max over the crop;
/// kSupport, "support", height above the fitted support surface, so that a tilted camera sees
/// what a straight-down one does.
enum class DepthScaling { kCrop, kSupport };
/// @throws std::invalid_argument naming the text and the valid names.
DepthScaling ParseDepthScaling(const std::string& text);
std::string DepthScalingName(DepthScaling scaling);

/// Which network, with which input, as stored in model files.
struct ArchSpec {
  std::string arch = "B,H,SE,L,A,H,SE,K";  ///< a genome, "ggcnn" or "grconvnet"
  std::string input = "rgbd";              ///< rgbd (4 channels: depth, r, g, b), depth, rgb
  RscVariant rsc = RscVariant::kFull;
  int channels = 32;                       ///< initial channels of the searched network
  int input_size = 224;                    ///< side of the square input the network was trained on [px]
  DepthScaling depth_scaling = DepthScaling::kCrop;

  int input_channels() const;
  bool is_genome() const { return arch != "ggcnn" && arch != "grconvnet"; }
  /// "arch=B,H,SE,L,A,H,SE,K;input=rgbd;rsc=full;channels=32", then ";size=N" when N != 224
  /// and ";depth=support" when depth_scaling is kSupport
  std::string Serialize() const;
  /// @throws std::invalid_argument naming the field and the valid values.
  static ArchSpec Parse(const std::string& text);
  /// @throws std::invalid_argument when the genome or a field is invalid.
  void Validate() const;
};

/// The paper's model II.
inline constexpr const char* kModelTwo = "B,H,SE,L,A,H,SE,K";

/// Splits and checks a genome: 8 cells, positions 1,2,5,6 normal (A-H), 3,7 attention
/// (SE, CBAM, EMA, TMHSA, SC2A, TKSA), 4,8 reduction (I-P).
/// @throws std::invalid_argument naming the position and the valid cells.
std::vector<std::string> ParseGenome(const std::string& genome);

/// Quality in [0, 1] (sigmoid for the searched network), angle as cos/sin of 2 theta, width.
struct GraspMaps {
  torch::Tensor quality, cos2, sin2, width;  // each [N,1,H,W] float32
};

struct GraspNetworkImpl : torch::nn::Module {
  virtual GraspMaps forward(torch::Tensor x) = 0;  // [N,in,H,W] float32
  /// forward() after checking the input's shape.
  /// @throws std::invalid_argument naming the expected and the actual shape.
  GraspMaps Predict(const torch::Tensor& x);
  /// Layers whose output can be captured (the searched network's cells and RSC blocks).
  virtual std::vector<std::string> LayerNames() const { return {}; }
  /// forward() that also returns the output of `layer` (still attached to the graph).
  /// @throws std::invalid_argument for an unknown layer.
  virtual GraspMaps ForwardCapturing(torch::Tensor x, const std::string& layer,
                                     torch::Tensor* activation);
  ArchSpec spec;
  /// GG-CNN and GR-ConvNet run their convolutions channels-last, with the four heads fused: the
  /// same maps (to float rounding), and about 1.2x the training steps/s (bench/trainer_bench).
  /// false: the plain layout, the benchmark's baseline. Not kept in model files.
  bool channels_last = true;
};
TORCH_MODULE(GraspNetwork);

/// @throws std::invalid_argument for an invalid spec.
std::shared_ptr<GraspNetworkImpl> BuildNetwork(const ArchSpec& spec);

/// Trainable parameters.
int64_t CountParameters(torch::nn::Module& module);

}  // namespace nasgrasp
