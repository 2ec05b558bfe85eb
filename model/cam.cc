#include "model/cam.h"

#include <stdexcept>

namespace nasgrasp {

std::vector<std::string> CamLayers(GraspNetworkImpl& network) { return network.LayerNames(); }

FloatImage GradCam(GraspNetworkImpl& network, const torch::Tensor& input, const std::string& layer) {
  torch::Tensor activation;
  const bool was_training = network.is_training();
  network.eval();
  const GraspMaps maps = network.ForwardCapturing(input, layer, &activation);  // [1,C,h,w]
  if (!activation.defined()) throw std::invalid_argument("layer '" + layer + "' produced no output");
  const auto grad = torch::autograd::grad({maps.quality.sum()}, {activation})[0];
  const auto weights = grad.mean({2, 3}, true);                     // [1,C,1,1]
  auto cam = torch::relu((weights * activation).sum(1, true));      // [1,1,h,w]
  cam = torch::nn::functional::interpolate(
      cam, torch::nn::functional::InterpolateFuncOptions()
               .size(std::vector<int64_t>{input.size(2), input.size(3)})
               .mode(torch::kBilinear)
               .align_corners(false));
  const double hi = cam.max().item<double>();
  if (hi > 0) cam = cam / hi;
  if (was_training) network.train();
  const auto t = cam.detach().squeeze().contiguous();
  FloatImage image;
  image.height = static_cast<int>(t.size(0));
  image.width = static_cast<int>(t.size(1));
  image.data.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  return image;
}

double CamObjectFraction(const FloatImage& cam, const std::vector<bool>& object_mask) {
  if (object_mask.size() != cam.data.size()) throw std::invalid_argument("CAM and mask differ in size");
  double on = 0.0, all = 0.0;
  for (std::size_t i = 0; i < cam.data.size(); ++i) {
    all += cam.data[i];
    if (object_mask[i]) on += cam.data[i];
  }
  return all > 0 ? on / all : 0.0;
}

}  // namespace nasgrasp
