#include "runner/trials/command_detector.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <limits>
#include <stdexcept>

#include "model/preprocess.h"
#include "sim/render/render_output.h"

namespace nasgrasp {
namespace {

// A reply without `quality` gives no score: the trial records none (calibration leaves it out).
constexpr double kNoScore = std::numeric_limits<double>::quiet_NaN();

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double Number(const json& grasp, const char* key, int index) {
  const auto it = grasp.find(key);
  if (it == grasp.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    throw std::runtime_error("grasp " + std::to_string(index) + ": `" + key + "` missing or not a finite number");
  }
  return it->get<double>();
}

// The image closing line of a top-down grasp in W: angle from +u towards -v, in (-pi/2, pi/2].
PixelGrasp WorldToPixel(const json& g, int index, const CameraConfig& camera) {
  const auto p = g.find("p_WT");
  if (p == g.end() || !p->is_array() || p->size() != 3) {
    throw std::runtime_error("grasps_world " + std::to_string(index) + ": `p_WT` must be [x, y, z] in metres");
  }
  Eigen::Vector3d p_WT;
  for (int k = 0; k < 3; ++k) {
    if (!(*p)[k].is_number()) throw std::runtime_error("grasps_world " + std::to_string(index) + ": `p_WT` not numbers");
    p_WT[k] = (*p)[k].get<double>();
  }
  const double yaw = Number(g, "yaw_rad", index), width = Number(g, "width_m", index);
  const Eigen::Vector3d along(std::cos(yaw), std::sin(yaw), 0.0);
  auto pixel = [&](const Eigen::Vector3d& p_W) { return Project(camera.intrinsics, camera.X_WC.inverse() * p_W); };
  const Eigen::Vector2d c = pixel(p_WT), a = pixel(p_WT - 0.5 * width * along), b = pixel(p_WT + 0.5 * width * along);
  PixelGrasp out;
  out.u = c.x();
  out.v = c.y();
  double angle = std::atan2(-(b.y() - a.y()), b.x() - a.x());
  if (angle <= -M_PI / 2) angle += M_PI;
  if (angle > M_PI / 2) angle -= M_PI;
  out.angle_rad = angle;
  out.opening_px = (b - a).norm();
  out.jaw_px = 0.5 * out.opening_px;
  out.quality = g.contains("quality") ? Number(g, "quality", index) : kNoScore;
  return out;
}

PixelGrasp PixelFromJson(const json& g, int index) {
  PixelGrasp out;
  out.u = Number(g, "u", index);
  out.v = Number(g, "v", index);
  out.angle_rad = Number(g, "angle_rad", index);
  out.opening_px = Number(g, "opening_px", index);
  out.jaw_px = g.contains("jaw_px") ? Number(g, "jaw_px", index) : 0.5 * out.opening_px;
  out.quality = g.contains("quality") ? Number(g, "quality", index) : kNoScore;
  return out;
}

std::string MakeScratchDir() {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() /
                       ("nasgrasp-detector-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw FrameFilesError("cannot make the scratch folder " + dir.string() + ": " + ec.message());
  return dir.string();
}

void WriteOrThrow(const std::string& path, const cv::Mat& image, const std::vector<int>& params = {}) {
  bool written = false;
  try {
    written = cv::imwrite(path, image, params);
  } catch (const cv::Exception&) {
  }
  if (!written) throw FrameFilesError("cannot write " + path + " (disk full?)");
}

}  // namespace

std::vector<PixelGrasp> ParseCommandReply(const std::string& line, long id, const CameraConfig& camera) {
  json reply;
  try {
    reply = json::parse(line);
  } catch (const json::exception&) {
    throw std::runtime_error("the reply is not JSON: '" + line.substr(0, 80) + "'");
  }
  if (!reply.is_object()) throw std::runtime_error("the reply is not a JSON object: '" + line.substr(0, 80) + "'");
  if (!reply.contains("id") || !reply["id"].is_number_integer() || reply["id"].get<long>() != id) {
    throw std::runtime_error("the reply's id is not the request's (" + std::to_string(id) + ")");
  }
  if (reply.contains("error")) throw std::runtime_error("the detector reported: " + reply["error"].dump());
  const bool world = reply.contains("grasps_world");
  const json& list = world ? reply["grasps_world"] : reply.contains("grasps") ? reply["grasps"] : json();
  if (!list.is_array()) throw std::runtime_error("the reply has no `grasps` (or `grasps_world`) list");
  std::vector<PixelGrasp> grasps;
  const int w = camera.intrinsics.width, h = camera.intrinsics.height;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const int index = static_cast<int>(k);
    if (!list[k].is_object()) throw std::runtime_error("grasp " + std::to_string(k) + " is not an object");
    PixelGrasp g = world ? WorldToPixel(list[k], index, camera) : PixelFromJson(list[k], index);
    if (g.u < -0.5 || g.v < -0.5 || g.u >= w - 0.5 || g.v >= h - 0.5) {
      char where[96];
      std::snprintf(where, sizeof(where), "grasp %d at (%.1f, %.1f) px is outside the %d x %d image", index, g.u,
                    g.v, w, h);
      throw std::runtime_error(where);
    }
    if (!(g.opening_px > 0)) throw std::runtime_error("grasp " + std::to_string(k) + ": opening must be positive");
    grasps.push_back(g);
  }
  return grasps;
}

CommandDetector::CommandDetector(CommandDetectorConfig config)
    : config_(std::move(config)), scratch_dir_(MakeScratchDir()) {}

CommandDetector::~CommandDetector() {
  child_.reset();
  std::error_code ec;
  fs::remove_all(scratch_dir_, ec);
}

void CommandDetector::FailAndRestart(const std::string& what) {
  std::string detail = what;
  if (child_) {
    child_->Kill();
    const std::string log = TailOfFile(scratch_dir_ + "/stderr.log", 3);
    if (!log.empty()) detail += "; its stderr ends: " + log;
  }
  child_.reset();  // the next request starts a fresh child
  std::error_code ec;
  fs::remove(scratch_dir_ + "/stderr.log", ec);
  if (replies_ == 0 && ++failures_before_reply_ >= kTriesBeforeGivingUp) {
    throw DetectorNeverAnsweredError("detector '" + config_.name + "' answered none of its first " +
                                     std::to_string(failures_before_reply_) + " requests; the last: " + detail);
  }
  throw std::runtime_error(detail);
}

std::string CommandDetector::Exchange(const std::string& request) {
  if (!child_) {
    child_ = std::make_unique<ChildProcess>(config_.command, config_.working_dir, scratch_dir_ + "/stderr.log");
    ++starts_;
  }
  if (!child_->WriteLine(request)) {
    child_->Kill();
    FailAndRestart("`" + config_.command + "` is not reading its requests (" +
                   child_->ExitDescription().value_or("ended") + ")");
  }
  std::string line;
  switch (child_->ReadLine(config_.timeout_s, &line)) {
    case ChildProcess::ReadStatus::kLine:
      return line;
    case ChildProcess::ReadStatus::kTimeout:
      FailAndRestart("`" + config_.command + "` gave no reply within " + std::to_string(config_.timeout_s) +
                     " s (killed)");
    case ChildProcess::ReadStatus::kClosed:
      child_->Kill();  // reaps it: the status is the real exit status
      FailAndRestart("`" + config_.command + "` ended before replying (" +
                     child_->ExitDescription().value_or("ended") + ")");
  }
  return line;
}

Detection CommandDetector::Detect(const RgbdFrame& frame, const CameraConfig& camera, bool) {
  Detection d;
  const auto t0 = Clock::now();
  const std::string rgb_path = scratch_dir_ + "/rgb.png", depth_path = scratch_dir_ + "/depth.tiff",
                    camera_path = scratch_dir_ + "/camera.json";
  // The PNG (5 ms at level 1; 7 ms stored) is encoded beside the rest of the request.
  auto rgb_written = std::async(std::launch::async, [&] {
    cv::Mat bgr;
    cv::cvtColor(FrameRgb(frame), bgr, cv::COLOR_RGB2BGR);
    WriteOrThrow(rgb_path, bgr, {cv::IMWRITE_PNG_COMPRESSION, 1});
  });
  const Point2 c = CropCentre(frame, camera);
  d.crop = CropAround(frame.width, frame.height, c.u, c.v, config_.crop_size);
  WriteOrThrow(depth_path, FrameDepth(frame));
  {
    std::ofstream out(camera_path);
    out << CameraJson(camera);
    if (!out.flush()) throw FrameFilesError("cannot write " + camera_path + " (disk full?)");
  }
  rgb_written.get();  // rethrows a failed write
  const long id = next_id_++;
  const json request = {{"id", id},
                        {"rgb", rgb_path},
                        {"depth", depth_path},
                        {"camera", camera_path},
                        {"crop", {{"u0", d.crop.u0}, {"v0", d.crop.v0}, {"size", d.crop.size}}},
                        {"top_k", config_.top_k}};
  const std::string line = Exchange(request.dump());
  try {
    d.grasps = ParseCommandReply(line, id, camera);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    // A line that is not a reply leaves the stream out of step: start the child again.
    if (what.rfind("the reply is not", 0) == 0 || what.rfind("the reply's id", 0) == 0) FailAndRestart(what);
    ++replies_;  // a reply, if a wrong one: the detector is alive
    throw;
  }
  ++replies_;
  d.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return d;
}

}  // namespace nasgrasp
