// `nasgrasp dataset generate`: the physics-labelled simulated dataset (runner/dataset/dataset_generator.h).
// `nasgrasp dataset info`: what a dataset folder holds.
// `nasgrasp dataset stats`: what a generated dataset holds (runner/dataset/dataset_stats.h).
// `nasgrasp dataset agreement`: the labeller against the full UR5 trial (runner/dataset/label_agreement.h).

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "app/commands.h"
#include "common/atomic_file.h"
#include "model/grasp_dataset.h"
#include "model/grasp_drawing.h"
#include "runner/dataset/dataset_generator.h"
#include "runner/dataset/dataset_stats.h"
#include "runner/dataset/label_agreement.h"

namespace nasgrasp::app {
namespace {

struct GenerateFlags {
  std::string out;
  int scenes = 100;
  std::uint64_t seed = 0;
  int jobs = 1;
  int candidates = CandidateConfig{}.planned;
  double hull_fraction = CandidateConfig{}.hull_fraction;
  int objects = SceneDrawConfig{}.procedural_objects;
  bool include_experiment_objects = false;
  std::string footprint_filter = PixelGraspConfig{}.footprint_filter;
  double table_band_m = PixelGraspConfig{}.table_band_m;
  bool textures = false;
};

void Generate(const GenerateFlags& f) {
  DatasetGeneratorConfig config;
  config.out_dir = f.out;
  config.scenes = f.scenes;
  config.seed = f.seed;
  config.candidates.planned = f.candidates;
  config.candidates.hull_fraction = f.hull_fraction;
  config.draw.procedural_objects = f.objects;
  config.draw.include_experiment_objects = f.include_experiment_objects;
  config.pixel_grasp.footprint_filter = f.footprint_filter;
  config.pixel_grasp.table_band_m = f.table_band_m;
  config.draw.textures = f.textures;
  const int done = GenerateDataset(config, f.jobs);
  const auto refs = IndexDataset("sim:" + f.out);
  int with_grasps = 0, positives = 0;
  for (const auto& ref : refs) {
    const int n = static_cast<int>(ReadJacquardGrasps(ref.grasps_path).size());
    positives += n;
    with_grasps += n > 0;
  }
  std::cout << done << " scenes in " << f.out << "; " << with_grasps << " with at least one successful grasp, "
            << positives << " successful grasps in all\n";
}

void Info(const std::string& spec, bool json) {
  const auto refs = IndexDataset(spec);
  std::set<std::string> objects;
  int positives = 0, skipped = 0, empty = 0;
  for (const auto& ref : refs) {
    objects.insert(ref.object);
    int bad = 0;
    const auto rects = ref.format == "cornell" ? ReadCornellRectangles(ref.grasps_path, &bad)
                                               : ReadJacquardGrasps(ref.grasps_path, &bad);
    positives += static_cast<int>(rects.size());
    skipped += bad;
    empty += rects.empty();
  }
  nlohmann::json j{{"samples", refs.size()}, {"objects", objects.size()}, {"positive_grasps", positives},
                   {"skipped_rectangles", skipped}, {"samples_without_grasps", empty}};
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << refs.size() << " samples of " << objects.size() << " objects, " << positives
              << " positive grasps (" << skipped << " malformed rectangles skipped, " << empty
              << " samples without any)\n";
  }
}

void Show(const std::string& spec, const std::string& out, int count) {
  const auto refs = IndexDataset(spec);
  std::filesystem::create_directories(out);
  for (int i = 0; i < std::min<int>(count, refs.size()); ++i) {
    const GraspSample s = LoadSample(refs[i]);
    cv::Mat bgr;
    cv::cvtColor(s.rgb, bgr, cv::COLOR_RGB2BGR);
    for (const auto& g : s.positives) DrawGraspRectangle(&bgr, g, cv::Scalar(0, 200, 0));
    const std::string path = out + "/" + s.ref.id + ".png";
    WriteAtomically(path, [&](const std::string& tmp) { return cv::imwrite(tmp, bgr); });
    std::cout << path << " (" << s.positives.size() << " grasps)\n";
  }
}

struct AgreementFlags {
  int scenes = 40;
  int candidates = 16;
  std::uint64_t seed = 0;
  bool json = false;
  std::string out;
  std::optional<double> trial_shift_m;  ///< set when --trial-shift-mm is given, 0 included [m]
  std::string footprint_filter = PixelGraspConfig{}.footprint_filter;
  double table_band_m = PixelGraspConfig{}.table_band_m;
};

// The footprint rule's two options, the same for `generate` and `agreement`.
void AddFootprintOptions(CLI::App* cmd, std::string* filter, double* band) {
  cmd->add_option("--footprint-filter", *filter,
                  "How the candidates' finger footprints are read: median (3 x 3) or none (the highest return, as sim_v2 was labelled)")
      ->check(CLI::IsMember({"median", "none"}))
      ->capture_default_str();
  cmd->add_option("--table-band-m", *band, "Footprints at most this high are the table (0: off, as sim_v2 was labelled) [m]")
      ->check(CLI::Range(0.0, 0.02))
      ->capture_default_str();
}

void Agreement(const AgreementFlags& f) {
  DatasetGeneratorConfig config;
  config.seed = f.seed;
  config.out_dir = (std::filesystem::temp_directory_path() / ("nasgrasp-agreement-" + std::to_string(f.seed))).string();
  config.pixel_grasp.footprint_filter = f.footprint_filter;
  config.pixel_grasp.table_band_m = f.table_band_m;
  const AgreementTable table = MeasureAgreement(config, TrialConfig{}, f.scenes, f.candidates, f.trial_shift_m);
  const std::string text = f.json ? AgreementJson(table) : AgreementText(table);
  std::cout << text;
  if (!f.out.empty()) WriteFileAtomically(f.out, AgreementJson(table));
}

// " a 3 b 5": a map's entries for a line of text.
std::string Counts(const std::map<std::string, int>& counts) {
  std::string text;
  for (const auto& [name, n] : counts) text += " " + name + " " + std::to_string(n);
  return text;
}

void Stats(const std::string& dir, bool json, std::string out) {
  const DatasetStats stats = ComputeDatasetStats(dir);
  if (out.empty()) out = (std::filesystem::path(dir) / "_stats").string();
  const auto [histogram, sheet] = WriteDatasetPictures(stats, out);
  WriteFileAtomically((std::filesystem::path(out) / "stats.json").string(), DatasetStatsJson(stats));
  if (json) {
    std::cout << DatasetStatsJson(stats);
    return;
  }
  std::cout << stats.scenes << " scenes (" << stats.piles << " piles, " << stats.failed_scenes << " failed), "
            << stats.objects << " distinct objects (" << stats.experiment_objects << " used by the experiments), "
            << stats.families.size() << " families:" << Counts(stats.families) << "\n"
            << "camera presets:" << Counts(stats.presets) << "\n"
            << stats.attempts << " attempts, " << stats.executed << " executed, " << stats.successes << " succeeded; "
            << stats.positives << " positive rectangles, per image mean " << stats.positives_mean << ", median "
            << stats.positives_median << "\n"
            << histogram << "\n" << sheet << "\n";
}

}  // namespace

void RegisterDatasetCommand(CLI::App* app) {
  auto* cmd = app->add_subcommand("dataset", "Grasp datasets: generate the simulated one, inspect any");
  cmd->require_subcommand(1);
  auto flags = std::make_shared<GenerateFlags>();
  auto* gen = cmd->add_subcommand("generate", "Render scenes and label grasp candidates by executing them");
  gen->add_option("--out", flags->out, "Output folder (Jacquard format)")->required();
  gen->add_option("--scenes", flags->scenes, "Number of scenes")->capture_default_str();
  gen->add_option("--seed", flags->seed, "Seed; scene i draws from (seed, i)")->capture_default_str();
  gen->add_option("--jobs", flags->jobs, "Worker processes")->capture_default_str();
  gen->add_option("--candidates", flags->candidates, "Physics-tested candidates per scene")->capture_default_str();
  gen->add_option("--hull-fraction", flags->hull_fraction,
                  "Share of the random candidates centred inside an object's outline but off it (a ring's hole)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  gen->add_option("--objects", flags->objects, "Procedural objects scenes draw from")->capture_default_str();
  gen->add_flag("--include-experiment-objects", flags->include_experiment_objects,
                "Also train on the catalogue objects the experiments use (held out by default)");
  AddFootprintOptions(gen, &flags->footprint_filter, &flags->table_band_m);
  gen->add_flag("--textures", flags->textures,
                "Draw each scene's look: materials, highlights, sRGB, occlusion, shadows, colour noise (docs/sensor.md)");
  gen->callback([flags] { Generate(*flags); });

  auto agree = std::make_shared<AgreementFlags>();
  auto* agreement = cmd->add_subcommand(
      "agreement", "Label the generator's candidates with the floating gripper and with the full UR5 trial; compare");
  agreement->add_option("--scenes", agree->scenes, "Scenes 0 .. N-1 of the generator")->capture_default_str();
  agreement->add_option("--candidates", agree->candidates, "Candidates per scene")->capture_default_str();
  agreement->add_option("--seed", agree->seed, "The generator's seed")->capture_default_str();
  AddFootprintOptions(agreement, &agree->footprint_filter, &agree->table_band_m);
  agreement->add_flag("--json", agree->json, "Print JSON");
  agreement->add_option("--out", agree->out, "Also write the JSON to this file");
  agreement->add_option_function<double>(
      "--trial-shift-mm", [agree](double mm) { agree->trial_shift_m = 1e-3 * mm; },
      "Compare the trial with itself, the object moved this far along X (0: in place), instead of the labeller");
  agreement->callback([agree] { Agreement(*agree); });

  auto stats_dir = std::make_shared<std::string>();
  auto stats_json = std::make_shared<bool>(false);
  auto stats_out = std::make_shared<std::string>();
  auto* stats = cmd->add_subcommand("stats", "Scenes, objects, families, attempts and positives of a generated dataset");
  stats->add_option("dir", *stats_dir, "The folder `dataset generate` wrote")->required();
  stats->add_flag("--json", *stats_json, "Print JSON");
  stats->add_option("--out", *stats_out, "Folder for stats.json and the two PNGs (default DIR/_stats)");
  stats->callback([stats_dir, stats_json, stats_out] { Stats(*stats_dir, *stats_json, *stats_out); });

  auto spec = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* info = cmd->add_subcommand("info", "Count the samples, objects and grasps of a dataset");
  info->add_option("data", *spec, "cornell:DIR, jacquard:DIR or sim:DIR")->required();
  info->add_flag("--json", *json, "Print JSON");
  info->callback([spec, json] { Info(*spec, *json); });

  auto show_spec = std::make_shared<std::string>();
  auto show_out = std::make_shared<std::string>();
  auto show_count = std::make_shared<int>(10);
  auto* show = cmd->add_subcommand("show", "Draw the positive grasps on the first images");
  show->add_option("data", *show_spec, "cornell:DIR, jacquard:DIR or sim:DIR")->required();
  show->add_option("--out", *show_out, "Folder for the PNGs")->required();
  show->add_option("--count", *show_count, "How many images")->capture_default_str();
  show->callback([show_spec, show_out, show_count] { Show(*show_spec, *show_out, *show_count); });
}

}  // namespace nasgrasp::app
