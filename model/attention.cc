#include "model/attention.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace nasgrasp {
namespace {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

int Hidden(int c) { return std::max(4, c / 16); }

// SE (Hu et al. 2018): global average pool -> FC C/16 -> ReLU -> FC C -> sigmoid -> rescale.
struct SeCell : CellImpl {
  explicit SeCell(int c)
      : fc1(register_module("fc1", nn::Conv2d(nn::Conv2dOptions(c, Hidden(c), 1)))),
        fc2(register_module("fc2", nn::Conv2d(nn::Conv2dOptions(Hidden(c), c, 1)))) {}
  torch::Tensor forward(torch::Tensor x) override {
    auto w = torch::adaptive_avg_pool2d(x, {1, 1});  // [N,C,1,1]
    return x * torch::sigmoid(fc2(torch::relu(fc1(w))));
  }
  nn::Conv2d fc1, fc2;
};

// CBAM (Woo et al. 2018): channel attention from avg- and max-pooled descriptors through a shared
// MLP, then spatial attention from channel-wise avg and max through a 7x7 conv.
struct CbamCell : CellImpl {
  explicit CbamCell(int c)
      : fc1(register_module("fc1", nn::Conv2d(nn::Conv2dOptions(c, Hidden(c), 1).bias(false)))),
        fc2(register_module("fc2", nn::Conv2d(nn::Conv2dOptions(Hidden(c), c, 1).bias(false)))),
        spatial(register_module("spatial", nn::Conv2d(nn::Conv2dOptions(2, 1, 7).padding(3)))) {}
  torch::Tensor forward(torch::Tensor x) override {
    auto mlp = [&](const torch::Tensor& t) { return fc2(torch::relu(fc1(t))); };
    const auto avg = torch::adaptive_avg_pool2d(x, {1, 1});
    const auto max = torch::adaptive_max_pool2d(x, {1, 1});
    x = x * torch::sigmoid(mlp(avg) + mlp(std::get<0>(max)));
    // [N,2,H,W]: mean and max over channels
    const auto desc = torch::cat({x.mean(1, true), std::get<0>(x.max(1, true))}, 1);
    return x * torch::sigmoid(spatial(desc));
  }
  nn::Conv2d fc1, fc2, spatial;
};

// EMA (Ouyang et al. 2023): channels in G groups; a 1x1 branch with directional (H and W) pooling
// and a 3x3 branch; cross-spatial learning: each branch's pooled descriptor (softmax) weights the
// other branch's features; the sum gates the input.
struct EmaCell : CellImpl {
  EmaCell(int c, int groups)
      : groups_(groups),
        conv1(register_module("conv1", nn::Conv2d(nn::Conv2dOptions(c / groups, c / groups, 1)))),
        conv3(register_module("conv3",
                              nn::Conv2d(nn::Conv2dOptions(c / groups, c / groups, 3).padding(1)))),
        norm(register_module("norm", nn::GroupNorm(nn::GroupNormOptions(c / groups, c / groups)))) {}
  torch::Tensor forward(torch::Tensor x) override {
    const auto n = x.size(0), c = x.size(1), h = x.size(2), w = x.size(3);
    const auto g = x.reshape({n * groups_, c / groups_, h, w});       // [NG,C/G,H,W]
    const auto pool_h = g.mean(3, true);                               // [NG,C/G,H,1]
    const auto pool_w = g.mean(2, true).permute({0, 1, 3, 2});         // [NG,C/G,W,1]
    const auto hw = conv1(torch::cat({pool_h, pool_w}, 2));            // [NG,C/G,H+W,1]
    const auto parts = hw.split_with_sizes({h, w}, 2);
    const auto x1 = norm(g * torch::sigmoid(parts[0]) *
                         torch::sigmoid(parts[1].permute({0, 1, 3, 2})));
    const auto x2 = conv3(g);
    auto descriptor = [&](const torch::Tensor& t) {  // [NG,1,C/G]
      return torch::softmax(t.mean({2, 3}).unsqueeze(1), -1);
    };
    const auto flat = [&](const torch::Tensor& t) { return t.reshape({n * groups_, c / groups_, h * w}); };
    const auto weights =
        (torch::matmul(descriptor(x1), flat(x2)) + torch::matmul(descriptor(x2), flat(x1)))
            .reshape({n * groups_, 1, h, w});
    return (g * torch::sigmoid(weights)).reshape({n, c, h, w});
  }
  int64_t groups_;
  nn::Conv2d conv1, conv3;
  nn::GroupNorm norm;
};

// TMHSA: transformer multi-head self-attention over spatial tokens. Full attention over 224^2
// tokens does not fit, so tokens come from the map average-pooled to at most 28x28; the result
// is up-sampled bilinearly and added to the input (pre-norm, residual, then an MLP).
struct TmhsaCell : CellImpl {
  TmhsaCell(int c, int heads)
      : heads_(heads),
        norm1(register_module("norm1", nn::LayerNorm(nn::LayerNormOptions({c})))),
        qkv(register_module("qkv", nn::Linear(c, 3 * c))),
        proj(register_module("proj", nn::Linear(c, c))),
        norm2(register_module("norm2", nn::LayerNorm(nn::LayerNormOptions({c})))),
        mlp1(register_module("mlp1", nn::Linear(c, c))),
        mlp2(register_module("mlp2", nn::Linear(c, c))) {}
  torch::Tensor forward(torch::Tensor x) override {
    const auto n = x.size(0), c = x.size(1), h = x.size(2), w = x.size(3);
    const int64_t th = std::min<int64_t>(h, 28), tw = std::min<int64_t>(w, 28);
    const auto pooled = torch::adaptive_avg_pool2d(x, {th, tw});
    auto t = pooled.flatten(2).transpose(1, 2);  // [N,T,C]
    const auto qkv_t = qkv(norm1(t)).reshape({n, th * tw, 3, heads_, c / heads_}).permute({2, 0, 3, 1, 4});
    const auto q = qkv_t[0], k = qkv_t[1], v = qkv_t[2];  // [N,heads,T,C/heads]
    const auto attn = torch::softmax(torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(static_cast<double>(c / heads_)), -1);
    auto y = torch::matmul(attn, v).transpose(1, 2).reshape({n, th * tw, c});
    t = t + proj(y);
    t = t + mlp2(torch::gelu(mlp1(norm2(t))));
    const auto delta = t.transpose(1, 2).reshape({n, c, th, tw}) - pooled;
    return x + F::interpolate(delta, F::InterpolateFuncOptions()
                                         .size(std::vector<int64_t>{h, w})
                                         .mode(torch::kBilinear)
                                         .align_corners(false));
  }
  int64_t heads_;
  nn::LayerNorm norm1;
  nn::Linear qkv, proj;
  nn::LayerNorm norm2;
  nn::Linear mlp1, mlp2;
};

// SC2A: spatial-channel cross attention (our construction; the paper names it without a
// reference): a channel gate computed from the spatially gated features and a spatial gate
// computed from the channel-gated features, so each attention sees the other's selection.
struct Sc2aCell : CellImpl {
  explicit Sc2aCell(int c)
      : fc1(register_module("fc1", nn::Conv2d(nn::Conv2dOptions(c, Hidden(c), 1)))),
        fc2(register_module("fc2", nn::Conv2d(nn::Conv2dOptions(Hidden(c), c, 1)))),
        spatial(register_module("spatial", nn::Conv2d(nn::Conv2dOptions(2, 1, 7).padding(3)))) {}
  torch::Tensor forward(torch::Tensor x) override {
    auto channel_gate = [&](const torch::Tensor& t) {
      return torch::sigmoid(fc2(torch::relu(fc1(torch::adaptive_avg_pool2d(t, {1, 1})))));
    };
    auto spatial_gate = [&](const torch::Tensor& t) {
      return torch::sigmoid(spatial(torch::cat({t.mean(1, true), std::get<0>(t.max(1, true))}, 1)));
    };
    const auto a_c = channel_gate(x);  // [N,C,1,1]
    const auto a_s = spatial_gate(x);  // [N,1,H,W]
    return x * channel_gate(x * a_s) * spatial_gate(x * a_c);
  }
  nn::Conv2d fc1, fc2, spatial;
};

// TKSA (Chen et al. 2023, DRSformer): transposed (channel) attention with Q, K, V from 1x1 +
// depthwise 3x3 convs; per row only the top-k scores are kept, for k = 1/2, 2/3, 3/4, 4/5 of the
// channels per head, and the four results are mixed with learned weights.
struct TksaCell : CellImpl {
  TksaCell(int c, int heads)
      : heads_(heads),
        temperature(register_parameter("temperature", torch::ones({heads, 1, 1}))),
        mix(register_parameter("mix", torch::full({4}, 0.25))),
        qkv(register_module("qkv", nn::Conv2d(nn::Conv2dOptions(c, 3 * c, 1).bias(false)))),
        dw(register_module("dw", nn::Conv2d(nn::Conv2dOptions(3 * c, 3 * c, 3).padding(1).groups(3 * c).bias(false)))),
        proj(register_module("proj", nn::Conv2d(nn::Conv2dOptions(c, c, 1).bias(false)))) {}
  torch::Tensor forward(torch::Tensor x) override {
    const auto n = x.size(0), c = x.size(1), h = x.size(2), w = x.size(3);
    const auto d = c / heads_;
    const auto parts = dw(qkv(x)).chunk(3, 1);
    auto heads = [&](const torch::Tensor& t) { return t.reshape({n, heads_, d, h * w}); };
    const auto q = F::normalize(heads(parts[0]), F::NormalizeFuncOptions().dim(-1));
    const auto k = F::normalize(heads(parts[1]), F::NormalizeFuncOptions().dim(-1));
    const auto v = heads(parts[2]);
    const auto scores = torch::matmul(q, k.transpose(-2, -1)) * temperature;  // [N,heads,d,d]
    torch::Tensor out = torch::zeros_like(v);
    const double ratios[4] = {1.0 / 2, 2.0 / 3, 3.0 / 4, 4.0 / 5};
    for (int i = 0; i < 4; ++i) {
      const int64_t keep = std::max<int64_t>(1, static_cast<int64_t>(d * ratios[i]));
      const auto top = std::get<1>(scores.topk(keep, -1));
      const auto mask = torch::full_like(scores, -std::numeric_limits<float>::infinity()).scatter(-1, top, 0.0);
      out = out + mix[i] * torch::matmul(torch::softmax(scores + mask, -1), v);
    }
    return proj(out.reshape({n, c, h, w}));
  }
  int64_t heads_;
  torch::Tensor temperature, mix;
  nn::Conv2d qkv, dw, proj;
};

}  // namespace

const std::vector<std::string>& AttentionCellNames() {
  static const std::vector<std::string> names{"SE", "CBAM", "EMA", "TMHSA", "SC2A", "TKSA"};
  return names;
}

std::shared_ptr<CellImpl> MakeAttentionCell(const std::string& name, int c) {
  if (name == "SE") return std::make_shared<SeCell>(c);
  if (name == "CBAM") return std::make_shared<CbamCell>(c);
  if (name == "EMA") return std::make_shared<EmaCell>(c, c >= 64 ? 8 : 4);
  if (name == "TMHSA") return std::make_shared<TmhsaCell>(c, c >= 64 ? 4 : 2);
  if (name == "SC2A") return std::make_shared<Sc2aCell>(c);
  if (name == "TKSA") return std::make_shared<TksaCell>(c, c >= 64 ? 4 : 2);
  throw std::invalid_argument("unknown attention cell '" + name +
                              "' (valid: SE, CBAM, EMA, TMHSA, SC2A, TKSA)");
}

std::shared_ptr<CellImpl> MakeCbam(int channels) { return std::make_shared<CbamCell>(channels); }

}  // namespace nasgrasp
