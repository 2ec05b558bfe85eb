#include "model/grasp_network.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "model/attention.h"
#include "model/cells.h"

namespace nasgrasp {
namespace {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

torch::Tensor Upsample(const torch::Tensor& x, int64_t h, int64_t w) {
  return F::interpolate(x, F::InterpolateFuncOptions()
                               .size(std::vector<int64_t>{h, w})
                               .mode(torch::kBilinear)
                               .align_corners(false));
}

// The searched network.
struct SearchedNet : GraspNetworkImpl {
  explicit SearchedNet(const ArchSpec& s) {
    spec = s;
    const auto genome = ParseGenome(s.arch);
    int c = s.channels;
    // A stride-2 stem: the cells then work at 112x112 and the RSC blocks at 28x28 for a 224 input,
    // a quarter of the arithmetic of a full-resolution stem (see docs/search_space.md).
    stem_conv = register_module("stem_conv", nn::Conv2d(nn::Conv2dOptions(s.input_channels(), c, 3)
                                                            .stride(2)
                                                            .padding(1)
                                                            .bias(false)));
    stem_bn = register_module("stem_bn", nn::BatchNorm2d(c));
    for (std::size_t i = 0; i < genome.size(); ++i) {
      const std::string& cell = genome[i];
      std::shared_ptr<CellImpl> module;
      if (i == 2 || i == 6) {
        module = MakeAttentionCell(cell, c);
      } else if (i == 3 || i == 7) {
        module = MakeReductionCell(cell[0], c);
        c *= 2;
      } else {
        module = MakeNormalCell(cell[0], c);
      }
      layer_names.push_back("cell" + std::to_string(i) + "_" + cell);
      cells.push_back(register_module(layer_names.back(), module));
    }
    for (int i = 0; i < 3; ++i) {
      layer_names.push_back("rsc" + std::to_string(i));
      rsc.push_back(register_module(layer_names.back(), RscBlock(c, s.rsc)));
    }
    quality_head = register_module("quality", nn::Conv2d(nn::Conv2dOptions(c, 1, 1)));
    angle_head = register_module("angle", nn::Conv2d(nn::Conv2dOptions(c, 2, 1)));
    width_head = register_module("width", nn::Conv2d(nn::Conv2dOptions(c, 1, 1)));
  }
  GraspMaps forward(torch::Tensor x) override { return ForwardCapturing(x, "", nullptr); }
  std::vector<std::string> LayerNames() const override { return layer_names; }
  GraspMaps ForwardCapturing(torch::Tensor x, const std::string& layer,
                             torch::Tensor* activation) override {
    if (!layer.empty() && std::find(layer_names.begin(), layer_names.end(), layer) == layer_names.end()) {
      std::string valid;
      for (const auto& name : layer_names) valid += (valid.empty() ? "" : ", ") + name;
      throw std::invalid_argument("unknown layer '" + layer + "' (valid: " + valid + ")");
    }
    const auto h = x.size(2), w = x.size(3);
    x = torch::relu(stem_bn(stem_conv(x)));
    std::size_t index = 0;
    auto capture = [&](const torch::Tensor& t) {
      if (activation != nullptr && layer_names[index] == layer) *activation = t;
      ++index;
    };
    for (auto& cell : cells) {
      x = cell->forward(x);
      capture(x);
    }
    for (auto& block : rsc) {
      x = block->forward(x);
      capture(x);
    }
    // The 1x1 heads run before the bilinear up-sampling: both are linear and bilinear weights sum
    // to one, so this equals up-sampling the features first, at a fraction of the cost.
    const auto maps = Upsample(torch::cat({quality_head(x), angle_head(x), width_head(x)}, 1), h, w);
    return {torch::sigmoid(maps.slice(1, 0, 1)), maps.slice(1, 1, 2), maps.slice(1, 2, 3),
            maps.slice(1, 3, 4)};
  }
  nn::Conv2d stem_conv{nullptr};
  nn::BatchNorm2d stem_bn{nullptr};
  std::vector<std::shared_ptr<CellImpl>> cells;
  std::vector<RscBlock> rsc;
  nn::Conv2d quality_head{nullptr}, angle_head{nullptr}, width_head{nullptr};
  std::vector<std::string> layer_names;
};

// The four 2x2 heads of GG-CNN and GR-ConvNet (quality, cos, sin, width). With `fused`, one
// convolution with the four kernels stacked: the same maps in one pass over the features instead
// of four (a one-channel convolution at 225x225 costs about as much as a four-channel one here).
GraspMaps HeadMaps(const torch::Tensor& y, std::vector<nn::Conv2d>& heads, bool fused) {
  if (!fused) return {torch::sigmoid(heads[0](y)), heads[1](y), heads[2](y), heads[3](y)};
  std::vector<torch::Tensor> weights, biases;
  for (const auto& head : heads) {
    weights.push_back(head->weight);
    biases.push_back(head->bias);
  }
  const torch::Tensor maps =
      F::conv2d(y, torch::cat(weights, 0), F::Conv2dFuncOptions().bias(torch::cat(biases, 0))).contiguous();
  return {torch::sigmoid(maps.slice(1, 0, 1)), maps.slice(1, 1, 2), maps.slice(1, 2, 3), maps.slice(1, 3, 4)};
}

// The layout the convolutions run in (GraspNetworkImpl::channels_last).
torch::Tensor InLayout(const torch::Tensor& x, bool channels_last) {
  return channels_last ? x.contiguous(at::MemoryFormat::ChannelsLast) : x;
}

// Up-sampling by `factor` then a convolution with the kernel and channels of the transposed
// convolution it replaces: the same parameter count, and fast on this build of LibTorch, whose
// ConvTranspose2d takes seconds per image on the CPU. Even kernels pad asymmetrically.
struct UpConvImpl : nn::Module {
  UpConvImpl(int in, int out, int kernel, int factor)
      : factor_(factor), kernel_(kernel),
        conv(register_module("conv", nn::Conv2d(nn::Conv2dOptions(in, out, kernel)))) {}
  torch::Tensor forward(torch::Tensor x, int64_t h, int64_t w) {
    x = Upsample(x, h, w);
    const int lo = (kernel_ - 1) / 2, hi = kernel_ / 2;
    return conv(torch::constant_pad_nd(x, {lo, hi, lo, hi}));
  }
  int factor_, kernel_;
  nn::Conv2d conv;
};
TORCH_MODULE(UpConv);

// GG-CNN: 9x9/3, 5x5/2, 3x3/2 convs (32, 16, 8 channels), the mirrored up-sampling, and 2x2 heads
// (Morrison et al. 2018; 62,420 parameters).
struct GgCnn : GraspNetworkImpl {
  explicit GgCnn(const ArchSpec& s) {
    spec = s;
    const int in = s.input_channels();
    c1 = register_module("c1", nn::Conv2d(nn::Conv2dOptions(in, 32, 9).stride(3).padding(3)));
    c2 = register_module("c2", nn::Conv2d(nn::Conv2dOptions(32, 16, 5).stride(2).padding(2)));
    c3 = register_module("c3", nn::Conv2d(nn::Conv2dOptions(16, 8, 3).stride(2).padding(1)));
    u1 = register_module("u1", UpConv(8, 8, 3, 2));
    u2 = register_module("u2", UpConv(8, 16, 5, 2));
    u3 = register_module("u3", UpConv(16, 32, 9, 3));
    for (const char* name : {"pos", "cos", "sin", "width"}) {
      heads.push_back(register_module(name, nn::Conv2d(nn::Conv2dOptions(32, 1, 2))));
    }
  }
  GraspMaps forward(torch::Tensor x) override {
    const auto h = x.size(2), w = x.size(3);
    const auto x1 = torch::relu(c1(InLayout(x, channels_last)));
    const auto x2 = torch::relu(c2(x1));
    auto y = torch::relu(c3(x2));
    y = torch::relu(u1(y, x2.size(2), x2.size(3)));
    y = torch::relu(u2(y, x1.size(2), x1.size(3)));
    y = torch::relu(u3(y, h, w));
    y = torch::constant_pad_nd(y, {0, 1, 0, 1});  // the 2x2 heads keep the size
    return HeadMaps(y, heads, channels_last);
  }
  nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr};
  UpConv u1{nullptr}, u2{nullptr}, u3{nullptr};
  std::vector<nn::Conv2d> heads;
};

struct ResidualImpl : nn::Module {
  explicit ResidualImpl(int c)
      : a(register_module("a", nn::Conv2d(nn::Conv2dOptions(c, c, 3).padding(1)))),
        an(register_module("an", nn::BatchNorm2d(c))),
        b(register_module("b", nn::Conv2d(nn::Conv2dOptions(c, c, 3).padding(1)))),
        bn(register_module("bn", nn::BatchNorm2d(c))) {}
  torch::Tensor forward(torch::Tensor x) { return x + bn(b(torch::relu(an(a(x))))); }
  nn::Conv2d a;
  nn::BatchNorm2d an;
  nn::Conv2d b;
  nn::BatchNorm2d bn;
};
TORCH_MODULE(Residual);

// GR-ConvNet at 32 channels: 9x9 conv, two 4x4/2 convs, five residual blocks, the mirrored
// up-sampling and 2x2 heads (Kumra et al. 2020; about 1.9 M parameters).
struct GrConvNet : GraspNetworkImpl {
  explicit GrConvNet(const ArchSpec& s) {
    spec = s;
    const int c = 32;
    c1 = register_module("c1", nn::Conv2d(nn::Conv2dOptions(s.input_channels(), c, 9).padding(4)));
    b1 = register_module("b1", nn::BatchNorm2d(c));
    c2 = register_module("c2", nn::Conv2d(nn::Conv2dOptions(c, 2 * c, 4).stride(2).padding(1)));
    b2 = register_module("b2", nn::BatchNorm2d(2 * c));
    c3 = register_module("c3", nn::Conv2d(nn::Conv2dOptions(2 * c, 4 * c, 4).stride(2).padding(1)));
    b3 = register_module("b3", nn::BatchNorm2d(4 * c));
    for (int i = 0; i < 5; ++i) res.push_back(register_module("res" + std::to_string(i), Residual(4 * c)));
    u1 = register_module("u1", UpConv(4 * c, 2 * c, 4, 2));
    ub1 = register_module("ub1", nn::BatchNorm2d(2 * c));
    u2 = register_module("u2", UpConv(2 * c, c, 4, 2));
    ub2 = register_module("ub2", nn::BatchNorm2d(c));
    u3 = register_module("u3", UpConv(c, c, 9, 1));
    for (const char* name : {"pos", "cos", "sin", "width"}) {
      heads.push_back(register_module(name, nn::Conv2d(nn::Conv2dOptions(c, 1, 2))));
    }
  }
  GraspMaps forward(torch::Tensor x) override {
    const auto h = x.size(2), w = x.size(3);
    const auto x1 = torch::relu(b1(c1(InLayout(x, channels_last))));
    const auto x2 = torch::relu(b2(c2(x1)));
    auto y = torch::relu(b3(c3(x2)));
    for (auto& block : res) y = block(y);
    y = torch::relu(ub1(u1(y, x2.size(2), x2.size(3))));
    y = torch::relu(ub2(u2(y, h, w)));
    y = u3(y, h, w);
    y = torch::constant_pad_nd(y, {0, 1, 0, 1});
    return HeadMaps(y, heads, channels_last);
  }
  nn::Conv2d c1{nullptr};
  nn::BatchNorm2d b1{nullptr};
  nn::Conv2d c2{nullptr};
  nn::BatchNorm2d b2{nullptr};
  nn::Conv2d c3{nullptr};
  nn::BatchNorm2d b3{nullptr};
  std::vector<Residual> res;
  UpConv u1{nullptr};
  nn::BatchNorm2d ub1{nullptr};
  UpConv u2{nullptr};
  nn::BatchNorm2d ub2{nullptr};
  UpConv u3{nullptr};
  std::vector<nn::Conv2d> heads;
};

}  // namespace

std::vector<std::string> ParseGenome(const std::string& genome) {
  std::vector<std::string> cells;
  std::stringstream stream(genome);
  std::string item;
  while (std::getline(stream, item, ',')) cells.push_back(item);
  if (cells.size() != 8) {
    throw std::invalid_argument("genome '" + genome + "' must have 8 cells (normal, normal, attention, "
                                "reduction, normal, normal, attention, reduction), got " +
                                std::to_string(cells.size()));
  }
  std::string problems;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& c = cells[i];
    const std::string position = "genome position " + std::to_string(i + 1);
    if (i == 2 || i == 6) {
      const auto& names = AttentionCellNames();
      if (std::find(names.begin(), names.end(), c) == names.end()) {
        problems += "; " + position + " is '" + c + "', expected an attention cell (SE, CBAM, EMA, TMHSA, SC2A, TKSA)";
      }
    } else if (i == 3 || i == 7) {
      if (c.size() != 1 || c[0] < 'I' || c[0] > 'P') {
        problems += "; " + position + " is '" + c + "', expected a reduction cell (I-P)";
      }
    } else if (c.size() != 1 || c[0] < 'A' || c[0] > 'H') {
      problems += "; " + position + " is '" + c + "', expected a normal cell (A-H)";
    }
  }
  if (!problems.empty()) throw std::invalid_argument("genome '" + genome + "': " + problems.substr(2));
  return cells;
}

int ArchSpec::input_channels() const {
  if (input == "rgbd") return 4;
  if (input == "depth") return 1;
  if (input == "rgb") return 3;
  throw std::invalid_argument("unknown input '" + input + "' (valid: rgbd, depth, rgb)");
}

void ArchSpec::Validate() const {
  input_channels();
  if (is_genome()) ParseGenome(arch);
  if (channels < 8 || channels > 256 || channels % 8 != 0) {
    throw std::invalid_argument("channels must be a multiple of 8 in 8..256, got " + std::to_string(channels));
  }
  if (input_size < 32 || input_size > 1024 || input_size % 8 != 0) {
    throw std::invalid_argument("input size must be a multiple of 8 in 32..1024, got " + std::to_string(input_size));
  }
}

DepthScaling ParseDepthScaling(const std::string& text) {
  if (text == "crop") return DepthScaling::kCrop;
  if (text == "support") return DepthScaling::kSupport;
  throw std::invalid_argument("unknown depth scaling '" + text + "' (valid: crop, support)");
}

std::string DepthScalingName(DepthScaling scaling) { return scaling == DepthScaling::kSupport ? "support" : "crop"; }

std::string ArchSpec::Serialize() const {
  return "arch=" + arch + ";input=" + input + ";rsc=" + RscVariantName(rsc) +
         ";channels=" + std::to_string(channels) + (input_size != 224 ? ";size=" + std::to_string(input_size) : "") +
         (depth_scaling != DepthScaling::kCrop ? ";depth=" + DepthScalingName(depth_scaling) : "");
}

ArchSpec ArchSpec::Parse(const std::string& text) {
  ArchSpec spec;
  std::stringstream stream(text);
  std::string field;
  while (std::getline(stream, field, ';')) {
    const auto eq = field.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("architecture field '" + field + "' has no '='");
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    if (key == "arch") {
      spec.arch = value;
    } else if (key == "input") {
      spec.input = value;
    } else if (key == "rsc") {
      spec.rsc = ParseRscVariant(value);
    } else if (key == "channels") {
      spec.channels = std::stoi(value);
    } else if (key == "size") {
      spec.input_size = std::stoi(value);
    } else if (key == "depth") {
      spec.depth_scaling = ParseDepthScaling(value);
    } else {
      throw std::invalid_argument("unknown architecture field '" + key +
                                  "' (valid: arch, input, rsc, channels, size, depth)");
    }
  }
  spec.Validate();
  return spec;
}

std::shared_ptr<GraspNetworkImpl> BuildNetwork(const ArchSpec& spec) {
  spec.Validate();
  if (spec.arch == "ggcnn") return std::make_shared<GgCnn>(spec);
  if (spec.arch == "grconvnet") return std::make_shared<GrConvNet>(spec);
  return std::make_shared<SearchedNet>(spec);
}

GraspMaps GraspNetworkImpl::Predict(const torch::Tensor& x) {
  const int channels = spec.input_channels();
  if (x.dim() != 4 || x.size(1) != channels || x.size(2) < 16 || x.size(3) < 16) {
    std::ostringstream shape;
    shape << x.sizes();
    throw std::invalid_argument("model '" + spec.arch + "' expects [N," + std::to_string(channels) +
                                ",H,W] (" + spec.input + " input, H and W >= 16), got " + shape.str());
  }
  return forward(x);
}

GraspMaps GraspNetworkImpl::ForwardCapturing(torch::Tensor, const std::string&, torch::Tensor*) {
  throw std::invalid_argument("model '" + spec.arch + "' has no named layers for CAM (only searched networks do)");
}

int64_t CountParameters(torch::nn::Module& module) {
  int64_t total = 0;
  for (const auto& p : module.parameters()) {
    if (p.requires_grad()) total += p.numel();
  }
  return total;
}

}  // namespace nasgrasp
