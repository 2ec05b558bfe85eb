#include "sim/render/render_output.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/atomic_file.h"

namespace nasgrasp {
namespace {

void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  WriteAtomically(path.string(), [&](const std::string& tmp) { return cv::imwrite(tmp, image); });
}

void WriteText(const std::filesystem::path& path, const std::string& text) { WriteFileAtomically(path.string(), text); }

}  // namespace

std::string CameraJson(const CameraConfig& camera) {
  const auto& k = camera.intrinsics;
  nlohmann::json j;
  j["width"] = k.width;
  j["height"] = k.height;
  j["fx"] = k.fx;
  j["fy"] = k.fy;
  j["cx"] = k.cx;
  j["cy"] = k.cy;
  j["near"] = k.near_m;
  j["far"] = k.far_m;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(camera.X_WC.matrix()(r, c));
    rows.push_back(row);
  }
  j["X_WC"] = rows;
  j["convention"] = "X right, Y down, Z forward; pixel (0,0) = centre of the top-left pixel; "
                    "depth = Z in metres, 0 = no return";
  return j.dump(2) + "\n";
}

void WriteFrame(const std::string& dir, const RgbdFrame& frame, const World& world,
                const CameraConfig& camera) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path out(dir);
  const int w = frame.width, h = frame.height;
  cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImage(out / "rgb.png", bgr);
  cv::Mat depth(h, w, CV_32FC1, const_cast<float*>(frame.depth.data()));
  WriteImage(out / "depth.tiff", depth);
  // Colour map over the valid depth range; holes stay black.
  double lo = 1e9, hi = 0;
  for (float z : frame.depth) {
    if (z > 0) {
      lo = std::min<double>(lo, z);
      hi = std::max<double>(hi, z);
    }
  }
  cv::Mat scaled(h, w, CV_8UC1, cv::Scalar(0));
  if (hi > lo) depth.convertTo(scaled, CV_8UC1, -255.0 / (hi - lo), 255.0 * hi / (hi - lo));
  cv::Mat vis;
  cv::applyColorMap(scaled, vis, cv::COLORMAP_TURBO);
  vis.setTo(cv::Scalar(0, 0, 0), depth <= 0);
  WriteImage(out / "depth_vis.png", vis);
  cv::Mat mask(h, w, CV_16UC1, const_cast<std::uint16_t*>(frame.mask.data()));
  WriteImage(out / "mask.png", mask);
  nlohmann::json labels = nlohmann::json::object();
  labels["0"] = "background";
  for (const auto& body : world.bodies()) labels[std::to_string(body.id.value)] = body.name;
  WriteText(out / "labels.json", labels.dump(2) + "\n");
  WriteText(out / "camera.json", CameraJson(camera));
}

CameraConfig ParseCameraJson(const std::string& text, const std::string& source) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    CameraConfig camera;
    auto& k = camera.intrinsics;
    k.width = j.at("width");
    k.height = j.at("height");
    k.fx = j.at("fx");
    k.fy = j.at("fy");
    k.cx = j.at("cx");
    k.cy = j.at("cy");
    k.near_m = j.at("near");
    k.far_m = j.at("far");
    Eigen::Matrix4d X;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) X(r, c) = j.at("X_WC").at(r).at(c);
    }
    camera.X_WC.matrix() = X;
    camera.Validate();
    return camera;
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": bad camera (needs width, height, fx, fy, cx, cy, near, far, "
                             "X_WC 4x4): " + e.what());
  }
}

CameraConfig ReadCameraJson(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open camera file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseCameraJson(text.str(), path);
}

}  // namespace nasgrasp
