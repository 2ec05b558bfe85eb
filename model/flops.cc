#include "model/flops.h"

#include <torch/csrc/autograd/profiler_legacy.h>

namespace nasgrasp {

double CountFlops(GraspNetworkImpl& network, int height, int width) {
  namespace profiler = torch::autograd::profiler;
  torch::NoGradGuard no_grad;
  network.eval();
  const auto x = torch::rand({1, network.spec.input_channels(), height, width});
  const torch::profiler::impl::ProfilerConfig config(torch::profiler::impl::ProfilerState::CPU,
                                                     /*report_input_shapes=*/true,
                                                     /*profile_memory=*/false,
                                                     /*with_stack=*/false, /*with_flops=*/true);
  double total = 0.0;
  {
    profiler::TLSLegacyProfilerGuard guard(config, [&](const profiler::thread_event_lists& lists) {
      for (const auto& list : lists) {
        for (const auto& event : list) total += static_cast<double>(const_cast<profiler::LegacyEvent&>(event).flops());
      }
    });
    network.forward(x);
  }
  return total;
}

}  // namespace nasgrasp
