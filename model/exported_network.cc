#include "model/exported_network.h"

#include <torch/script.h>

#include <opencv2/dnn.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace nasgrasp {
namespace {

FloatImage PlaneOf(const float* data, int height, int width) {
  FloatImage image;
  image.width = width;
  image.height = height;
  image.data.assign(data, data + static_cast<std::size_t>(width) * height);
  return image;
}

// The maps of one output tensor: [H,W], [1,H,W], [K,H,W] or [1,K,H,W], channel by channel.
void AppendTensorMaps(const torch::Tensor& raw, const std::string& path, std::vector<FloatImage>* maps) {
  torch::Tensor t = raw.detach().to(torch::kFloat32).contiguous();
  if (t.dim() == 4 && t.size(0) == 1) t = t[0];
  if (t.dim() == 2) t = t.unsqueeze(0);
  if (t.dim() != 3) {
    throw std::runtime_error(path + ": the network returned a tensor of " + std::to_string(raw.dim()) +
                             " dimensions (expected maps [1,K,H,W], [K,H,W] or [H,W])");
  }
  for (long k = 0; k < t.size(0); ++k) {
    maps->push_back(PlaneOf(t[k].data_ptr<float>(), static_cast<int>(t.size(1)), static_cast<int>(t.size(2))));
  }
}

class TorchScriptNetwork : public ExportedNetwork {
 public:
  explicit TorchScriptNetwork(const std::string& path) : ExportedNetwork(path) {
    try {
      module_ = torch::jit::load(path, torch::kCPU);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": cannot load as TorchScript (torch.jit.trace or torch.jit.script, then .save): " +
                               FirstLine(e.what()));
    }
    module_.eval();
  }

  std::vector<FloatImage> Run(const torch::Tensor& input) override {
    torch::NoGradGuard no_grad;
    torch::jit::IValue out;
    try {
      out = module_.forward({input});
    } catch (const std::exception& e) {
      throw std::runtime_error(path_ + ": the network failed on a " + Shape(input) + " input: " + FirstLine(e.what()));
    }
    std::vector<FloatImage> maps;
    if (out.isTensor()) {
      AppendTensorMaps(out.toTensor(), path_, &maps);
    } else if (out.isTuple() || out.isList()) {
      const auto items = out.isTuple() ? out.toTupleRef().elements().vec() : out.toListRef().vec();
      for (const auto& item : items) {
        if (!item.isTensor()) throw std::runtime_error(path_ + ": the network returned a tuple holding a non-tensor");
        AppendTensorMaps(item.toTensor(), path_, &maps);
      }
    } else {
      throw std::runtime_error(path_ + ": the network returned " + out.tagKind() + " (expected a tensor or a tuple of them)");
    }
    return maps;
  }

  std::string InputMismatch(int channels, int size) override {
    torch::NoGradGuard no_grad;
    const torch::Tensor probe = torch::zeros({1, channels, size, size});
    try {
      module_.forward({probe});
    } catch (const std::exception& e) {
      return "it does not run on a " + Shape(probe) + " input (" + LastLine(e.what()) + ")";
    }
    return "";
  }

 private:
  static std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }
  // TorchScript puts the interpreter's trace first and the failing operation's own error last.
  static std::string LastLine(const std::string& text) {
    std::istringstream lines(text);
    std::string line, last;
    while (std::getline(lines, line)) {
      if (line.find_first_not_of(" \t") != std::string::npos) last = line;
    }
    return last;
  }
  static std::string Shape(const torch::Tensor& t) {
    std::string s = "[";
    for (long k = 0; k < t.dim(); ++k) s += (k ? "," : "") + std::to_string(t.size(k));
    return s + "]";
  }
  torch::jit::script::Module module_;
};

// Protocol-buffer wire format, just enough to walk an ONNX file's fields.
struct WireReader {
  const unsigned char* p;
  const unsigned char* end;
  bool Varint(std::uint64_t* v) {
    *v = 0;
    for (int shift = 0; p < end && shift < 64; shift += 7) {
      const unsigned char b = *p++;
      *v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if (!(b & 0x80)) return true;
    }
    return false;
  }
  // The next field: its number and, for length-delimited ones, its bytes (for varints, `value`);
  // false at the end.
  bool Next(int* field, WireReader* bytes, std::uint64_t* value = nullptr) {
    std::uint64_t key = 0, n = 0;
    if (p >= end || !Varint(&key)) return false;
    *field = static_cast<int>(key >> 3);
    *bytes = WireReader{p, p};
    switch (key & 7) {
      case 0:
        if (!Varint(&n)) return false;
        if (value != nullptr) *value = n;
        return true;
      case 1: p += 8; return p <= end;
      case 5: p += 4; return p <= end;
      case 2:
        if (!Varint(&n) || n > static_cast<std::uint64_t>(end - p)) return false;
        *bytes = WireReader{p, p + n};
        p += n;
        return true;
      default: return false;
    }
  }
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// One ValueInfoProto: its name (1) and, through type (2) -> tensor_type (1) -> shape (2) ->
// dim (1), each dimension's dim_value (1), or -1 for a named free one (dim_param, 2).
void ReadValueInfo(WireReader info, std::string* name, std::vector<long>* dims) {
  const unsigned char* none = info.p;
  WireReader part{none, none}, type{none, none}, tensor{none, none}, shape{none, none}, dim{none, none};
  int field = 0;
  std::uint64_t value = 0;
  while (info.Next(&field, &part)) {
    if (field == 1) *name = std::string(reinterpret_cast<const char*>(part.p), part.end - part.p);
    if (field != 2) continue;
    while (part.Next(&field, &type)) {
      if (field != 1) continue;
      while (type.Next(&field, &tensor)) {
        if (field != 2) continue;
        while (tensor.Next(&field, &shape)) {
          if (field != 1) continue;
          long size = -1;
          while (shape.Next(&field, &dim, &value)) {
            if (field == 1) size = static_cast<long>(value);
          }
          dims->push_back(size);
        }
      }
    }
  }
}

// The shape of the graph's first input that is not a weight (GraphProto.input = 11, minus the
// names of its initializers, 5, TensorProto.name = 8). Empty when the file cannot be walked.
std::vector<long> OnnxGraphInputShape(const std::string& path) {
  const std::string data = ReadFile(path);
  const auto* begin = reinterpret_cast<const unsigned char*>(data.data());
  WireReader model{begin, begin + data.size()}, bytes{begin, begin};
  int field = 0;
  while (model.Next(&field, &bytes)) {
    if (field != 7) continue;
    std::vector<std::string> weights;
    std::vector<std::pair<std::string, std::vector<long>>> inputs;
    WireReader graph = bytes, item{begin, begin}, part{begin, begin};
    while (graph.Next(&field, &item)) {
      if (field == 5) {
        WireReader tensor = item;
        while (tensor.Next(&field, &part)) {
          if (field == 8) weights.emplace_back(reinterpret_cast<const char*>(part.p), part.end - part.p);
        }
      } else if (field == 11) {
        inputs.emplace_back();
        ReadValueInfo(item, &inputs.back().first, &inputs.back().second);
      }
    }
    for (const auto& [name, dims] : inputs) {
      if (std::find(weights.begin(), weights.end(), name) == weights.end()) return dims;
    }
  }
  return {};
}

// The graph's output names in the file's order (ModelProto.graph = 7, GraphProto.output = 12,
// ValueInfoProto.name = 1). OpenCV lists them sorted by name, which would shuffle a network's
// tuple of maps. Empty when the file cannot be walked.
std::vector<std::string> OnnxGraphOutputs(const std::string& path) {
  const std::string data = ReadFile(path);
  const auto* begin = reinterpret_cast<const unsigned char*>(data.data());
  WireReader model{begin, begin + data.size()}, field_bytes{begin, begin};
  std::vector<std::string> names;
  int field = 0;
  while (model.Next(&field, &field_bytes)) {
    if (field != 7) continue;
    WireReader graph = field_bytes, output{begin, begin};
    while (graph.Next(&field, &output)) {
      if (field != 12) continue;
      WireReader info = output, name{begin, begin};
      while (info.Next(&field, &name)) {
        if (field == 1) names.emplace_back(reinterpret_cast<const char*>(name.p), name.end - name.p);
      }
    }
  }
  return names;
}

class OnnxNetwork : public ExportedNetwork {
 public:
  explicit OnnxNetwork(const std::string& path) : ExportedNetwork(path) {
    try {
      net_ = cv::dnn::readNetFromONNX(path);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(path + ": OpenCV cannot read it as ONNX: " + e.msg);
    }
    if (net_.empty()) throw std::runtime_error(path + ": OpenCV read an empty ONNX network");
    net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    outputs_ = net_.getUnconnectedOutLayersNames();
    std::vector<std::string> ordered = OnnxGraphOutputs(path), sorted_a = ordered, sorted_b = outputs_;
    std::sort(sorted_a.begin(), sorted_a.end());
    std::sort(sorted_b.begin(), sorted_b.end());
    if (sorted_a == sorted_b) outputs_ = ordered;  // else OpenCV renamed them: keep its order
  }

  std::string InputMismatch(int channels, int size) override {
    const std::vector<long> dims = OnnxGraphInputShape(path_);
    if (dims.size() != 4) return "";  // not declared as [N,C,H,W]: nothing to hold it to
    const bool ok = (dims[1] < 0 || dims[1] == channels) && (dims[2] < 0 || dims[2] == size) &&
                    (dims[3] < 0 || dims[3] == size);
    if (ok) return "";
    std::string shape = "[";
    for (std::size_t k = 0; k < dims.size(); ++k) shape += (k ? "," : "") + (dims[k] < 0 ? "N" : std::to_string(dims[k]));
    return "its input is declared " + shape + "]";
  }

  std::vector<FloatImage> Run(const torch::Tensor& input) override {
    const torch::Tensor x = input.to(torch::kFloat32).contiguous();
    const int shape[4] = {static_cast<int>(x.size(0)), static_cast<int>(x.size(1)), static_cast<int>(x.size(2)),
                          static_cast<int>(x.size(3))};
    const cv::Mat blob(4, shape, CV_32F, const_cast<float*>(x.data_ptr<float>()));  // [1,C,S,S]
    std::vector<cv::Mat> outs;
    try {
      net_.setInput(blob);
      net_.forward(outs, outputs_);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(path_ + ": the network failed: " + e.msg);
    }
    std::vector<FloatImage> maps;
    for (const cv::Mat& m : outs) {
      std::vector<long> sizes(m.size.p, m.size.p + m.dims);
      const torch::Tensor t = torch::from_blob(const_cast<float*>(m.ptr<float>()), sizes, torch::kFloat32);
      AppendTensorMaps(t, path_, &maps);
    }
    return maps;
  }

 private:
  cv::dnn::Net net_;
  std::vector<std::string> outputs_;  // the graph's outputs in the file's order
};

FloatImage Apply(const FloatImage& in, float (*f)(float)) {
  FloatImage out = in;
  for (float& x : out.data) x = f(x);
  return out;
}

}  // namespace

std::unique_ptr<ExportedNetwork> LoadTorchScriptNetwork(const std::string& path) {
  return std::make_unique<TorchScriptNetwork>(path);
}

std::unique_ptr<ExportedNetwork> LoadOnnxNetwork(const std::string& path) { return std::make_unique<OnnxNetwork>(path); }

GraspMaps DecodeMaps(const std::vector<FloatImage>& raw, const MapOutputConfig& output) {
  if (raw.size() != output.order.size()) {
    throw std::runtime_error("the network returned " + std::to_string(raw.size()) + " maps, its output order names " +
                             std::to_string(output.order.size()));
  }
  std::map<std::string, const FloatImage*> by_name;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (raw[k].width != raw[0].width || raw[k].height != raw[0].height) {
      throw std::runtime_error("the network's maps differ in size");
    }
    by_name[output.order[k]] = &raw[k];
  }
  FloatImage quality = *by_name.at("quality"), cos2, sin2;
  if (output.quality_activation == "sigmoid") {
    quality = Apply(quality, [](float x) { return 1.0f / (1.0f + std::exp(-x)); });
  }
  if (output.angle_encoding == "angle") {
    cos2 = Apply(*by_name.at("angle"), [](float a) { return std::cos(2.0f * a); });
    sin2 = Apply(*by_name.at("angle"), [](float a) { return std::sin(2.0f * a); });
  } else {
    cos2 = *by_name.at("cos2");
    sin2 = *by_name.at("sin2");
  }
  auto tensor = [](const FloatImage& m) {
    return torch::from_blob(const_cast<float*>(m.data.data()), {1, 1, m.height, m.width}, torch::kFloat32).clone();
  };
  return GraspMaps{tensor(quality), tensor(cos2), tensor(sin2), tensor(*by_name.at("width"))};
}

CropDetection DetectWithExportedNetwork(ExportedNetwork& network, const MapConventions& conventions,
                                        const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                                        PostprocessConfig post) {
  CropDetection d;
  d.input = PrepareMapInput(rgb, depth, crop, conventions.input);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    d.maps = DecodeMaps(network.Run(d.input), conventions.output);
  } catch (const std::out_of_range&) {
    throw std::runtime_error(network.path() + ": output.order does not name every map");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(network.path(), 0) == 0 ? what : network.path() + ": " + what);
  }
  post.width_scale_px = conventions.output.width_scale_px;
  for (const auto& g : ExtractGrasps(ToFloatImage(d.maps.quality), ToFloatImage(d.maps.cos2),
                                     ToFloatImage(d.maps.sin2), ToFloatImage(d.maps.width), post)) {
    d.grasps.push_back(CropToImage(g, crop, static_cast<int>(d.maps.quality.size(3))));
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace nasgrasp
