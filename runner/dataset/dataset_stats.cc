#include "runner/dataset/dataset_stats.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.h"
#include "model/grasp_dataset.h"
#include "model/grasp_drawing.h"
#include "runner/dataset/dataset_scene.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// The family of a procedural object's name ("box_17" -> "box"), "catalogue" otherwise.
std::string FamilyOf(const std::string& source) {
  if (source.rfind("catalogue:", 0) == 0) return "catalogue";
  const std::string name = source.substr(source.find(':') + 1);
  return name.substr(0, name.rfind('_'));
}

void CountAttempts(const std::string& path, DatasetStats* stats) {
  for (const AttemptRow& row : ReadAttempts(path)) {
    ++stats->attempts;
    stats->successes += row.outcome == "success";
    stats->executed += row.executed();
  }
}

std::vector<fs::path> SceneFiles(const std::string& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool scene = name.size() > 11 && name.compare(name.size() - 11, 11, "_scene.json") == 0;
    if (scene && name[0] != '.') files.push_back(entry.path());  // not a killed writer's temporary
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string StemOf(const fs::path& scene_json) {
  const std::string s = scene_json.string();
  return s.substr(0, s.size() - 11);
}

}  // namespace

DatasetStats ComputeDatasetStats(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": no such folder");
  DatasetStats stats;
  std::set<std::string> objects;
  std::vector<int>& per_image = stats.positives_per_image;
  for (const fs::path& file : SceneFiles(dir)) {
    const std::string stem = StemOf(file);
    if (!fs::exists(stem + "_grasps.txt")) continue;  // not finished
    const DatasetScene scene = ReadSceneJson(file.string());
    ++stats.scenes;
    stats.piles += scene.objects.size() > 1;
    ++stats.presets[scene.preset];
    for (const auto& o : scene.objects) {
      if (!objects.insert(o.source).second) continue;
      ++stats.families[FamilyOf(o.source)];
      if (o.source.rfind("catalogue:", 0) == 0 && IsExperimentObject(o.source.substr(10))) ++stats.experiment_objects;
    }
    CountAttempts(stem + "_attempts.csv", &stats);
    const int n = static_cast<int>(ReadJacquardGrasps(stem + "_grasps.txt").size());
    per_image.push_back(n);
    stats.scene_stems.push_back(stem);
    stats.positives += n;
  }
  if (fs::exists(fs::path(dir) / "_done")) {
    for (const auto& entry : fs::directory_iterator(fs::path(dir) / "_done")) {
      stats.failed_scenes += ReadWholeFile(entry.path().string()).rfind("failed: ", 0) == 0;
    }
  }
  if (stats.scenes == 0 && !fs::exists(fs::path(dir) / "_dataset.yaml")) {
    throw std::runtime_error(dir + ": not a dataset (no scenes and no _dataset.yaml; `nasgrasp dataset generate --out " +
                             dir + "` makes one)");
  }
  stats.objects = static_cast<int>(objects.size());
  if (!per_image.empty()) {
    stats.positives_mean = double(stats.positives) / per_image.size();
    std::vector<int> sorted = per_image;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size() / 2;
    stats.positives_median = sorted.size() % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
  }
  return stats;
}

std::string DatasetStatsJson(const DatasetStats& s) {
  const nlohmann::json j{{"scenes", s.scenes},
                         {"failed_scenes", s.failed_scenes},
                         {"piles", s.piles},
                         {"objects", s.objects},
                         {"experiment_objects", s.experiment_objects},
                         {"families", s.families},
                         {"presets", s.presets},
                         {"attempts", s.attempts},
                         {"executed", s.executed},
                         {"successes", s.successes},
                         {"positives", s.positives},
                         {"positives_per_image", {{"mean", s.positives_mean}, {"median", s.positives_median}}}};
  return j.dump(2) + "\n";
}

cv::Rect ContactSheetCrop(const std::vector<GraspRectangle>& grasps, const cv::Size& image) {
  if (grasps.empty()) return {0, 0, image.width, image.height};
  double u0 = image.width, v0 = image.height, u1 = 0.0, v1 = 0.0;
  for (const auto& g : grasps) {
    for (const Point2& c : g.Corners()) {
      u0 = std::min(u0, c.u), v0 = std::min(v0, c.v), u1 = std::max(u1, c.u), v1 = std::max(v1, c.v);
    }
  }
  const double margin = 24.0;
  const double w = std::max({u1 - u0 + 2 * margin, (v1 - v0 + 2 * margin) * kTileW / kTileH, image.width / 4.0});
  if (w >= image.width) return {0, 0, image.width, image.height};
  const int cw = static_cast<int>(w), ch = cw * kTileH / kTileW;
  const int x = std::clamp(static_cast<int>(0.5 * (u0 + u1) - cw / 2), 0, image.width - cw);
  const int y = std::clamp(static_cast<int>(0.5 * (v0 + v1) - ch / 2), 0, std::max(0, image.height - ch));
  return {x, y, cw, std::min(ch, image.height)};
}

namespace {

constexpr int kTileGrasps = 8;  // rectangles drawn per tile: more would hide the object

// One tile: the scene's image around its grasps, up to kTileGrasps of them spread over the file,
// and a caption with the scene's name and its number of positives.
cv::Mat ContactSheetTile(const std::string& stem) {
  const cv::Mat image = cv::imread(stem + "_RGB.png");
  if (image.empty()) throw std::runtime_error(stem + "_RGB.png: cannot read the image");
  const std::vector<GraspRectangle> grasps = ReadJacquardGrasps(stem + "_grasps.txt");
  const cv::Rect crop = ContactSheetCrop(grasps, image.size());
  cv::Mat tile;
  const bool shrink = crop.width > kTileW;
  cv::resize(image(crop), tile, cv::Size(kTileW, kTileH), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  const double scale = double(kTileW) / crop.width;
  const int n = static_cast<int>(grasps.size()), drawn = std::min(n, kTileGrasps);
  for (int i = 0; i < drawn; ++i) {
    GraspRectangle g = grasps[static_cast<std::size_t>(i) * n / drawn];
    g.u = (g.u - crop.x) * scale, g.v = (g.v - crop.y) * scale;
    g.opening_px *= scale, g.jaw_px *= scale;
    DrawGraspRectangle(&tile, g, cv::Scalar(0, 200, 0));
  }
  cv::rectangle(tile, {0, 0}, {kTileW, 18}, cv::Scalar(30, 30, 30), cv::FILLED);
  const std::string caption = fs::path(stem).filename().string() + "  " + std::to_string(n) + " positives";
  cv::putText(tile, caption, {4, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255));
  return tile;
}

std::string WriteHistogram(const std::vector<int>& counts, const std::string& out_dir) {
  // 20 bins from 0 to the largest count.
  const int bins = 20, W = 640, H = 360, margin = 40;
  const int top = counts.empty() ? 1 : std::max(1, *std::max_element(counts.begin(), counts.end()));
  std::vector<int> hist(bins, 0);
  for (int c : counts) ++hist[std::min(bins - 1, c * bins / (top + 1))];
  const int peak = std::max(1, *std::max_element(hist.begin(), hist.end()));
  cv::Mat plot(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const double bw = double(W - 2 * margin) / bins;
  for (int b = 0; b < bins; ++b) {
    const int h = static_cast<int>(double(hist[b]) / peak * (H - 2 * margin));
    cv::rectangle(plot, cv::Point(margin + int(b * bw) + 1, H - margin - h), cv::Point(margin + int((b + 1) * bw) - 1, H - margin),
                  cv::Scalar(180, 120, 40), cv::FILLED);
  }
  cv::line(plot, {margin, H - margin}, {W - margin, H - margin}, cv::Scalar(0, 0, 0));
  cv::putText(plot, "positives per image: 0 .. " + std::to_string(top) + " (" + std::to_string(counts.size()) + " images)",
              {margin, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  cv::putText(plot, "images per bin: 0 .. " + std::to_string(peak), {margin, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0));
  const std::string histogram = (fs::path(out_dir) / "positives_histogram.png").string();
  WriteAtomically(histogram, [&](const std::string& tmp) { return cv::imwrite(tmp, plot); });
  return histogram;
}

}  // namespace

std::pair<std::string, std::string> WriteDatasetPictures(const DatasetStats& stats, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const std::vector<std::string>& stems = stats.scene_stems;
  const std::string histogram = WriteHistogram(stats.positives_per_image, out_dir);
  // Contact sheet: up to 25 images spread over the dataset, 5 x 5.
  const int n = std::min<int>(25, static_cast<int>(stems.size()));
  cv::Mat sheet(5 * kTileH, 5 * kTileW, CV_8UC3, cv::Scalar(40, 40, 40));
  for (int i = 0; i < n; ++i) {
    const cv::Mat tile = ContactSheetTile(stems[static_cast<std::size_t>(i) * stems.size() / n]);
    tile.copyTo(sheet(cv::Rect((i % 5) * kTileW, (i / 5) * kTileH, kTileW, kTileH)));
  }
  const std::string contact = (fs::path(out_dir) / "contact_sheet.png").string();
  WriteAtomically(contact, [&](const std::string& tmp) { return cv::imwrite(tmp, sheet); });
  return {histogram, contact};
}

}  // namespace nasgrasp
