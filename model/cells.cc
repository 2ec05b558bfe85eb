#include "model/cells.h"

#include <map>
#include <stdexcept>

namespace nasgrasp {
namespace {

namespace nn = torch::nn;

// Conv -> BN (-> ReLU) as one unit. [N,in,H,W] -> [N,out,H/stride,W/stride]
struct ConvBnImpl : nn::Module {
  ConvBnImpl(int in, int out, int kernel, int stride = 1, int groups = 1, bool relu = true)
      : conv(register_module("conv", nn::Conv2d(nn::Conv2dOptions(in, out, kernel)
                                                    .stride(stride)
                                                    .padding(kernel / 2)
                                                    .groups(groups)
                                                    .bias(false)))),
        bn(register_module("bn", nn::BatchNorm2d(out))),
        relu_(relu) {}
  torch::Tensor forward(torch::Tensor x) {
    x = bn(conv(x));
    return relu_ ? torch::relu(x) : x;
  }
  nn::Conv2d conv;
  nn::BatchNorm2d bn;
  bool relu_;
};
TORCH_MODULE(ConvBn);

// A: plain 3x3 conv.
struct CellA : CellImpl {
  explicit CellA(int c) : body(register_module("body", ConvBn(c, c, 3))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(x); }
  ConvBn body;
};

// B: ResNet basic block (two 3x3 convs, identity skip).
struct CellB : CellImpl {
  explicit CellB(int c)
      : a(register_module("a", ConvBn(c, c, 3))), b(register_module("b", ConvBn(c, c, 3, 1, 1, false))) {}
  torch::Tensor forward(torch::Tensor x) override { return torch::relu(x + b(a(x))); }
  ConvBn a, b;
};

// C: MobileNet separable stack: (dw3x3 -> pw1x1) twice.
struct CellC : CellImpl {
  explicit CellC(int c)
      : dw1(register_module("dw1", ConvBn(c, c, 3, 1, c))),
        pw1(register_module("pw1", ConvBn(c, c, 1))),
        dw2(register_module("dw2", ConvBn(c, c, 3, 1, c))),
        pw2(register_module("pw2", ConvBn(c, c, 1))) {}
  torch::Tensor forward(torch::Tensor x) override { return pw2(dw2(pw1(dw1(x)))); }
  ConvBn dw1, pw1, dw2, pw2;
};

// D: Inception block: 1x1 | 1x1->3x3 | 1x1->5x5 | maxpool->1x1, C/4 channels each, concatenated.
struct CellD : CellImpl {
  explicit CellD(int c)
      : b1(register_module("b1", ConvBn(c, c / 4, 1))),
        b3r(register_module("b3r", ConvBn(c, c / 4, 1))),
        b3(register_module("b3", ConvBn(c / 4, c / 4, 3))),
        b5r(register_module("b5r", ConvBn(c, c / 4, 1))),
        b5(register_module("b5", ConvBn(c / 4, c / 4, 5))),
        bp(register_module("bp", ConvBn(c, c - 3 * (c / 4), 1))) {}
  torch::Tensor forward(torch::Tensor x) override {
    const auto pooled = torch::max_pool2d(x, 3, 1, 1);
    return torch::cat({b1(x), b3(b3r(x)), b5(b5r(x)), bp(pooled)}, 1);
  }
  ConvBn b1, b3r, b3, b5r, b5, bp;
};

// E: ResNet bottleneck: 1x1 C->C/2, 3x3, 1x1 C/2->C, identity skip.
struct CellE : CellImpl {
  explicit CellE(int c)
      : a(register_module("a", ConvBn(c, c / 2, 1))),
        b(register_module("b", ConvBn(c / 2, c / 2, 3))),
        d(register_module("d", ConvBn(c / 2, c, 1, 1, 1, false))) {}
  torch::Tensor forward(torch::Tensor x) override { return torch::relu(x + d(b(a(x)))); }
  ConvBn a, b, d;
};

// F: a single 5x5 conv (wide receptive field, no skip).
struct CellF : CellImpl {
  explicit CellF(int c) : body(register_module("body", ConvBn(c, c, 5))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(x); }
  ConvBn body;
};

// G: inverted-residual-like separable block with identity skip: dw3x3 -> pw1x1 -> dw3x3 -> pw1x1.
struct CellG : CellImpl {
  explicit CellG(int c)
      : dw1(register_module("dw1", ConvBn(c, c, 3, 1, c))),
        pw1(register_module("pw1", ConvBn(c, c, 1))),
        dw2(register_module("dw2", ConvBn(c, c, 3, 1, c))),
        pw2(register_module("pw2", ConvBn(c, c, 1, 1, 1, false))) {}
  torch::Tensor forward(torch::Tensor x) override { return torch::relu(x + pw2(dw2(pw1(dw1(x))))); }
  ConvBn dw1, pw1, dw2, pw2;
};

// H: parallel 3x3 and 1x1 branches summed with the identity (RepVGG-style), then ReLU.
struct CellH : CellImpl {
  explicit CellH(int c)
      : b3(register_module("b3", ConvBn(c, c, 3, 1, 1, false))),
        b1(register_module("b1", ConvBn(c, c, 1, 1, 1, false))),
        bn(register_module("bn", nn::BatchNorm2d(c))) {}
  torch::Tensor forward(torch::Tensor x) override { return torch::relu(b3(x) + b1(x) + bn(x)); }
  ConvBn b3, b1;
  nn::BatchNorm2d bn;
};

// I: strided 3x3 conv C -> 2C.
struct CellI : CellImpl {
  explicit CellI(int c) : body(register_module("body", ConvBn(c, 2 * c, 3, 2))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(x); }
  ConvBn body;
};

// J: 2x2 max-pool then 1x1 conv C -> 2C.
struct CellJ : CellImpl {
  explicit CellJ(int c) : body(register_module("body", ConvBn(c, 2 * c, 1))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(torch::max_pool2d(x, 2, 2)); }
  ConvBn body;
};

// K: residual down-sampling: strided 3x3 conv C -> 2C plus a strided 1x1 projection shortcut.
struct CellK : CellImpl {
  explicit CellK(int c)
      : main(register_module("main", ConvBn(c, 2 * c, 3, 2, 1, false))),
        shortcut(register_module("shortcut", ConvBn(c, 2 * c, 1, 2, 1, false))) {}
  torch::Tensor forward(torch::Tensor x) override { return torch::relu(main(x) + shortcut(x)); }
  ConvBn main, shortcut;
};

// L: separable down-sampling: strided dw3x3 then pw1x1 C -> 2C.
struct CellL : CellImpl {
  explicit CellL(int c)
      : dw(register_module("dw", ConvBn(c, c, 3, 2, c))), pw(register_module("pw", ConvBn(c, 2 * c, 1))) {}
  torch::Tensor forward(torch::Tensor x) override { return pw(dw(x)); }
  ConvBn dw, pw;
};

// M: Inception reduction: strided 3x3 conv (C) concatenated with 2x2 max-pool (C).
struct CellM : CellImpl {
  explicit CellM(int c) : conv(register_module("conv", ConvBn(c, c, 3, 2))) {}
  torch::Tensor forward(torch::Tensor x) override {
    return torch::cat({conv(x), torch::max_pool2d(x, 2, 2)}, 1);
  }
  ConvBn conv;
};

// N: strided 5x5 conv C -> 2C.
struct CellN : CellImpl {
  explicit CellN(int c) : body(register_module("body", ConvBn(c, 2 * c, 5, 2))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(x); }
  ConvBn body;
};

// O: 2x2 max-pool then 3x3 conv C -> 2C.
struct CellO : CellImpl {
  explicit CellO(int c) : body(register_module("body", ConvBn(c, 2 * c, 3))) {}
  torch::Tensor forward(torch::Tensor x) override { return body(torch::max_pool2d(x, 2, 2)); }
  ConvBn body;
};

// P: bottleneck down-sampling: 1x1 C -> C/2, strided 3x3, 1x1 C/2 -> 2C.
struct CellP : CellImpl {
  explicit CellP(int c)
      : a(register_module("a", ConvBn(c, c / 2, 1))),
        b(register_module("b", ConvBn(c / 2, c / 2, 3, 2))),
        d(register_module("d", ConvBn(c / 2, 2 * c, 1))) {}
  torch::Tensor forward(torch::Tensor x) override { return d(b(a(x))); }
  ConvBn a, b, d;
};

}  // namespace

std::shared_ptr<CellImpl> MakeNormalCell(char letter, int c) {
  switch (letter) {
    case 'A': return std::make_shared<CellA>(c);
    case 'B': return std::make_shared<CellB>(c);
    case 'C': return std::make_shared<CellC>(c);
    case 'D': return std::make_shared<CellD>(c);
    case 'E': return std::make_shared<CellE>(c);
    case 'F': return std::make_shared<CellF>(c);
    case 'G': return std::make_shared<CellG>(c);
    case 'H': return std::make_shared<CellH>(c);
    default:
      throw std::invalid_argument(std::string("unknown normal cell '") + letter + "' (valid: A-H)");
  }
}

std::shared_ptr<CellImpl> MakeReductionCell(char letter, int c) {
  switch (letter) {
    case 'I': return std::make_shared<CellI>(c);
    case 'J': return std::make_shared<CellJ>(c);
    case 'K': return std::make_shared<CellK>(c);
    case 'L': return std::make_shared<CellL>(c);
    case 'M': return std::make_shared<CellM>(c);
    case 'N': return std::make_shared<CellN>(c);
    case 'O': return std::make_shared<CellO>(c);
    case 'P': return std::make_shared<CellP>(c);
    default:
      throw std::invalid_argument(std::string("unknown reduction cell '") + letter +
                                  "' (valid: I-P)");
  }
}

std::string DescribeCell(const std::string& name) {
  static const std::map<std::string, std::string> descriptions = {
      {"A", "3x3 conv-BN-ReLU"},
      {"B", "residual: 3x3 conv-BN-ReLU, 3x3 conv-BN, + identity, ReLU"},
      {"C", "separable stack: (dw3x3-BN-ReLU, pw1x1-BN-ReLU) x 2"},
      {"D", "inception: 1x1 | 1x1>3x3 | 1x1>5x5 | maxpool3x3>1x1, C/4 each, concat"},
      {"E", "bottleneck residual: 1x1 C/2, 3x3, 1x1 C, + identity, ReLU"},
      {"F", "5x5 conv-BN-ReLU"},
      {"G", "separable residual: dw3x3, pw1x1, dw3x3, pw1x1, + identity, ReLU"},
      {"H", "parallel 3x3-BN + 1x1-BN + BN(identity), ReLU"},
      {"I", "3x3 conv stride 2, C->2C"},
      {"J", "maxpool 2x2, 1x1 conv C->2C"},
      {"K", "residual down: 3x3 conv s2 C->2C + 1x1 conv s2 shortcut, ReLU"},
      {"L", "separable down: dw3x3 s2, pw1x1 C->2C"},
      {"M", "inception down: 3x3 conv s2 (C) | maxpool 2x2 (C), concat"},
      {"N", "5x5 conv stride 2, C->2C"},
      {"O", "maxpool 2x2, 3x3 conv C->2C"},
      {"P", "bottleneck down: 1x1 C/2, 3x3 s2, 1x1 2C"},
      {"SE", "squeeze-excitation: GAP, FC C/16, ReLU, FC C, sigmoid gate"},
      {"CBAM", "channel gate (avg+max pool, shared MLP) then spatial gate (7x7 conv)"},
      {"EMA", "efficient multi-scale attention: grouped 1x1 (H/W pooling) + 3x3, cross-spatial"},
      {"TMHSA", "multi-head self-attention on <=28x28 pooled tokens, MLP, up-sampled residual"},
      {"SC2A", "spatial-channel cross attention: each gate computed from the other's output"},
      {"TKSA", "top-k sparse channel attention (k = 1/2, 2/3, 3/4, 4/5 mixed)"},
  };
  const auto found = descriptions.find(name);
  return found == descriptions.end() ? "" : found->second;
}

}  // namespace nasgrasp
