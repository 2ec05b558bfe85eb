#include "runner/trial_runner.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "model/grasp_drawing.h"
#include "objects/catalogue.h"
#include "runner/seeding.h"
#include "sim/depth_sensor.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> SplitCsv(const std::string& line, std::size_t fields) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() + 1 < fields) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) break;
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  out.push_back(line.substr(start));
  return out;
}

// RGB | depth | predicted grasp | CAM overlay, each 320 x 240.
void WriteStrip(const std::string& path, const RgbdFrame& frame, const Detection& detection,
                const TrialRecord& record) {
  const cv::Size tile(320, 240);
  cv::Mat rgb;
  cv::cvtColor(FrameRgb(frame), rgb, cv::COLOR_RGB2BGR);
  cv::Mat depth8, depth_colour;
  cv::Mat depth = FrameDepth(frame);
  double lo = 0, hi = 0;
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, depth > 0);
  depth.convertTo(depth8, CV_8U, -255.0 / std::max(1e-6, hi - lo), 255.0 * hi / std::max(1e-6, hi - lo));
  cv::applyColorMap(depth8, depth_colour, cv::COLORMAP_VIRIDIS);
  cv::Mat grasp = rgb.clone();
  cv::rectangle(grasp, cv::Rect(detection.crop.u0, detection.crop.v0, detection.crop.size, detection.crop.size),
                cv::Scalar(200, 200, 200), 1);
  for (std::size_t i = 0; i < detection.grasps.size(); ++i) {
    DrawGraspRectangle(&grasp, GraspRectangle::FromPixelGrasp(detection.grasps[i]),
                       i == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 255));
  }
  cv::Mat cam_view = rgb.clone();
  if (!detection.cam.empty()) {
    const cv::Rect box(detection.crop.u0, detection.crop.v0, detection.crop.size, detection.crop.size);
    cv::Mat heat8, heat, blended;
    detection.cam.convertTo(heat8, CV_8U, 255.0);
    cv::applyColorMap(heat8, heat, cv::COLORMAP_JET);
    cv::resize(heat, heat, box.size());
    cv::addWeighted(cam_view(box), 0.5, heat, 0.5, 0.0, blended);
    blended.copyTo(cam_view(box));
  }
  std::vector<cv::Mat> tiles{rgb, depth_colour, grasp, cam_view};
  for (auto& t : tiles) cv::resize(t, t, tile, 0, 0, cv::INTER_AREA);
  cv::Mat strip;
  cv::hconcat(tiles, strip);
  const std::string label = "#" + std::to_string(record.index) + " " + record.detector + " / " + record.object + ": " +
                            (record.success ? "success" : record.reason);
  cv::putText(strip, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  cv::putText(strip, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::imwrite(path, strip);
}

}  // namespace

std::vector<TrialSpec> PlanTrials(const Experiment& experiment) {
  std::vector<TrialSpec> plan;
  for (int o = 0; o < static_cast<int>(experiment.objects.size()); ++o) {
    for (int p = 0; p < static_cast<int>(experiment.objects[o].poses.size()); ++p) {
      for (int d = 0; d < static_cast<int>(experiment.detectors.size()); ++d) {
        TrialSpec t;
        t.index = static_cast<int>(plan.size());
        t.detector = d;
        t.object = o;
        t.pose = p;
        // The scene's randomness depends on the object and pose, not on the detector, so every
        // detector faces exactly the same trial.
        t.seed = ItemSeed(experiment.seed, static_cast<std::uint64_t>(o) * 100003ULL + p);
        plan.push_back(t);
      }
    }
  }
  return plan;
}

std::string TrialCsvHeader() {
  return "index,seed,detector,object,x,y,yaw,detected,u,v,angle_rad,opening_px,grasp_x,grasp_y,grasp_z,grasp_yaw,"
         "width_m,outcome,reason,lift_m,peak_force_n,detect_s,trial_s,detail";
}

std::string TrialCsvRow(const TrialRecord& r) {
  std::string detail = r.detail;
  for (char& c : detail) {
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  }
  char line[1024];
  std::snprintf(line, sizeof(line),
                "%d,%llu,%s,%s,%.4f,%.4f,%.4f,%d,%.2f,%.2f,%.4f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%s,%s,%.4f,%.2f,%.4f,%.3f,%s",
                r.index, static_cast<unsigned long long>(r.seed), r.detector.c_str(), r.object.c_str(), r.pose.x,
                r.pose.y, r.pose.yaw, r.detected ? 1 : 0, r.grasp.u, r.grasp.v, r.grasp.angle_rad, r.grasp.opening_px,
                r.command.p_WT.x(), r.command.p_WT.y(), r.command.p_WT.z(), r.command.yaw, r.command.width_m,
                r.success ? "success" : "failure", r.reason.c_str(), r.lift_m, r.peak_force_n, r.detect_s, r.trial_s,
                detail.c_str());
  return line;
}

TrialRecord ParseTrialCsvRow(const std::string& line, const std::string& where) {
  const auto f = SplitCsv(line, 24);
  if (f.size() != 24) throw std::runtime_error(where + ": expected 24 fields, got " + std::to_string(f.size()));
  TrialRecord r;
  try {
    r.index = std::stoi(f[0]);
    r.seed = std::stoull(f[1]);
    r.detector = f[2];
    r.object = f[3];
    r.pose = {std::stod(f[4]), std::stod(f[5]), std::stod(f[6])};
    r.detected = f[7] == "1";
    r.grasp.u = std::stod(f[8]);
    r.grasp.v = std::stod(f[9]);
    r.grasp.angle_rad = std::stod(f[10]);
    r.grasp.opening_px = std::stod(f[11]);
    r.command.p_WT = {std::stod(f[12]), std::stod(f[13]), std::stod(f[14])};
    r.command.yaw = std::stod(f[15]);
    r.command.width_m = std::stod(f[16]);
    r.success = f[17] == "success";
    r.reason = f[18];
    r.lift_m = std::stod(f[19]);
    r.peak_force_n = std::stod(f[20]);
    r.detect_s = std::stod(f[21]);
    r.trial_s = std::stod(f[22]);
    r.detail = f[23];
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": malformed trial row (" + e.what() + ")");
  }
  return r;
}

TrialWorker::TrialWorker(const Experiment& experiment) : experiment_(experiment) {
  renderer_ = std::make_unique<Renderer>(experiment.camera.intrinsics);
  for (const auto& d : experiment.detectors) {
    detectors_.push_back(d.baseline == "hint" ? nullptr : MakeDetector(d, experiment.crop_size));
  }
}

TrialWorker::~TrialWorker() = default;

TrialRecord TrialWorker::Run(const TrialSpec& spec, const std::string& strip_dir) {
  const auto t0 = Clock::now();
  const ExperimentObject& object = experiment_.objects[spec.object];
  TrialRecord r;
  r.index = spec.index;
  r.seed = spec.seed;
  r.detector = experiment_.detectors[spec.detector].name;
  r.object = std::filesystem::path(object.name).stem().string();
  r.pose = object.poses[spec.pose];
  const ObjectSpec object_spec = ResolveObject(object.name, object.scale, object.mass_kg);
  ObjectPlacement placement;
  placement.x = r.pose.x;
  placement.y = r.pose.y;
  placement.yaw = r.pose.yaw;
  placement.seed = spec.seed;
  TrialScene scene = SetUpTrialScene(experiment_.trial, object_spec, placement);
  RgbdFrame frame;
  Detection detection;
  auto finish = [&]() {
    r.trial_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::string& mode = experiment_.outputs.strips;
    if (!strip_dir.empty() && frame.width > 0 && (mode == "all" || (mode == "failures" && !r.success))) {
      char name[64];
      std::snprintf(name, sizeof(name), "/trial_%05d.png", r.index);
      WriteStrip(strip_dir + name, frame, detection, r);
    }
    return r;
  };
  if (scene.problem) {
    r.reason = ReasonName(FailureReason::kUnstable);
    r.detail = *scene.problem;
    return finish();
  }
  std::set<int> transparent;
  for (const auto& body : scene.world->bodies()) {
    if (body.transparent) transparent.insert(body.id);
  }
  renderer_->RenderInto(*scene.world, experiment_.camera.X_WC, &frame);
  ApplyDepthSensor(experiment_.sensor, ItemSeed(spec.seed, 0, 1), transparent, &frame);

  std::optional<GraspCommand> command;
  Detector* detector = detectors_[spec.detector].get();
  if (detector == nullptr) {  // hint: the catalogue's hand-picked grasp (an upper bound)
    if (object_spec.grasp_hint) command = HintedGrasp(*object_spec.grasp_hint, scene.X_WO_rest);
    else r.detail = "the object has no hand-picked grasp";
  } else {
    try {
      const bool want_cam = experiment_.outputs.strips != "none" && !strip_dir.empty();
      detection = detector->Detect(frame, experiment_.camera, want_cam);
      r.detect_s = detection.seconds;
      if (detection.grasps.empty()) {
        r.detail = "the detector found no grasp";
      } else {
        r.grasp = detection.grasps.front();
        command = CommandFromPixelGrasp(experiment_.camera, frame, r.grasp, pixel_grasp_);
        if (!command) r.detail = "no depth under the detected grasp";
      }
    } catch (const std::exception& e) {
      r.detail = std::string("detector failed: ") + e.what();
    }
  }
  if (!command) {
    r.reason = ReasonName(FailureReason::kNoGrasp);
    return finish();
  }
  r.detected = true;
  r.command = *command;
  try {
    const TrialResult result = GraspInScene(experiment_.trial, &scene, *command);
    r.success = result.grasp.success;
    r.reason = ReasonName(result.grasp.reason);
    r.detail = result.grasp.detail;
    r.lift_m = result.grasp.lift_height_m;
    r.peak_force_n = result.grasp.max_grip_force_n;
  } catch (const std::exception& e) {
    r.reason = ReasonName(FailureReason::kUnstable);
    r.detail = std::string("trial failed: ") + e.what();
  }
  return finish();
}

}  // namespace nasgrasp
