#pragma once
// Class activation maps (Grad-CAM, Selvaraju et al. 2017) of the grasp-quality output with
// respect to the output of any chosen layer of the searched network.

#include <torch/torch.h>

#include <string>
#include <vector>

#include "model/grasp_network.h"
#include "model/grasp_postprocess.h"

namespace nasgrasp {

/// Names of the layers a CAM can be taken at ("cell0_B", ..., "rsc2").
std::vector<std::string> CamLayers(GraspNetworkImpl& network);

/// The heat map [0, 1] at the input's size: ReLU of the layer's channels weighted by the mean
/// gradient of the summed quality map. @throws std::invalid_argument for an unknown layer
/// (listing the valid ones) or a network without named layers.
FloatImage GradCam(GraspNetworkImpl& network, const torch::Tensor& input, const std::string& layer);

/// The fraction of the map's mass on the object (mask > 0; same size as the map).
double CamObjectFraction(const FloatImage& cam, const std::vector<bool>& object_mask);

}  // namespace nasgrasp
