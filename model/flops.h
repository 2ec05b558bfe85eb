#pragma once
// Floating-point operations of one forward pass, counted by LibTorch's profiler (convolutions,
// matrix products, element-wise multiply and add) during a real forward pass.

#include "model/grasp_network.h"

namespace nasgrasp {

/// FLOPs for one [1,in,height,width] image.
double CountFlops(GraspNetworkImpl& network, int height = 224, int width = 224);

}  // namespace nasgrasp
