#include "runner/dataset_generator.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "model/antipodal_detector.h"
#include "model/grasp_dataset.h"
#include "sim/render_output.h"
#include "common/atomic_file.h"
#include "common/worker_processes.h"
#include "objects/catalogue.h"
#include "common/seeding.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

struct SceneObject {
  ObjectSpec spec;
  std::string folder;  ///< the object name datasets group by
};

SceneObject DrawObject(const DatasetGeneratorConfig& config, int index, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Catalogue& catalogue = Catalogue::Default();
  std::vector<const CatalogueEntry*> rigid;
  for (const auto& e : catalogue.entries()) {
    if (!e.soft && !e.transparent && (e.category == "target" || e.category == "distractor")) rigid.push_back(&e);
  }
  SceneObject out;
  if (unit(*rng) < config.catalogue_fraction && !rigid.empty()) {
    const CatalogueEntry& e = *rigid[static_cast<std::size_t>(unit(*rng) * rigid.size()) % rigid.size()];
    const double scale = 1.0 + config.scale_jitter * (2.0 * unit(*rng) - 1.0);
    try {
      out.spec = ResolveObject(e.name, e.scale * scale, 0.0, catalogue);
    } catch (const std::exception&) {
      out.spec = ResolveObject(e.name, 0.0, 0.0, catalogue);  // too large once scaled
    }
    out.folder = e.name;
    return out;
  }
  static const char* kShapes[] = {"box", "cylinder", "sphere"};
  const std::string shape = kShapes[static_cast<int>(unit(*rng) * 3) % 3];
  PrimitiveObjectSpec p = DefaultPrimitive(shape);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(*rng); };
  if (shape == "box") p.size_m = {between(0.02, 0.07), between(0.02, 0.12), between(0.02, 0.08)};
  if (shape == "cylinder") {
    const double d = between(0.03, 0.07);
    p.size_m = {d, d, between(0.03, 0.12)};
  }
  if (shape == "sphere") p.size_m = Eigen::Vector3d::Constant(between(0.035, 0.07));
  p.mass_kg = between(0.05, 0.3);
  const float grey = static_cast<float>(between(0.2, 0.9));
  p.rgba = Eigen::Vector4f(grey * static_cast<float>(between(0.6, 1.0)), grey * static_cast<float>(between(0.6, 1.0)),
                           grey * static_cast<float>(between(0.6, 1.0)), 1.0f);
  out.spec.name = shape;
  out.spec.category = "primitive";
  out.spec.primitive = p;
  char folder[32];
  std::snprintf(folder, sizeof(folder), "%s%05d", shape.c_str(), index);
  out.folder = folder;
  return out;
}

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

DatasetGeneratorConfig::DatasetGeneratorConfig() { sensor.enabled = true; }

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

// Everything drawn for a scene before any physics: object, placement, camera and lighting.
struct SceneDraw {
  SceneObject object;
  ObjectPlacement placement;
  CameraConfig camera;
  Lighting lighting;
};

SceneDraw DrawScene(const DatasetGeneratorConfig& config, int index, const CameraIntrinsics& intrinsics,
                    std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto symmetric = [&](double half) { return half * (2.0 * unit(*rng) - 1.0); };
  SceneDraw d;
  d.object = DrawObject(config, index, rng);
  d.placement.x = 0.5 + symmetric(config.place_radius_m);
  d.placement.y = symmetric(config.place_radius_m);
  d.placement.yaw = symmetric(M_PI);
  d.camera.intrinsics = intrinsics;
  const Eigen::Vector3d p_WC = CameraConfig::DefaultCameraPose().translation() +
                               Eigen::Vector3d(symmetric(config.camera_jitter_m), symmetric(config.camera_jitter_m),
                                               symmetric(config.camera_jitter_m));
  const Eigen::Vector3d p_WTarget(0.5 + symmetric(config.camera_target_jitter_m),
                                  symmetric(config.camera_target_jitter_m), 0.0);
  d.camera.X_WC = CameraConfig::LookAt(p_WC, p_WTarget, Eigen::Vector3d::UnitX());
  d.lighting.ambient *= 1.0 + symmetric(config.lighting_jitter);
  d.lighting.head *= 1.0 + symmetric(config.lighting_jitter);
  d.lighting.key *= 1.0 + symmetric(config.lighting_jitter);
  d.lighting.key_direction_C += Eigen::Vector3d(symmetric(0.3), symmetric(0.3), 0.0);
  return d;
}

// Candidates: antipodal ones on the noise-free depth, then random ones on the object.
std::vector<PixelGrasp> DrawCandidates(const DatasetGeneratorConfig& config, const RgbdFrame& frame,
                                       const CameraConfig& camera, BodyId object_id, std::uint64_t seed) {
  const int w = frame.width, h = frame.height;
  const FloatImage depth{w, h, frame.depth};
  const double stroke_m = config.labeller.robot.gripper.stroke_m;
  const double median = MedianValidDepth(depth);
  const double stroke_px = median > 0 ? stroke_m * camera.intrinsics.fx / median : AntipodalConfig{}.max_opening_px;
  AntipodalConfig antipodal;
  antipodal.top_k = static_cast<int>(std::lround(config.candidates * config.antipodal_fraction));
  antipodal.min_distance_px = 6;
  std::vector<PixelGrasp> candidates = DetectAntipodalGraspsForStroke(depth, camera.intrinsics.fx, stroke_m, antipodal);
  std::vector<int> object_pixels;
  for (int i = 0; i < w * h; ++i) {
    if (frame.mask[i] == object_id.value) object_pixels.push_back(i);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> cu(0.0, 1.0);
  while (static_cast<int>(candidates.size()) < config.candidates && !object_pixels.empty()) {
    const int pixel = object_pixels[static_cast<std::size_t>(cu(rng) * object_pixels.size()) % object_pixels.size()];
    PixelGrasp g;
    g.u = pixel % w;
    g.v = pixel / w;
    g.angle_rad = M_PI * (cu(rng) - 0.5);
    g.opening_px = 0.9 * stroke_px;
    candidates.push_back(g);
  }
  return candidates;
}

// Each planned candidate labelled by the floating gripper: the attempts CSV and the positive
// rectangles.
std::string LabelCandidates(const DatasetGeneratorConfig& config, const PreparedScene& scene,
                            std::vector<GraspRectangle>* positives, SceneSummary* summary) {
  const RgbdFrame& frame = scene.frame;
  const int w = frame.width, h = frame.height;
  const double median = MedianValidDepth(FloatImage{w, h, frame.depth});
  std::string attempts = "u,v,angle_rad,opening_px,jaw_px,outcome,reason,lift_m,detail\n";
  for (std::size_t i = 0; i < scene.candidates.size(); ++i) {
    PixelGrasp g = scene.candidates[i];
    const PixelGraspPlan& plan = scene.plans[i];
    const double z = frame.depth_at(std::clamp(static_cast<int>(std::lround(g.u)), 0, w - 1),
                                    std::clamp(static_cast<int>(std::lround(g.v)), 0, h - 1));
    g.jaw_px = config.labeller.robot.gripper.pad_width_m * scene.camera.intrinsics.fx / (z > 0 ? z : median);
    std::string outcome = "failure", reason = "none", detail;
    double lift = 0.0;
    if (plan.command) {
      const TrialResult result = scene.labeller->Label(*plan.command);
      outcome = result.grasp.success ? "success" : "failure";
      reason = ReasonName(result.grasp.reason);
      detail = result.grasp.detail;
      lift = result.grasp.lift_height_m;
      if (result.grasp.success) positives->push_back(GraspRectangle::FromPixelGrasp(g));
    } else {
      detail = plan.problem;  // no depth at the centre, or the finger check
    }
    ++summary->attempts;
    summary->successes += outcome == "success";
    std::replace(detail.begin(), detail.end(), ',', ';');
    char line[512];
    std::snprintf(line, sizeof(line), "%.2f,%.2f,%.5f,%.2f,%.2f,%s,%s,%.4f,%s\n", g.u, g.v, g.angle_rad,
                  g.opening_px, g.jaw_px, outcome.c_str(), reason.c_str(), lift, detail.c_str());
    attempts += line;
  }
  return attempts;
}

// The scene's files in Jacquard's layout, each written atomically, grasps.txt and the marker last.
void WriteScene(const DatasetGeneratorConfig& config, int index, PreparedScene* scene, const std::string& attempts,
                const std::vector<GraspRectangle>& positives) {
  RgbdFrame& frame = scene->frame;
  RgbdFrame& noisy = scene->noisy;
  const BodyId object_id = scene->object_id;
  const int w = frame.width, h = frame.height;
  const fs::path folder = fs::path(config.out_dir) / scene->object;
  fs::create_directories(folder);
  fs::create_directories(fs::path(config.out_dir) / "_done");
  const std::string stem = std::to_string(index) + "_" + scene->object;
  cv::Mat rgb(h, w, CV_8UC3, frame.rgb.data()), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImage(folder / (stem + "_RGB.png"), bgr);
  WriteImage(folder / (stem + "_perfect_depth.tiff"), cv::Mat(h, w, CV_32FC1, frame.depth.data()).clone());
  cv::Mat stereo = cv::Mat(h, w, CV_32FC1, noisy.depth.data()).clone();
  stereo.setTo(-1.0f, stereo <= 0.0f);  // Jacquard's invalid value
  WriteImage(folder / (stem + "_stereo_depth.tiff"), stereo);
  cv::Mat mask(h, w, CV_8UC1);
  for (int i = 0; i < w * h; ++i) mask.data[i] = frame.mask[i] == object_id.value ? 255 : 0;
  WriteImage(folder / (stem + "_mask.png"), mask);
  nlohmann::json camera_json = nlohmann::json::parse(CameraJson(scene->camera));
  camera_json["object"] = scene->spec.name;
  camera_json["placement"] = {scene->placement.x, scene->placement.y, scene->placement.yaw};
  WriteText(folder / (stem + "_camera.json"), camera_json.dump(2) + "\n");
  WriteText(folder / (stem + "_attempts.csv"), attempts);
  WriteAtomically((folder / (stem + "_grasps.txt")).string(), [&](const std::string& tmp) {
    WriteJacquardGrasps(tmp, positives);
    return true;
  });
  WriteText(DoneMarker(config, index), stem + "\n");
}

}  // namespace

PreparedScene PrepareScene(const DatasetGeneratorConfig& config, int index, Renderer* renderer) {
  std::mt19937_64 rng(ItemSeed(config.seed, static_cast<std::uint64_t>(index)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const SceneDraw d = DrawScene(config, index, renderer->intrinsics(), &rng);
  PreparedScene scene;
  scene.object = d.object.folder;
  scene.spec = d.object.spec;
  scene.placement = d.placement;
  scene.camera = d.camera;
  renderer->set_lighting(d.lighting);
  const std::uint64_t sensor_seed = ItemSeed(config.seed, static_cast<std::uint64_t>(index), 1);
  const std::uint64_t candidate_seed = ItemSeed(config.seed, static_cast<std::uint64_t>(index), 2);

  scene.labeller = std::make_unique<GripperLabeller>(config.labeller, d.object.spec, d.placement);
  World* world = scene.labeller->settled_world();
  scene.object_id = scene.labeller->settled_object().body_ids.front();
  scene.problem = scene.labeller->problem();
  if (!scene.problem && config.inject_nan_scenes.count(index)) scene.problem = InjectNan(world, scene.object_id);
  if (scene.problem) return scene;
  // The table's colour varies from dark to white (real benchmark tables are often white).
  const float shade = static_cast<float>(0.25 + 0.7 * unit(rng));
  const Eigen::Vector4f tint(static_cast<float>(0.85 + 0.15 * unit(rng)), static_cast<float>(0.8 + 0.2 * unit(rng)),
                             static_cast<float>(0.7 + 0.3 * unit(rng)), 1.0f);
  Appearance appearance;
  appearance.colors[world->table()] = Eigen::Vector4f(shade * tint[0], shade * tint[1], shade * tint[2], 1.0f);
  scene.frame = renderer->Render(*world, d.camera.X_WC, appearance);
  scene.noisy = scene.frame;
  ApplyDepthSensor(config.sensor, sensor_seed, {}, &scene.noisy, d.camera.intrinsics.fx);
  scene.candidates = DrawCandidates(config, scene.frame, d.camera, scene.object_id, candidate_seed);
  const GripperPlanning planning{config.labeller.robot.gripper, config.labeller.sequence};
  for (const PixelGrasp& g : scene.candidates) {
    scene.plans.push_back(PlanPixelGrasp(d.camera, scene.frame, g, config.pixel_grasp, planning));
  }
  return scene;
}

SceneSummary GenerateScene(const DatasetGeneratorConfig& config, int index, Renderer* renderer) {
  SceneSummary summary;
  summary.index = index;
  if (SceneDone(config, index)) {
    summary.skipped = true;
    return summary;
  }
  PreparedScene scene = PrepareScene(config, index, renderer);
  summary.object = scene.object;
  if (scene.problem) return FailedScene(config, summary, *scene.problem);
  std::vector<GraspRectangle> positives;
  const std::string attempts = LabelCandidates(config, scene, &positives, &summary);
  WriteScene(config, index, &scene, attempts, positives);
  return summary;
}

int GenerateDataset(const DatasetGeneratorConfig& config, int jobs) {
  if (config.scenes < 1) throw std::invalid_argument("--scenes must be >= 1");
  if (jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  fs::create_directories(fs::path(config.out_dir) / "_done");
  auto done_count = [&] {
    int n = 0;
    for (int i = 0; i < config.scenes; ++i) n += SceneDone(config, i);
    return n;
  };
  const int already = done_count();
  auto work = [&](int worker) {
    Renderer renderer(CameraIntrinsics{});
    for (int i = worker; i < config.scenes; i += jobs) GenerateScene(config, i, &renderer);
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto poll = [&] {
    const int done = done_count();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (done - already) / std::max(1e-9, elapsed);
    std::fprintf(stderr, "\rscenes %d/%d  %.2f scenes/s  left %s   ", done, config.scenes, rate,
                 rate > 0 ? FormatDuration((config.scenes - done) / rate).c_str() : "?");
  };
  const bool failed = !RunInWorkerProcesses(jobs, work, poll);
  std::fprintf(stderr, "\n");
  if (failed) throw std::runtime_error("a dataset worker failed (see above); rerun to resume");
  for (const auto& [index, reason] : FailedScenes(config)) {
    std::fprintf(stderr, "scene %d failed (recorded, not retried): %s\n", index, reason.c_str());
  }
  return done_count();
}

}  // namespace nasgrasp
