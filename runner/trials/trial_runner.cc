#include "runner/trials/trial_runner.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "model/grasp_drawing.h"
#include "runner/trials/command_detector.h"
#include "objects/catalogue.h"
#include "common/atomic_file.h"
#include "common/seeding.h"
#include "sim/render/depth_sensor.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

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
                            (record.success ? "success" : ReasonName(record.reason));
  cv::putText(strip, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  cv::putText(strip, label, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  WriteAtomically(path, [&](const std::string& tmp) { return cv::imwrite(tmp, strip); });
}

}  // namespace

std::set<int> RobotMaskIds(const World& world, const std::vector<BodyId>& objects) {
  std::set<int> robot;
  for (const BodyInfo& body : world.bodies()) robot.insert(body.id.value);
  robot.erase(world.table().value);
  for (const BodyId id : objects) robot.erase(id.value);
  return robot;
}

std::vector<TrialSpec> PlanTrials(const Experiment& experiment) {
  std::vector<TrialSpec> plan;
  for (int o = 0; o < static_cast<int>(experiment.objects.size()); ++o) {
    for (int p = 0; p < static_cast<int>(experiment.objects[o].poses.list.size()); ++p) {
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

TrialWorker::TrialWorker(const Experiment& experiment)
    : experiment_(experiment), camera_(experiment.camera.Config()), X_WC_true_(experiment.camera.TrueX_WC()) {
  renderer_ = std::make_unique<Renderer>(camera_.intrinsics);
  Lighting lighting;
  lighting.shadows = experiment.camera.shadows;
  renderer_->set_lighting(WithLook(lighting, experiment.camera.look));
  for (const auto& d : experiment.detectors) {
    detectors_.push_back(d.baseline == "hint" ? nullptr : MakeDetector(d, experiment.crop_size, experiment.trial.robot.gripper.stroke_m));
    // In clutter a network sees the whole workspace: its crop is centred on the workspace.
    if (experiment.clutter && detectors_.back()) {
      const Eigen::Vector2d& c = experiment.clutter->scene.centre;
      detectors_.back()->set_crop_centre_W(Eigen::Vector3d(c.x(), c.y(), 0.0));
    }
  }
  for (const auto& o : experiment.objects) objects_.push_back(ResolveObject(o.name, o.scale, o.mass_kg));
}

TrialWorker::~TrialWorker() = default;

std::optional<GraspCommand> TrialWorker::ChooseGrasp(const TrialSpec& spec, const ObjectSpec& object,
                                                    const TrialScene& scene, const RgbdFrame& frame, bool want_cam,
                                                    Detection* detection, TrialRecord* r) {
  if (detectors_[spec.detector] == nullptr) {  // hint: the catalogue's hand-picked grasp (an upper bound)
    r->grasp.quality = std::numeric_limits<double>::quiet_NaN();  // no score to calibrate
    if (object.grasp_hint) return HintedGrasp(*object.grasp_hint, scene.X_WO_rest, experiment_.trial.robot.gripper.stroke_m);
    r->detail = "the object has no hand-picked grasp";
    return std::nullopt;
  }
  return DetectGrasp(spec.detector, frame, want_cam, detection, r);
}

std::optional<GraspCommand> TrialWorker::DetectGrasp(int d, const RgbdFrame& frame, bool want_cam, Detection* detection,
                                                    TrialRecord* r) {
  try {
    *detection = detectors_[d]->Detect(frame, camera_, want_cam);
    r->detect_s = detection->seconds;
    if (detection->grasps.empty()) {
      r->detail = "the detector found no grasp";
      return std::nullopt;
    }
    const PixelGraspConfig planning = PixelGraspFor(experiment_, experiment_.detectors[d]);
    const PixelGraspPlan plan = ChooseRankedGrasp(camera_, frame, detection->grasps, planning,
                                                  GripperPlanning{experiment_.trial.robot.gripper, experiment_.trial.sequence});
    r->grasp = detection->grasps[plan.rank];
    if (!plan.command) r->detail = plan.problem;
    return plan.command;
  } catch (const FrameFilesError&) {
    throw;  // the harness's own failure (a full disk), not the detector's: the run stops
  } catch (const DetectorNeverAnsweredError&) {
    throw;  // a command that never worked: every trial would be no_grasp, so the run stops
  } catch (const std::exception& e) {
    r->detail = std::string("detector failed: ") + e.what();
    return std::nullopt;
  }
}

void TrialWorker::See(const World& world, const Appearance& appearance, const std::set<int>& robot_ids,
                      std::uint64_t seed, RgbdFrame* frame) {
  renderer_->RenderInto(world, X_WC_true_, frame, appearance);  // the believed pose is camera_'s
  ApplyColourSensor(experiment_.camera.look, ItemSeed(seed, 0, 2), &frame->rgb);
  ApplyDepthSensor(experiment_.camera.noise, ItemSeed(seed, 0, 1), appearance.TransparentMaskIds(), frame,
                   camera_.intrinsics.fx);
  if (experiment_.camera.self_filter) ApplySelfFilter(robot_ids, frame);
}

TrialRecord TrialWorker::Run(const TrialSpec& spec, const std::string& strip_dir) {
  const auto t0 = Clock::now();
  const ExperimentObject& object = experiment_.objects[spec.object];
  const ObjectPose& pose = object.poses.list[spec.pose];
  TrialRecord r;
  r.index = spec.index;
  r.seed = spec.seed;
  r.detector = experiment_.detectors[spec.detector].name;
  r.object = std::filesystem::path(object.name).stem().string();
  r.x = pose.x;
  r.y = pose.y;
  r.yaw = pose.yaw;
  const ObjectSpec& object_spec = objects_[spec.object];
  ObjectPlacement placement;
  placement.x = pose.x;
  placement.y = pose.y;
  placement.yaw = pose.yaw;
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
    r.reason = FailureReason::kUnstable;
    r.detail = *scene.problem;
    return finish();
  }
  Appearance appearance;
  appearance.room = experiment_.camera.room;
  if (scene.placed.transparent) appearance.transparent.insert(scene.placed.body_ids.begin(), scene.placed.body_ids.end());
  AddLookMaterials(experiment_.camera.look, *scene.world, scene.placed, object_spec, &appearance);
  See(*scene.world, appearance, RobotMaskIds(*scene.world, scene.placed.body_ids), spec.seed, &frame);
  const bool want_cam = experiment_.outputs.strips != "none" && !strip_dir.empty();
  const auto command = ChooseGrasp(spec, object_spec, scene, frame, want_cam, &detection, &r);
  if (!command) {
    r.reason = FailureReason::kNoGrasp;
    return finish();
  }
  r.detected = true;
  r.command = *command;
  try {
    const TrialResult result = GraspInScene(experiment_.trial, &scene, *command);
    r.success = result.grasp.success;
    r.reason = result.grasp.reason;
    r.detail = result.grasp.detail;
    r.lift_m = result.grasp.lift_height_m;
    r.peak_force_n = result.grasp.max_grip_force_n;
  } catch (const std::exception& e) {
    r.reason = FailureReason::kUnstable;
    r.detail = std::string("trial failed: ") + e.what();
  }
  return finish();
}

}  // namespace nasgrasp
