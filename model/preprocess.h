#pragma once
// From camera images to the network's input and back: a square crop (resized to the network
// size), depth holes filled by inpainting, depth scaled to [0, 1] over the crop, RGB to [0, 1]
// minus 0.5. Channel order of RGB-D input: depth, r, g, b.
// Depth scaling (ArchSpec::depth_scaling): "crop" maps the crop's nearest point to 0 and its
// farthest to 1; "support" first subtracts the fitted support surface (model/support_surface.h)
// and clips what lies behind it, then maps the highest point to 0 and the surface to 1, over at
// least kMinSupportRangeM so that a crop of bare table stays near 1 instead of amplifying noise.
// On a straight-down view of a flat table the two agree.

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "model/grasp_network.h"
#include "model/grasp_postprocess.h"
#include "model/map_conventions.h"

namespace nasgrasp {

inline constexpr double kMinSupportRangeM = 0.005;

struct CropBox {
  int u0 = 0, v0 = 0;  ///< top-left corner in the image [px]
  int size = 224;      ///< side of the square in the image [px]
};

struct PreprocessConfig {
  bool inpaint_depth = true;
};

/// A crop of side `size` centred on (u, v), moved inside the image when it would leave it.
CropBox CropAround(int image_width, int image_height, double u, double v, int size);

/// The network input for the crop, resized to spec.input_size. rgb: CV_8UC3 in RGB order; depth: CV_32FC1 metres (0, NaN or
/// negative = hole). Either may be empty when the architecture does not use it.
/// @throws std::invalid_argument when an image the architecture needs is missing or of the
///   wrong type or size.
torch::Tensor PrepareInput(const cv::Mat& rgb, const cv::Mat& depth, const ArchSpec& spec,
                           const CropBox& crop, const PreprocessConfig& config = {});

/// The input of a network exported by other people ([1,C,size,size] float32, channels in
/// config.channels order), from the crop as MapInputConfig says. Images as PrepareInput.
/// @throws std::invalid_argument when an image the channels need is missing, of the wrong type,
///   or smaller than the crop.
torch::Tensor PrepareMapInput(const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                              const MapInputConfig& config);

/// Copies channel `c` of a [1,C,H,W] tensor into a FloatImage.
FloatImage ToFloatImage(const torch::Tensor& maps, int channel = 0);

/// Maps a grasp found in the network's crop back to image pixels.
PixelGrasp CropToImage(const PixelGrasp& grasp, const CropBox& crop, int network_size);

}  // namespace nasgrasp
