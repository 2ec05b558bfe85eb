#include "experiments/experiment_file.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "objects/catalogue.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

std::uint64_t Mix(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index * 0xBF58476D1CE4E5B9ULL + 0x5DEECE66DULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  void Fail(const std::string& field, const std::string& what) { problems_.push_back(field + ": " + what); }

  // Reports keys of `node` (a map) that are not in `valid`.
  void CheckKeys(const YAML::Node& node, const std::string& where, const std::set<std::string>& valid) {
    if (!node) return;
    if (!node.IsMap()) {
      Fail(where, "expected a map");
      return;
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!valid.count(key)) {
        std::string list;
        for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
        Fail(where.empty() ? key : where + "." + key, "unknown field (valid: " + list + ")");
      }
    }
  }

  template <typename T>
  T Get(const YAML::Node& node, const std::string& key, const std::string& where, T fallback) {
    if (!node || !node[key]) return fallback;
    try {
      return node[key].as<T>();
    } catch (const YAML::Exception&) {
      Fail(where + key, "bad value '" + YAML::Dump(node[key]) + "'");
      return fallback;
    }
  }

  double Positive(const YAML::Node& node, const std::string& key, const std::string& where, double fallback) {
    const double v = Get<double>(node, key, where, fallback);
    if (!(v > 0)) Fail(where + key, "must be positive");
    return v;
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& key, const std::string& where,
                              std::vector<double> fallback, std::size_t count) {
    const auto v = Get<std::vector<double>>(node, key, where, fallback);
    if (v.size() != count) {
      Fail(where + key, "expected " + std::to_string(count) + " numbers");
      return fallback;
    }
    return v;
  }

  void Throw() const {
    if (problems_.empty()) return;
    std::string message = path_ + ": invalid experiment file:";
    for (const auto& p : problems_) message += "\n  " + p;
    throw std::runtime_error(message);
  }

 private:
  std::string path_;
  std::vector<std::string> problems_;
};

}  // namespace

int Experiment::TrialCount() const {
  int n = 0;
  for (const auto& o : objects) n += static_cast<int>(o.poses.size());
  return n * static_cast<int>(detectors.size());
}

Experiment LoadExperiment(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the experiment file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a map at the top level");
  Reader r(path);
  Experiment ex;
  ex.path = path;
  const fs::path dir = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
  };
  r.CheckKeys(root, "", {"name", "seed", "detector", "detectors", "camera", "trial", "objects", "outputs", "crop_size"});
  ex.name = r.Get<std::string>(root, "name", "", fs::path(path).stem().string());
  ex.seed = r.Get<std::uint64_t>(root, "seed", "", 0);
  ex.crop_size = r.Get<int>(root, "crop_size", "", 224);
  if (ex.crop_size < 32) r.Fail("crop_size", "must be >= 32 px");

  // Detectors: `detector:` (one) or `detectors:` (a list).
  std::vector<YAML::Node> detector_nodes;
  if (root["detector"] && root["detectors"]) r.Fail("detector", "give `detector` or `detectors`, not both");
  if (root["detector"]) detector_nodes.push_back(root["detector"]);
  if (root["detectors"]) {
    if (!root["detectors"].IsSequence()) r.Fail("detectors", "expected a list");
    else for (const auto& d : root["detectors"]) detector_nodes.push_back(d);
  }
  if (detector_nodes.empty()) r.Fail("detectors", "missing (a model file or a baseline: antipodal, hint)");
  std::set<std::string> detector_names;
  for (std::size_t i = 0; i < detector_nodes.size(); ++i) {
    const std::string where = "detectors[" + std::to_string(i) + "].";
    const YAML::Node& d = detector_nodes[i];
    r.CheckKeys(d, where.substr(0, where.size() - 1), {"name", "model", "baseline"});
    DetectorSpec spec;
    spec.model = r.Get<std::string>(d, "model", where, "");
    spec.baseline = r.Get<std::string>(d, "baseline", where, "");
    if (spec.model.empty() == spec.baseline.empty()) {
      r.Fail(where + "model", "give exactly one of `model` (a model file) or `baseline` (antipodal, hint)");
    }
    if (!spec.baseline.empty() && spec.baseline != "antipodal" && spec.baseline != "hint") {
      r.Fail(where + "baseline", "unknown baseline '" + spec.baseline + "' (valid: antipodal, hint)");
    }
    if (!spec.model.empty()) {
      spec.model = resolve(spec.model);
      if (!fs::exists(spec.model)) r.Fail(where + "model", "no such model file: " + spec.model);
    }
    spec.name = r.Get<std::string>(d, "name", where,
                                   spec.model.empty() ? spec.baseline : fs::path(spec.model).stem().string());
    if (!detector_names.insert(spec.name).second) r.Fail(where + "name", "duplicate detector name '" + spec.name + "'");
    ex.detectors.push_back(spec);
  }

  // Camera.
  const YAML::Node cam = root["camera"];
  r.CheckKeys(cam, "camera", {"position", "target", "intrinsics", "noise"});
  const Eigen::Vector3d default_p = CameraConfig::DefaultCameraPose().translation();
  const auto p = r.Numbers(cam, "position", "camera.", {default_p.x(), default_p.y(), default_p.z()}, 3);
  const auto t = r.Numbers(cam, "target", "camera.", {default_p.x(), default_p.y(), 0.0}, 3);
  const Eigen::Vector3d p_WC(p[0], p[1], p[2]), p_WTarget(t[0], t[1], t[2]);
  const bool overhead = (p_WTarget - p_WC).norm() > 0 && std::abs((p_WTarget - p_WC).normalized().z()) > 0.95;
  if ((p_WTarget - p_WC).norm() < 0.05) r.Fail("camera.target", "must be at least 5 cm from camera.position");
  else ex.camera.X_WC = CameraConfig::LookAt(p_WC, p_WTarget, overhead ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ());
  if (const YAML::Node k = cam["intrinsics"]) {
    r.CheckKeys(k, "camera.intrinsics", {"width", "height", "fx", "fy", "cx", "cy", "near", "far"});
    auto& in = ex.camera.intrinsics;
    in.width = r.Get<int>(k, "width", "camera.intrinsics.", in.width);
    in.height = r.Get<int>(k, "height", "camera.intrinsics.", in.height);
    in.fx = r.Positive(k, "fx", "camera.intrinsics.", in.fx);
    in.fy = r.Positive(k, "fy", "camera.intrinsics.", in.fy);
    in.cx = r.Get<double>(k, "cx", "camera.intrinsics.", (in.width - 1) / 2.0);
    in.cy = r.Get<double>(k, "cy", "camera.intrinsics.", (in.height - 1) / 2.0);
    in.near_m = r.Positive(k, "near", "camera.intrinsics.", in.near_m);
    in.far_m = r.Positive(k, "far", "camera.intrinsics.", in.far_m);
  }
  try {
    ex.camera.Validate();
  } catch (const std::exception& e) {
    r.Fail("camera", e.what());
  }
  if (const YAML::Node n = cam["noise"]) {
    r.CheckKeys(n, "camera.noise", {"enabled", "sigma_base_m", "sigma_per_m2", "edge_jump_m", "edge_hole_probability",
                                    "invalid_fraction", "transparent"});
    auto& s = ex.sensor;
    s.enabled = r.Get<bool>(n, "enabled", "camera.noise.", true);
    s.sigma_base_m = r.Get<double>(n, "sigma_base_m", "camera.noise.", s.sigma_base_m);
    s.sigma_per_m2 = r.Get<double>(n, "sigma_per_m2", "camera.noise.", s.sigma_per_m2);
    s.edge_jump_m = r.Get<double>(n, "edge_jump_m", "camera.noise.", s.edge_jump_m);
    s.edge_hole_probability = r.Get<double>(n, "edge_hole_probability", "camera.noise.", s.edge_hole_probability);
    s.invalid_fraction = r.Get<double>(n, "invalid_fraction", "camera.noise.", s.invalid_fraction);
    const std::string tr = r.Get<std::string>(n, "transparent", "camera.noise.", "holes");
    if (tr == "holes") s.transparent = DepthSensorConfig::Transparent::kHoles;
    else if (tr == "behind") s.transparent = DepthSensorConfig::Transparent::kBehind;
    else r.Fail("camera.noise.transparent", "must be holes or behind (got '" + tr + "')");
  }

  // Trial settings.
  const YAML::Node trial = root["trial"];
  r.CheckKeys(trial, "trial", {"force_limit_n", "lift_height_m", "hold_time_s", "shake_amplitude_m",
                               "shake_frequency_hz", "approach_height_m", "settle_time_s", "descend_m"});
  auto& tc = ex.trial;
  tc.robot.gripper.force_limit_n = r.Positive(trial, "force_limit_n", "trial.", tc.robot.gripper.force_limit_n);
  if (tc.robot.gripper.force_limit_n > 250) r.Fail("trial.force_limit_n", "must be in (0, 250] N");
  tc.sequence.lift_height_m = r.Positive(trial, "lift_height_m", "trial.", tc.sequence.lift_height_m);
  tc.sequence.hold_time_s = r.Get<double>(trial, "hold_time_s", "trial.", tc.sequence.hold_time_s);
  if (tc.sequence.hold_time_s < 0) r.Fail("trial.hold_time_s", "must be >= 0 s");
  tc.sequence.shake_amplitude_m = r.Get<double>(trial, "shake_amplitude_m", "trial.", 0.0);
  tc.sequence.shake_frequency_hz = r.Positive(trial, "shake_frequency_hz", "trial.", tc.sequence.shake_frequency_hz);
  tc.sequence.approach_height_m = r.Positive(trial, "approach_height_m", "trial.", tc.sequence.approach_height_m);
  tc.settle_time_s = r.Get<double>(trial, "settle_time_s", "trial.", tc.settle_time_s);

  // Objects and poses.
  const YAML::Node objects = root["objects"];
  if (!objects || !objects.IsSequence() || objects.size() == 0) r.Fail("objects", "missing (a list of objects with poses)");
  else {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const YAML::Node o = objects[i];
      const std::string where = "objects[" + std::to_string(i) + "].";
      r.CheckKeys(o, where.substr(0, where.size() - 1), {"name", "scale", "mass_kg", "poses", "count", "x", "y", "yaw"});
      ExperimentObject obj;
      obj.name = r.Get<std::string>(o, "name", where, "");
      obj.scale = r.Get<double>(o, "scale", where, 0.0);
      obj.mass_kg = r.Get<double>(o, "mass_kg", where, 0.0);
      if (obj.name.empty()) {
        r.Fail(where + "name", "missing");
      } else {
        const std::string resolved = obj.name.find('/') != std::string::npos ? resolve(obj.name) : obj.name;
        try {
          ResolveObject(resolved, obj.scale, obj.mass_kg);
          obj.name = resolved;
        } catch (const std::exception& e) {
          r.Fail(where + "name", e.what());
        }
      }
      const YAML::Node poses = o["poses"];
      if (poses && poses.IsSequence()) {
        for (std::size_t k = 0; k < poses.size(); ++k) {
          try {
            const auto v = poses[k].as<std::vector<double>>();
            if (v.size() != 3) throw YAML::Exception(YAML::Mark(), "size");
            obj.poses.push_back({v[0], v[1], v[2]});
          } catch (const YAML::Exception&) {
            r.Fail(where + "poses[" + std::to_string(k) + "]", "expected [x, y, yaw] in m, m, rad");
          }
        }
      } else {
        const std::string kind = r.Get<std::string>(o, "poses", where, "random");
        if (kind != "random") r.Fail(where + "poses", "expected a list of [x, y, yaw] or `random`");
        const int count = r.Get<int>(o, "count", where, 10);
        if (count < 1) r.Fail(where + "count", "must be >= 1");
        const auto xr = r.Numbers(o, "x", where, {0.45, 0.55}, 2);
        const auto yr = r.Numbers(o, "y", where, {-0.05, 0.05}, 2);
        const auto wr = r.Numbers(o, "yaw", where, {-M_PI, M_PI}, 2);
        std::mt19937_64 rng(Mix(ex.seed, i));
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int k = 0; k < count; ++k) {
          const double x = xr[0] + (xr[1] - xr[0]) * unit(rng);
          const double y = yr[0] + (yr[1] - yr[0]) * unit(rng);
          const double yaw = wr[0] + (wr[1] - wr[0]) * unit(rng);
          obj.poses.push_back({x, y, yaw});
        }
      }
      for (std::size_t k = 0; k < obj.poses.size(); ++k) {
        const auto& q = obj.poses[k];
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.yaw) || std::hypot(q.x, q.y) > 0.95 ||
            std::hypot(q.x, q.y) < 0.2 || q.x < -0.3 || q.x > 1.1 || std::abs(q.y) > 0.6) {
          r.Fail(where + "poses[" + std::to_string(k) + "]",
                 "impossible pose (x, y) = (" + std::to_string(q.x) + ", " + std::to_string(q.y) +
                     "): must be on the table and 0.2 to 0.95 m from the robot base");
        }
      }
      ex.objects.push_back(obj);
    }
  }

  const YAML::Node out = root["outputs"];
  r.CheckKeys(out, "outputs", {"strips", "max_strips"});
  ex.outputs.strips = r.Get<std::string>(out, "strips", "outputs.", ex.outputs.strips);
  if (ex.outputs.strips != "all" && ex.outputs.strips != "failures" && ex.outputs.strips != "none") {
    r.Fail("outputs.strips", "must be all, failures or none (got '" + ex.outputs.strips + "')");
  }
  ex.outputs.max_strips = r.Get<int>(out, "max_strips", "outputs.", ex.outputs.max_strips);
  r.Throw();
  return ex;
}

std::string ResolvedYaml(const Experiment& ex) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << ex.name;
  y << YAML::Key << "seed" << YAML::Value << ex.seed;
  y << YAML::Key << "crop_size" << YAML::Value << ex.crop_size;
  y << YAML::Key << "detectors" << YAML::Value << YAML::BeginSeq;
  for (const auto& d : ex.detectors) {
    y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << d.name;
    if (!d.model.empty()) y << YAML::Key << "model" << YAML::Value << d.model;
    if (!d.baseline.empty()) y << YAML::Key << "baseline" << YAML::Value << d.baseline;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  const Eigen::Vector3d p = ex.camera.X_WC.translation();
  const Eigen::Vector3d ahead = p + 0.7 * ex.camera.X_WC.linear().col(2);
  const auto& k = ex.camera.intrinsics;
  y << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "position" << YAML::Value << YAML::Flow << std::vector<double>{p.x(), p.y(), p.z()};
  y << YAML::Key << "look_direction_point" << YAML::Value << YAML::Flow
    << std::vector<double>{ahead.x(), ahead.y(), ahead.z()};
  y << YAML::Key << "intrinsics" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "width" << YAML::Value
    << k.width << YAML::Key << "height" << YAML::Value << k.height << YAML::Key << "fx" << YAML::Value << k.fx
    << YAML::Key << "fy" << YAML::Value << k.fy << YAML::Key << "cx" << YAML::Value << k.cx << YAML::Key << "cy"
    << YAML::Value << k.cy << YAML::EndMap;
  y << YAML::Key << "noise" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value
    << ex.sensor.enabled << YAML::Key << "sigma_base_m" << YAML::Value << ex.sensor.sigma_base_m << YAML::Key
    << "sigma_per_m2" << YAML::Value << ex.sensor.sigma_per_m2 << YAML::Key << "invalid_fraction" << YAML::Value
    << ex.sensor.invalid_fraction << YAML::EndMap;
  y << YAML::EndMap;
  const auto& t = ex.trial;
  y << YAML::Key << "trial" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "force_limit_n" << YAML::Value << t.robot.gripper.force_limit_n;
  y << YAML::Key << "lift_height_m" << YAML::Value << t.sequence.lift_height_m;
  y << YAML::Key << "hold_time_s" << YAML::Value << t.sequence.hold_time_s;
  y << YAML::Key << "shake_amplitude_m" << YAML::Value << t.sequence.shake_amplitude_m;
  y << YAML::Key << "shake_frequency_hz" << YAML::Value << t.sequence.shake_frequency_hz;
  y << YAML::Key << "approach_height_m" << YAML::Value << t.sequence.approach_height_m;
  y << YAML::Key << "settle_time_s" << YAML::Value << t.settle_time_s;
  y << YAML::EndMap;
  y << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : ex.objects) {
    y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name;
    if (o.scale > 0) y << YAML::Key << "scale" << YAML::Value << o.scale;
    if (o.mass_kg > 0) y << YAML::Key << "mass_kg" << YAML::Value << o.mass_kg;
    y << YAML::Key << "poses" << YAML::Value << YAML::BeginSeq;
    for (const auto& q : o.poses) y << YAML::Flow << std::vector<double>{q.x, q.y, q.yaw};
    y << YAML::EndSeq << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "outputs" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "strips" << YAML::Value
    << ex.outputs.strips << YAML::Key << "max_strips" << YAML::Value << ex.outputs.max_strips << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace nasgrasp
