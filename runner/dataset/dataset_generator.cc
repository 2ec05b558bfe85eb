#include "runner/dataset/dataset_generator.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/progress_line.h"
#include "common/seeding.h"
#include "common/text_format.h"
#include "common/worker_processes.h"
#include "model/antipodal_detector.h"
#include "model/grasp_dataset.h"
#include "sim/render/render_output.h"
#include "sim/physics/world.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

fs::path DoneMarker(const DatasetGeneratorConfig& config, int index) {
  return fs::path(config.out_dir) / "_done" / std::to_string(index);
}

void WriteImage(const fs::path& path, const cv::Mat& image) {
  WriteAtomically(path.string(), [&](const std::string& tmp) { return cv::imwrite(tmp, image); });
}

void WriteText(const fs::path& path, const std::string& text) { WriteFileAtomically(path.string(), text); }

// What a blow-up leaves behind: a NaN in the object's pose; the next step must report it.
std::optional<std::string> InjectNan(World* world, BodyId object_id) {
  Eigen::Isometry3d X_WO = world->RigidBodyPose(object_id);
  X_WO.translation().x() = std::numeric_limits<double>::quiet_NaN();
  world->SetRigidBodyPose(object_id, X_WO);
  const auto problem = world->Step();
  return problem ? problem : std::optional<std::string>("injected NaN was not detected");
}

// A scene whose physics went wrong is recorded as done with its reason (kFailedPrefix in the
// marker), so a resume does not try it again and again.
constexpr const char* kFailedPrefix = "failed: ";

SceneSummary FailedScene(const DatasetGeneratorConfig& config, SceneSummary summary, const std::string& reason) {
  fs::create_directories(fs::path(config.out_dir) / "_done");
  WriteText(DoneMarker(config, summary.index), kFailedPrefix + reason + "\n");
  summary.failed = true;
  summary.failure = reason;
  return summary;
}


}  // namespace

DatasetGeneratorConfig::DatasetGeneratorConfig() {
  sensor.enabled = true;
  // A label is for the grasp drawn at its pixel: the candidates are executed where they are drawn.
  pixel_grasp.grasp_centre = "pixel";
}

bool SceneDone(const DatasetGeneratorConfig& config, int index) { return fs::exists(DoneMarker(config, index)); }

std::vector<std::pair<int, std::string>> FailedScenes(const DatasetGeneratorConfig& config) {
  std::vector<std::pair<int, std::string>> out;
  for (int i = 0; i < config.scenes; ++i) {
    const std::string text = ReadWholeFile(DoneMarker(config, i).string());
    if (text.rfind(kFailedPrefix, 0) == 0) {
      out.emplace_back(i, text.substr(std::string(kFailedPrefix).size(), text.find('\n') - std::string(kFailedPrefix).size()));
    }
  }
  return out;
}

namespace {

// The scene's world settled and rendered, its candidates drawn and planned.
PreparedScene Prepare(const DatasetGeneratorConfig& config, DatasetScene drawn, RendererCache* renderers) {
  PreparedScene p;
  p.scene = std::move(drawn);
  const DatasetScene& scene = p.scene;
  p.labeller = std::make_unique<GripperLabeller>(config.labeller, ResolveSceneObjects(scene, config.out_dir));
  World* world = p.labeller->settled_world();
  for (int i = 0; i < p.labeller->object_count(); ++i) p.object_ids.push_back(p.labeller->settled_object(i).body_ids.front());
  p.problem = p.labeller->problem();
  if (!p.problem && config.inject_nan_scenes.count(scene.index)) p.problem = InjectNan(world, p.object_ids.front());
  if (p.problem) return p;
  Renderer* renderer = renderers->For(scene.camera.intrinsics);
  renderer->set_lighting(WithLook(scene.lighting, scene.look));
  Appearance appearance;
  appearance.colors[world->table()] = scene.table_rgba;
  if (scene.look.textures) {
    appearance.materials[world->table()] = scene.look.table;
    for (int i = 0; i < p.labeller->object_count(); ++i) {
      for (const BodyId id : p.labeller->settled_object(i).body_ids) appearance.materials[id] = scene.materials.at(i);
    }
  }
  p.frame = renderer->Render(*world, scene.camera.X_WC, appearance);
  ApplyColourSensor(scene.look, ItemSeed(scene.sensor_seed, 0, 1), &p.frame.rgb);
  p.noisy = p.frame;
  ApplyDepthSensor(config.sensor, scene.sensor_seed, {}, &p.noisy, scene.camera.intrinsics.fx);
  const GripperPlanning planning{config.labeller.robot.gripper, config.labeller.sequence};
  p.candidates = DrawDenseCandidates(config.candidates, config.pixel_grasp, planning, scene.camera, p.frame,
                                     p.object_ids, scene.candidate_seed);
  return p;
}

// The opening [px] a width [m] has at the grasp centre's depth.
double WidthPx(const PreparedScene& p, const PixelGrasp& g, double width_m) {
  const RgbdFrame& f = p.frame;
  const double z = f.depth_at(std::clamp(static_cast<int>(std::lround(g.u)), 0, f.width - 1),
                              std::clamp(static_cast<int>(std::lround(g.v)), 0, f.height - 1));
  const double depth = z > 0 ? z : MedianValidDepth(FloatImage{f.width, f.height, f.depth});
  return width_m * p.scene.camera.intrinsics.fx / depth;
}

std::string AttemptLine(const PixelGrasp& g, int target, bool retest, const TrialResult* result,
                        const std::string& problem) {
  std::string detail = result ? result->grasp.detail : problem;
  std::replace(detail.begin(), detail.end(), ',', ';');
  const bool success = result && result->grasp.success;
  char line[640];
  std::snprintf(line, sizeof(line), "%.2f,%.2f,%.5f,%.2f,%.2f,%d,%d,%s,%s,%.4f,%s\n", g.u, g.v, g.angle_rad,
                g.opening_px, g.jaw_px, target, retest ? 1 : 0, success ? "success" : "failure",
                result ? ReasonName(result->grasp.reason).c_str() : "none", result ? result->grasp.lift_height_m : 0.0,
                detail.c_str());
  return line;
}

// Every candidate labelled (positives re-tested preshaped): the attempts CSV and the positives.
std::string LabelCandidates(const DatasetGeneratorConfig& config, const PreparedScene& p,
                            std::vector<GraspRectangle>* positives, SceneSummary* summary) {
  const GripperConfig& gripper = config.labeller.robot.gripper;
  GraspSequenceConfig retest = config.labeller.sequence;
  retest.preshape_to_width = true;
  retest.preshape_margin_m = 0.0;
  std::string attempts = "u,v,angle_rad,opening_px,jaw_px,target,retest,outcome,reason,lift_m,detail\n";
  int retests = 0;
  for (const DenseCandidate& c : p.candidates) {
    PixelGrasp g = c.grasp;
    g.jaw_px = WidthPx(p, g, gripper.pad_width_m);
    ++summary->attempts;
    if (!c.plan.command) {
      attempts += AttemptLine(g, c.target, false, nullptr, c.plan.problem);
      continue;
    }
    TrialResult result;
    try {
      result = p.labeller->Label(*c.plan.command, c.target);
    } catch (const std::exception& e) {  // a candidate that breaks the physics code fails alone
      attempts += AttemptLine(g, c.target, false, nullptr, std::string("labelling failed: ") + e.what());
      continue;
    }
    attempts += AttemptLine(g, c.target, false, &result, "");
    if (!result.grasp.success) continue;
    ++summary->successes;
    positives->push_back(GraspRectangle::FromPixelGrasp(g));
    if (config.retest_margin_m <= 0.0 || result.grasp.contact_opening_m <= 0.0 || retests >= config.max_retests) continue;
    ++retests;
    GraspCommand tight = *c.plan.command;
    tight.width_m = std::min(gripper.stroke_m, result.grasp.contact_opening_m + config.retest_margin_m);
    PixelGrasp tg = g;
    tg.opening_px = WidthPx(p, g, tight.width_m);
    TrialResult again;
    try {
      again = p.labeller->Label(tight, c.target, retest);
    } catch (const std::exception& e) {
      again.grasp.detail = std::string("labelling failed: ") + e.what();
    }
    attempts += AttemptLine(tg, c.target, true, &again, "");
    ++summary->attempts;
    if (again.grasp.success) {
      ++summary->successes;
      positives->push_back(GraspRectangle::FromPixelGrasp(tg));
    }
  }
  return attempts;
}

// The scene's files in Jacquard's layout, each written atomically, grasps.txt and the marker last.
void WriteScene(const DatasetGeneratorConfig& config, PreparedScene* p, const std::string& attempts,
                const std::vector<GraspRectangle>& positives) {
  const DatasetScene& scene = p->scene;
  RgbdFrame& frame = p->frame;
  const int w = frame.width, h = frame.height;
  const fs::path folder = fs::path(config.out_dir) / scene.folder;
  fs::create_directories(folder);
  fs::create_directories(fs::path(config.out_dir) / "_done");
  const std::string stem = std::to_string(scene.index) + "_" + scene.folder;
  cv::Mat rgb(h, w, CV_8UC3, frame.rgb.data()), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImage(folder / (stem + "_RGB.png"), bgr);
  WriteImage(folder / (stem + "_perfect_depth.tiff"), cv::Mat(h, w, CV_32FC1, frame.depth.data()).clone());
  cv::Mat stereo = cv::Mat(h, w, CV_32FC1, p->noisy.depth.data()).clone();
  stereo.setTo(-1.0f, stereo <= 0.0f);  // Jacquard's invalid value
  WriteImage(folder / (stem + "_stereo_depth.tiff"), stereo);
  cv::Mat mask(h, w, CV_8UC1);
  for (int i = 0; i < w * h; ++i) {
    const bool object = std::find(p->object_ids.begin(), p->object_ids.end(), BodyId{frame.mask[i]}) != p->object_ids.end();
    mask.data[i] = object ? 255 : 0;
  }
  WriteImage(folder / (stem + "_mask.png"), mask);
  WriteText(folder / (stem + "_camera.json"), CameraJson(scene.camera));
  WriteText(folder / (stem + "_scene.json"), SceneJson(scene));
  WriteText(folder / (stem + "_attempts.csv"), attempts);
  WriteAtomically((folder / (stem + "_grasps.txt")).string(), [&](const std::string& tmp) {
    WriteJacquardGrasps(tmp, positives);
    return true;
  });
  WriteText(DoneMarker(config, scene.index), stem + "\n");
}

}  // namespace

Renderer* RendererCache::For(const CameraIntrinsics& k) {
  auto& slot = renderers_[{k.width, k.height, k.fx, k.fy, k.cx, k.cy}];
  if (!slot) slot = std::make_unique<Renderer>(k);
  return slot.get();
}

PreparedScene PrepareScene(const DatasetGeneratorConfig& config, int index, RendererCache* renderers) {
  return Prepare(config, DrawDatasetScene(config.draw, config.seed, index, config.out_dir), renderers);
}

PreparedScene RebuildScene(const DatasetGeneratorConfig& config, const std::string& scene_json,
                           RendererCache* renderers) {
  return Prepare(config, ReadSceneJson(scene_json), renderers);
}

SceneSummary GenerateScene(const DatasetGeneratorConfig& config, int index, RendererCache* renderers) {
  SceneSummary summary;
  summary.index = index;
  if (SceneDone(config, index)) {
    summary.skipped = true;
    return summary;
  }
  PreparedScene scene = PrepareScene(config, index, renderers);
  summary.object = scene.scene.folder;
  if (scene.problem) return FailedScene(config, summary, *scene.problem);
  std::vector<GraspRectangle> positives;
  const std::string attempts = LabelCandidates(config, scene, &positives, &summary);
  WriteScene(config, &scene, attempts, positives);
  return summary;
}

DatasetSettings SettingsOf(const DatasetGeneratorConfig& config) {
  DatasetSettings s;
  s.seed = config.seed;
  s.candidates = config.candidates.planned;
  s.hull_fraction = config.candidates.hull_fraction;
  s.procedural_objects = config.draw.procedural_objects;
  s.include_experiment_objects = config.draw.include_experiment_objects;
  s.footprint_filter = config.pixel_grasp.footprint_filter;
  s.table_band_m = config.pixel_grasp.table_band_m;
  s.textures = config.draw.textures;
  s.look_version = config.draw.textures ? kLookVersion : 0;
  s.physics_version = kPhysicsVersion;
  return s;
}

void RecordOrCheckSettings(const DatasetGeneratorConfig& config) {
  const fs::path path = fs::path(config.out_dir) / "_dataset.yaml";
  const DatasetSettings wanted = SettingsOf(config);
  if (!fs::exists(path)) {
    const fs::path done = fs::path(config.out_dir) / "_done";
    if (fs::exists(done) && !fs::is_empty(done)) {
      throw std::runtime_error(config.out_dir + " has scenes but no _dataset.yaml, so the settings they were made with "
                               "are unknown: add the file as docs/dataset.md says");
    }
    fs::create_directories(config.out_dir);
    WriteText(path, EmitYaml(WriteFields(wanted)));
    return;
  }
  DatasetSettings recorded;
  std::vector<std::string> problems;
  ReadFields(LoadYamlFile(path.string(), "dataset settings"), &recorded, &problems);
  ThrowIfProblems(path.string(), "dataset settings", problems);
  const std::vector<std::string> differences = DiffFields(recorded, wanted);
  if (!differences.empty()) {
    std::string text = path.string() + ": the folder was made with other settings (recorded -> asked for):";
    for (const auto& d : differences) text += "\n  " + d;
    throw std::runtime_error(text + "\nrerun with the recorded settings, or use another --out");
  }
}

int GenerateDataset(const DatasetGeneratorConfig& config, int jobs) {
  if (config.scenes < 1) throw std::invalid_argument("--scenes must be >= 1");
  if (jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  MedianFootprints(config.pixel_grasp);  // a bad filter name fails here, not in every worker
  RecordOrCheckSettings(config);
  fs::create_directories(fs::path(config.out_dir) / "_done");
  auto done_count = [&] {
    int n = 0;
    for (int i = 0; i < config.scenes; ++i) n += SceneDone(config, i);
    return n;
  };
  const int already = done_count();
  auto work = [&](int worker) {
    RendererCache renderers;
    for (int i = worker; i < config.scenes; i += jobs) GenerateScene(config, i, &renderers);
  };
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine progress(config.scenes);
  auto poll = [&] {
    const int done = done_count();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (done - already) / std::max(1e-9, elapsed);
    progress.Update(done, "scenes " + std::to_string(done) + "/" + std::to_string(config.scenes) + "  " +
                              FormatFixed(rate, 2) + " scenes/s  left " +
                              (rate > 0 ? FormatDuration((config.scenes - done) / rate) : "?"));
  };
  const bool failed = !RunInWorkerProcesses(jobs, work, poll);
  progress.Finish();
  if (failed) throw std::runtime_error("a dataset worker failed (see above); rerun to resume");
  for (const auto& [index, reason] : FailedScenes(config)) {
    std::fprintf(stderr, "scene %d failed (recorded, not retried): %s\n", index, reason.c_str());
  }
  return done_count();
}

}  // namespace nasgrasp
