// The C++ antipodal baseline behind the `command:` protocol (docs/detectors.md), for
// detector_bench: the same detector in process and through the protocol, so the difference is
// the protocol's own cost (writing and reading the frame files, the JSON, the pipe).
// Usage (as a command: detector): protocol_antipodal_server

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "model/antipodal_detector.h"

int main() {
  using nlohmann::json;
  std::string line;
  while (std::getline(std::cin, line)) {
    const json request = json::parse(line);
    json reply{{"id", request["id"]}};
    const cv::Mat depth = cv::imread(request["depth"].get<std::string>(), cv::IMREAD_UNCHANGED);
    const cv::Mat rgb = cv::imread(request["rgb"].get<std::string>(), cv::IMREAD_COLOR);  // read, as a detector would
    json camera;
    std::ifstream(request["camera"].get<std::string>()) >> camera;
    if (depth.empty() || depth.type() != CV_32FC1 || rgb.empty()) {
      reply["error"] = "cannot read the frame files";
    } else {
      const nasgrasp::FloatImage d{depth.cols, depth.rows, std::vector<float>(depth.begin<float>(), depth.end<float>())};
      reply["grasps"] = json::array();
      for (const auto& g : nasgrasp::DetectAntipodalGraspsForStroke(d, camera["fx"].get<double>(), 0.085)) {
        reply["grasps"].push_back({{"u", g.u}, {"v", g.v}, {"angle_rad", g.angle_rad}, {"opening_px", g.opening_px},
                                   {"jaw_px", g.jaw_px}, {"quality", g.quality}});
      }
    }
    std::cout << reply.dump() << std::endl;  // endl: one flushed line per reply
  }
  return 0;
}
