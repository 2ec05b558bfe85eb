#pragma once
// The conventions of a grasp network exported by other people (TorchScript or ONNX): what it
// expects as input and what its output maps mean. The field's networks (GG-CNN, GR-ConvNet and
// their descendants) take an RGB-D crop and return per-pixel quality, cos 2theta, sin 2theta and
// width maps; they differ in crop size, channel order and depth/RGB normalisation. Presets give
// the published conventions; an experiment's `input:` / `output:` blocks override single fields.
// Plain data with a field table (common/config_fields.h), header-only and without LibTorch, so
// the experiment-file reader can name it without linking the network library.

#include <Eigen/Core>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/field_checks.h"

namespace nasgrasp {

/// What the network is fed: a square crop of the image, resized to `size`, channels stacked in
/// `channels` order into [1,C,size,size] float32.
struct MapInputConfig {
  int size = 224;      ///< side of the network's square input [px]
  int crop_px = 0;     ///< side of the image crop [px]; 0 = the experiment's crop_size
  /// Input channels in order: `depth`, `r`, `g`, `b` (each at most once).
  std::vector<std::string> channels{"depth", "r", "g", "b"};
  std::string depth_units = "m";  ///< m | mm: depth is converted to these before normalising
  /// minmax: (d - min) / (max - min) over the crop, near = 0; mean_subtract_clip:
  /// clip(d - mean(d), -1, 1) (GG-CNN, GR-ConvNet); support: this project's height above the
  /// fitted support surface, surface 1 and the highest point 0; none: raw depth.
  std::string depth_normalisation = "mean_subtract_clip";
  bool inpaint_depth = true;      ///< fill depth holes first (OpenCV Navier-Stokes inpainting)
  double rgb_scale = 1.0 / 255.0; ///< RGB bytes are multiplied by this
  /// image: subtract the mean of the scaled crop over all three channels (GR-ConvNet);
  /// fixed: subtract rgb_mean per channel; none.
  std::string rgb_mean_mode = "image";
  Eigen::Vector3d rgb_mean{0.0, 0.0, 0.0};  ///< per-channel mean for rgb_mean_mode: fixed (scaled units)

  bool uses_depth() const;
  bool uses_rgb() const;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("size", &size, InRange{8.0, 2048.0});
    a->Visit("crop_px", &crop_px, InRange{0.0, 4096.0});
    a->Visit("channels", &channels);
    a->Require(ValidChannels(channels), "channels",
               "must list depth, r, g, b (each at most once, at least one; e.g. [depth] or [depth, r, g, b])");
    a->Visit("depth_units", &depth_units, OneOfText{{"m", "mm"}});
    a->Visit("depth_normalisation", &depth_normalisation,
             OneOfText{{"minmax", "mean_subtract_clip", "support", "none"}});
    a->Visit("inpaint_depth", &inpaint_depth);
    a->Visit("rgb_scale", &rgb_scale, Positive{});
    a->Visit("rgb_mean_mode", &rgb_mean_mode, OneOfText{{"image", "fixed", "none"}});
    a->Visit("rgb_mean", &rgb_mean);
  }
  static bool ValidChannels(const std::vector<std::string>& channels);
};

/// What the network returns: four maps (or three with `angle`) over its input, as a tuple of
/// [1,1,H,W] tensors or one [1,K,H,W] tensor, in `order`.
struct MapOutputConfig {
  /// The maps in output order: quality, cos2, sin2, width (cos_sin_2theta) or quality, angle,
  /// width (angle), as a permutation.
  std::vector<std::string> order{"quality", "cos2", "sin2", "width"};
  /// cos_sin_2theta: cos 2theta and sin 2theta maps; angle: theta itself [rad]. theta is the
  /// closing line from +u towards -v (counter-clockwise in the image), as model/grasp_postprocess.h.
  std::string angle_encoding = "cos_sin_2theta";
  double width_scale_px = 150.0;  ///< opening [network px] = width map value x this
  std::string quality_activation = "none";  ///< none | sigmoid (for networks that return logits)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("order", &order);
    a->Visit("angle_encoding", &angle_encoding, OneOfText{{"cos_sin_2theta", "angle"}});
    a->Require(ValidOrder(order, angle_encoding), "order",
               "must be a permutation of [quality, cos2, sin2, width] (angle_encoding cos_sin_2theta) or of "
               "[quality, angle, width] (angle_encoding angle)");
    a->Visit("width_scale_px", &width_scale_px, Positive{});
    a->Visit("quality_activation", &quality_activation, OneOfText{{"none", "sigmoid"}});
  }
  static bool ValidOrder(const std::vector<std::string>& order, const std::string& encoding);
};

struct MapConventions {
  MapInputConfig input;
  MapOutputConfig output;
};

/// The preset names: ggcnn, grconvnet.
inline std::vector<std::string> MapPresetNames() { return {"ggcnn", "grconvnet"}; }
/// The published conventions: `ggcnn` (Morrison et al. 2018: depth only, 300 px crop fed at 300,
/// clip(d - mean, -1, 1), maps quality, cos, sin, width, width x 150) and `grconvnet` (Kumra et
/// al. 2020: depth, r, g, b at 224 px, depth as GG-CNN, RGB / 255 minus the crop's mean, the same
/// maps). @throws std::invalid_argument for an unknown name, listing the valid ones.
inline MapConventions MapPreset(const std::string& name) {
  MapConventions c;  // the struct defaults are GR-ConvNet's conventions
  if (name == "grconvnet") return c;
  if (name == "ggcnn") {
    c.input.size = 300;
    c.input.crop_px = 300;
    c.input.channels = {"depth"};
    return c;
  }
  throw std::invalid_argument("unknown preset '" + name + "' (valid: ggcnn, grconvnet)");
}

inline bool MapInputConfig::uses_depth() const {
  return std::find(channels.begin(), channels.end(), "depth") != channels.end();
}

inline bool MapInputConfig::uses_rgb() const { return channels.size() > (uses_depth() ? 1u : 0u); }

inline bool MapInputConfig::ValidChannels(const std::vector<std::string>& channels) {
  std::vector<std::string> sorted = channels;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.empty() || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  for (const auto& c : sorted) {
    if (c != "depth" && c != "r" && c != "g" && c != "b") return false;
  }
  return true;
}

inline bool MapOutputConfig::ValidOrder(const std::vector<std::string>& order, const std::string& encoding) {
  std::vector<std::string> sorted = order, expected;
  if (encoding == "angle") expected = {"angle", "quality", "width"};
  else expected = {"cos2", "quality", "sin2", "width"};
  std::sort(sorted.begin(), sorted.end());
  return sorted == expected;
}

}  // namespace nasgrasp
