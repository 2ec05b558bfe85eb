#include "model/rsc_block.h"

#include <cmath>
#include <stdexcept>

#include "model/attention.h"

namespace nasgrasp {
namespace {

namespace nn = torch::nn;

// Local branch: depthwise 3x3 + pointwise 1x1 with batch norm and an identity skip.
struct ConvBranchImpl : nn::Module {
  explicit ConvBranchImpl(int c)
      : dw(register_module("dw", nn::Conv2d(nn::Conv2dOptions(c, c, 3).padding(1).groups(c).bias(false)))),
        pw(register_module("pw", nn::Conv2d(nn::Conv2dOptions(c, c, 1).bias(false)))),
        bn(register_module("bn", nn::BatchNorm2d(c))) {}
  torch::Tensor forward(torch::Tensor x) { return torch::relu(x + bn(pw(dw(x)))); }
  nn::Conv2d dw, pw;
  nn::BatchNorm2d bn;
};
TORCH_MODULE(ConvBranch);

// One Swin layer on [N,H,W,C]: (shifted) window attention with relative position bias, then an
// MLP, both pre-norm with residuals.
struct SwinLayerImpl : nn::Module {
  SwinLayerImpl(int c, int window, int heads, bool shifted)
      : c_(c), window_(window), heads_(heads), shift_(shifted ? window / 2 : 0),
        norm1(register_module("norm1", nn::LayerNorm(nn::LayerNormOptions({c})))),
        qkv(register_module("qkv", nn::Linear(c, 3 * c))),
        proj(register_module("proj", nn::Linear(c, c))),
        norm2(register_module("norm2", nn::LayerNorm(nn::LayerNormOptions({c})))),
        mlp1(register_module("mlp1", nn::Linear(c, c))),
        mlp2(register_module("mlp2", nn::Linear(c, c))) {
    bias_table = register_parameter(
        "relative_position_bias", torch::zeros({(2 * window - 1) * (2 * window - 1), heads}));
    nn::init::normal_(bias_table, 0.0, 0.02);
    // Index of each (query, key) pair of a window into the bias table. [w*w, w*w] int64
    auto coords = torch::stack(torch::meshgrid({torch::arange(window), torch::arange(window)}, "ij")).flatten(1);
    auto relative = coords.unsqueeze(2) - coords.unsqueeze(1);  // [2, w*w, w*w]
    relative = relative + (window - 1);
    bias_index = register_buffer("bias_index", relative[0] * (2 * window - 1) + relative[1]);
  }

  // [N,Hp,Wp,C] -> [N*nW, w*w, C]
  torch::Tensor Partition(const torch::Tensor& x) const {
    const auto n = x.size(0), h = x.size(1), w = x.size(2);
    return x.reshape({n, h / window_, window_, w / window_, window_, c_})
        .permute({0, 1, 3, 2, 4, 5})
        .reshape({-1, window_ * window_, c_});
  }
  torch::Tensor Merge(const torch::Tensor& windows, int64_t n, int64_t h, int64_t w) const {
    return windows.reshape({n, h / window_, w / window_, window_, window_, c_})
        .permute({0, 1, 3, 2, 4, 5})
        .reshape({n, h, w, c_});
  }
  // Shifted windows mix regions that are not neighbours in the image: mask those pairs.
  torch::Tensor ShiftMask(int64_t h, int64_t w, const torch::Device& device) const {
    auto region = torch::zeros({1, h, w, 1}, torch::TensorOptions().device(device));
    int label = 0;
    const int64_t hs[3][2] = {{0, h - window_}, {h - window_, h - shift_}, {h - shift_, h}};
    const int64_t ws[3][2] = {{0, w - window_}, {w - window_, w - shift_}, {w - shift_, w}};
    for (const auto& hr : hs) {
      for (const auto& wr : ws) {
        region.index_put_({0, torch::indexing::Slice(hr[0], hr[1]), torch::indexing::Slice(wr[0], wr[1]), 0}, label++);
      }
    }
    auto windows = region.reshape({1, h / window_, window_, w / window_, window_, 1})
                       .permute({0, 1, 3, 2, 4, 5})
                       .reshape({-1, window_ * window_});  // [nW, w*w]
    auto diff = windows.unsqueeze(1) - windows.unsqueeze(2);
    return torch::where(diff != 0, torch::full_like(diff, -100.0), torch::zeros_like(diff));
  }

  torch::Tensor forward(torch::Tensor x) {  // [N,H,W,C]
    const auto n = x.size(0), h = x.size(1), w = x.size(2);
    auto y = norm1(x);
    const int64_t ph = (window_ - h % window_) % window_, pw = (window_ - w % window_) % window_;
    if (ph || pw) y = torch::constant_pad_nd(y, {0, 0, 0, pw, 0, ph});
    const int64_t hp = h + ph, wp = w + pw;
    if (shift_) y = torch::roll(y, {-shift_, -shift_}, {1, 2});
    auto windows = Partition(y);  // [B', T, C]
    const auto t = windows.size(1);
    const auto qkv_w = qkv(windows).reshape({-1, t, 3, heads_, c_ / heads_}).permute({2, 0, 3, 1, 4});
    auto attn = torch::matmul(qkv_w[0], qkv_w[1].transpose(-2, -1)) / std::sqrt(static_cast<double>(c_ / heads_));
    const auto bias = bias_table.index({bias_index.flatten()}).reshape({t, t, heads_}).permute({2, 0, 1});
    attn = attn + bias.unsqueeze(0);  // [B',heads,T,T]
    if (shift_) {
      // The mask depends only on the padded map size: build it once per size.
      if (!mask_cache_.defined() || mask_h_ != hp || mask_w_ != wp) {
        mask_cache_ = ShiftMask(hp, wp, x.device());
        mask_h_ = hp;
        mask_w_ = wp;
      }
      const auto& mask = mask_cache_;  // [nW,T,T]
      const auto nw = mask.size(0);
      attn = (attn.reshape({-1, nw, heads_, t, t}) + mask.unsqueeze(1).unsqueeze(0)).reshape({-1, heads_, t, t});
    }
    auto out = torch::matmul(torch::softmax(attn, -1), qkv_w[2]).transpose(1, 2).reshape({-1, t, c_});
    out = Merge(proj(out), n, hp, wp);
    if (shift_) out = torch::roll(out, {shift_, shift_}, {1, 2});
    if (ph || pw) out = out.index({torch::indexing::Slice(), torch::indexing::Slice(0, h), torch::indexing::Slice(0, w)});
    x = x + out;
    return x + mlp2(torch::gelu(mlp1(norm2(x))));
  }

  int64_t c_, window_, heads_, shift_;
  torch::Tensor mask_cache_;
  int64_t mask_h_ = 0, mask_w_ = 0;
  nn::LayerNorm norm1;
  nn::Linear qkv, proj;
  nn::LayerNorm norm2;
  nn::Linear mlp1, mlp2;
  torch::Tensor bias_table, bias_index;
};
TORCH_MODULE(SwinLayer);

// Window attention then shifted-window attention. [N,C,H,W] -> [N,C,H,W]
struct SwinBranchImpl : nn::Module {
  SwinBranchImpl(int c, int window, int heads)
      : regular(register_module("regular", SwinLayer(c, window, heads, false))),
        shifted(register_module("shifted", SwinLayer(c, window, heads, true))) {}
  torch::Tensor forward(torch::Tensor x) {
    auto t = x.permute({0, 2, 3, 1});
    t = shifted(regular(t));
    return t.permute({0, 3, 1, 2}).contiguous();
  }
  SwinLayer regular, shifted;
};
TORCH_MODULE(SwinBranch);

}  // namespace

RscVariant ParseRscVariant(const std::string& text) {
  if (text == "full") return RscVariant::kFull;
  if (text == "conv") return RscVariant::kConvOnly;
  if (text == "swin") return RscVariant::kSwinOnly;
  if (text == "none") return RscVariant::kNone;
  throw std::invalid_argument("unknown RSC variant '" + text + "' (valid: full, conv, swin, none)");
}

std::string RscVariantName(RscVariant variant) {
  switch (variant) {
    case RscVariant::kFull: return "full";
    case RscVariant::kConvOnly: return "conv";
    case RscVariant::kSwinOnly: return "swin";
    case RscVariant::kNone: return "none";
  }
  return "?";
}

std::string DescribeRsc(RscVariant variant) {
  switch (variant) {
    case RscVariant::kFull:
      return "RSC: C/2 dw3x3+pw1x1 residual | C/2 window + shifted-window attention, CBAM, 1x1 fuse, + identity";
    case RscVariant::kConvOnly:
      return "RSC conv only: C/2 dw3x3+pw1x1 residual | C/2 passed through, CBAM, 1x1 fuse, + identity";
    case RscVariant::kSwinOnly:
      return "RSC Swin only: C/2 passed through | C/2 window + shifted-window attention, CBAM, 1x1 fuse, + identity";
    case RscVariant::kNone: return "RSC removed: identity";
  }
  return "?";
}

RscBlockImpl::RscBlockImpl(int channels, RscVariant variant, int window, int heads)
    : variant_(variant), channels_(channels) {
  if (variant == RscVariant::kNone) return;
  const int half = channels / 2;
  // The ablations keep the split: the missing branch's half passes through unchanged.
  if (variant != RscVariant::kSwinOnly) {
    conv_branch_ = register_module("conv_branch", ConvBranch(half));
  }
  if (variant != RscVariant::kConvOnly) {
    swin_branch_ = register_module("swin_branch", SwinBranch(half, window, heads));
  }
  cbam_ = register_module("cbam", MakeCbam(channels));
  fuse_ = register_module("fuse", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, channels, 1)));
}

torch::Tensor RscBlockImpl::forward(torch::Tensor x) {
  if (variant_ == RscVariant::kNone) return x;
  const auto parts = x.chunk(2, 1);
  auto local = parts[0], global = parts[1];
  if (conv_branch_) local = std::static_pointer_cast<ConvBranchImpl>(conv_branch_)->forward(local);
  if (swin_branch_) global = std::static_pointer_cast<SwinBranchImpl>(swin_branch_)->forward(global);
  return x + fuse_(cbam_->forward(torch::cat({local, global}, 1)));
}

}  // namespace nasgrasp
