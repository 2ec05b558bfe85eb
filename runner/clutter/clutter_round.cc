#include "runner/clutter/clutter_round.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/seeding.h"
#include "model/grasp_drawing.h"
#include "objects/catalogue.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

// The salt of a seed's round stream: ItemSeed(ItemSeed(seed, seed index, kSalt), round).
constexpr std::uint64_t kClutterSalt = 0xC1077E4ULL;

// One attempt's frame for the round's strip: the RGB image with the executed grasp and a label.
cv::Mat AttemptTile(const RgbdFrame& frame, const Detection& detection, const ClutterAttemptRecord& a) {
  cv::Mat tile;
  cv::cvtColor(FrameRgb(frame), tile, cv::COLOR_RGB2BGR);
  cv::rectangle(tile, cv::Rect(detection.crop.u0, detection.crop.v0, detection.crop.size, detection.crop.size),
                cv::Scalar(200, 200, 200), 1);
  if (a.trial.detected) {
    DrawGraspRectangle(&tile, GraspRectangle::FromPixelGrasp(a.trial.grasp),
                       a.trial.success ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 255));
  }
  cv::resize(tile, tile, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  const std::string label = std::to_string(a.step) + ": " + (a.trial.success ? "success " + a.trial.object
                                                                             : ReasonName(a.trial.reason)) +
                            " (" + std::to_string(a.objects_left) + " left)";
  cv::putText(tile, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  cv::putText(tile, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return tile;
}

void WriteRoundStrip(const std::string& path, const std::vector<cv::Mat>& tiles, const ClutterRoundRecord& r) {
  cv::Mat strip;
  cv::hconcat(tiles, strip);
  cv::Mat framed(strip.rows + 26, strip.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  strip.copyTo(framed(cv::Rect(0, 26, strip.cols, strip.rows)));
  const std::string label = "round " + std::to_string(r.index) + " " + r.detector + ": cleared " +
                            std::to_string(r.cleared) + "/" + std::to_string(r.placed) + " in " +
                            std::to_string(r.attempts) + " attempts, ended: " + r.ended;
  cv::putText(framed, label, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  WriteAtomically(path, [&](const std::string& tmp) { return cv::imwrite(tmp, framed); });
}

}  // namespace

struct ClutterWorker::Attempt {
  ClutterAttemptRecord record;
  std::vector<ClutterObject> left;
  cv::Mat tile;
};

std::vector<ClutterRoundSpec> PlanClutterRounds(const Experiment& experiment) {
  if (!experiment.clutter) throw std::invalid_argument(experiment.path + ": not a clutter experiment");
  std::vector<ClutterRoundSpec> plan;
  for (int s = 0; s < experiment.clutter->seeds; ++s) {
    const std::uint64_t stream = ItemSeed(experiment.seed, static_cast<std::uint64_t>(s), kClutterSalt);
    for (int k = 0; k < experiment.clutter->rounds; ++k) {
      for (int d = 0; d < static_cast<int>(experiment.detectors.size()); ++d) {
        ClutterRoundSpec spec;
        spec.index = static_cast<int>(plan.size());
        spec.detector = d;
        spec.seed_index = s;
        spec.round = k;
        spec.seed = ItemSeed(stream, static_cast<std::uint64_t>(k));
        plan.push_back(spec);
      }
    }
  }
  return plan;
}

std::string RoundEnd(const ExperimentClutter& clutter, int objects_left, int failures_in_a_row, int step) {
  if (objects_left == 0) return "cleared";
  if (failures_in_a_row >= clutter.max_failures) return "failures";
  if (step >= clutter.max_attempts) return "attempts";
  return "";
}

std::vector<ObjectSpec> ResolveClutterObjects(const ExperimentClutter& clutter, const ClutterDraw& draw) {
  std::vector<ObjectSpec> specs;
  for (std::size_t k = 0; k < draw.members.size(); ++k) {
    const std::string& name = clutter.set.at(draw.members[k]);
    const CatalogueEntry* entry = Catalogue::Default().Find(name);
    specs.push_back(ResolveObject(name, (entry ? entry->scale : 1.0) * draw.scales[k], 0.0));
  }
  return specs;
}

ClutterWorker::ClutterWorker(const Experiment& experiment) : experiment_(experiment), eyes_(experiment) {
  if (!experiment.clutter) throw std::invalid_argument(experiment.path + ": not a clutter experiment");
}

ClutterWorker::Attempt ClutterWorker::RunAttempt(const ClutterRoundSpec& spec, int step,
                                                 const std::vector<ObjectSpec>& specs, ClutterScene* scene) {
  Attempt out;
  ClutterAttemptRecord& a = out.record;
  a.round = spec.index;
  a.step = step;
  a.objects_left = static_cast<int>(scene->objects.size());
  TrialRecord& r = a.trial;
  r.index = spec.index * ClutterAttemptRecord::kMaxSteps + step;
  r.seed = ItemSeed(spec.seed, static_cast<std::uint64_t>(step), 3);  // the same first frame for every detector
  r.detector = experiment_.detectors[spec.detector].name;
  const auto t0 = Clock::now();
  Appearance appearance;
  appearance.room = experiment_.camera.room;
  std::vector<BodyId> bodies;
  for (std::size_t i = 0; i < scene->placed.size(); ++i) {
    const PlacedObject& placed = scene->placed[i];
    bodies.push_back(placed.body_ids.front());
    if (placed.transparent) appearance.transparent.insert(placed.body_ids.front());
    AddLookMaterials(experiment_.camera.look, *scene->world, placed, specs[scene->objects[i].item], &appearance);
  }
  RgbdFrame frame;
  Detection detection;
  eyes_.See(*scene->world, appearance, RobotMaskIds(*scene->world, bodies), r.seed, &frame);
  const auto command = eyes_.DetectGrasp(spec.detector, frame, false, &detection, &r);
  if (!command) {
    r.reason = FailureReason::kNoGrasp;
  } else {
    r.detected = true;
    r.command = *command;
    try {
      const ClutterAttemptResult result =
          GraspInClutter(experiment_.clutter->scene, experiment_.trial, specs, scene, *command);
      r.success = result.trial.grasp.success;
      r.reason = result.trial.grasp.reason;
      r.detail = result.trial.grasp.detail;
      r.lift_m = result.trial.grasp.lift_height_m;
      r.peak_force_n = result.trial.grasp.max_grip_force_n;
      a.pushed_out = result.pushed_out;
      out.left = result.left;
      if (result.grasped >= 0) {
        const ClutterObject& o = scene->objects[result.grasped];
        r.object = std::filesystem::path(specs[o.item].name).stem().string();
        r.x = o.X_WB.translation().x();
        r.y = o.X_WB.translation().y();
        r.yaw = std::atan2(o.X_WB.linear()(1, 0), o.X_WB.linear()(0, 0));
      }
    } catch (const std::exception& e) {
      r.reason = FailureReason::kUnstable;
      r.detail = std::string("attempt failed: ") + e.what();
    }
  }
  r.trial_s = std::chrono::duration<double>(Clock::now() - t0).count();
  out.tile = AttemptTile(frame, detection, a);
  return out;
}

ClutterRoundResult ClutterWorker::Run(const ClutterRoundSpec& spec, const std::string& strip_dir) {
  const auto t0 = Clock::now();
  const ExperimentClutter& c = *experiment_.clutter;
  ClutterRoundResult result;
  ClutterRoundRecord& round = result.round;
  round.index = spec.index;
  round.detector = experiment_.detectors[spec.detector].name;
  round.seed_index = spec.seed_index;
  round.round = spec.round;
  round.seed = spec.seed;
  const std::vector<ObjectSpec> specs =
      ResolveClutterObjects(c, DrawClutterObjects(c.scene, static_cast<int>(c.set.size()), spec.seed));
  std::optional<std::string> problem;
  std::vector<ClutterObject> objects = SetUpClutter(c.scene, experiment_.trial, specs, ItemSeed(spec.seed, 1), &problem);
  round.placed = static_cast<int>(objects.size());
  round.ended = problem ? "unstable" : "";
  std::vector<cv::Mat> tiles;
  for (int step = 0, failures = 0; round.ended.empty(); ++step) {
    round.ended = RoundEnd(c, static_cast<int>(objects.size()), failures, step);
    if (!round.ended.empty()) break;
    ClutterScene scene = BuildClutterScene(experiment_.trial, specs, objects, c.scene.after_grasp_settle_s);
    if (scene.problem) {
      round.ended = "unstable";
      break;
    }
    Attempt attempt = RunAttempt(spec, step, specs, &scene);
    result.attempts.push_back(attempt.record);
    tiles.push_back(attempt.tile);
    const TrialRecord& r = attempt.record.trial;
    if (!r.detected) {
      round.ended = "no_grasp";
      break;
    }
    ++round.attempts;
    round.cleared += r.success;
    failures = r.success ? 0 : failures + 1;
    objects = attempt.left;
    if (r.reason == FailureReason::kUnstable) round.ended = "unstable";
  }
  round.round_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string& mode = experiment_.outputs.strips;
  const bool failed = round.cleared < round.placed;
  if (!strip_dir.empty() && !tiles.empty() && (mode == "all" || (mode == "failures" && failed))) {
    char name[64];
    std::snprintf(name, sizeof(name), "/round_%05d.png", round.index);
    WriteRoundStrip(strip_dir + name, tiles, round);
  }
  return result;
}

}  // namespace nasgrasp
