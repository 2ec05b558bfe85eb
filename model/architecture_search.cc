#include "model/architecture_search.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "model/attention.h"
#include "model/evaluation.h"
#include "model/grasp_network.h"
#include "model/line_plot.h"
#include "model/search_effectiveness.h"
#include "model/trainer.h"
#include "common/atomic_file.h"
#include "common/progress_line.h"
#include "common/seeding.h"
#include "common/text_format.h"
#include "common/worker_processes.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

constexpr int kNormalPositions[] = {0, 1, 4, 5};
constexpr int kAttentionPositions[] = {2, 6};
constexpr int kReductionPositions[] = {3, 7};

nlohmann::json CandidateJson(const Candidate& c) {
  nlohmann::json j{{"stage", c.stage}, {"index", c.index}, {"genome", c.genome}, {"params", c.params},
                   {"latency_ms", c.latency_ms}, {"proxy_accuracy", c.accuracy}, {"proxy_iou", c.iou},
                   {"score", c.score}, {"seed", c.seed}, {"seconds", c.seconds}};
  if (c.loss >= 0) j["proxy_loss"] = c.loss;
  return j;
}

Candidate CandidateFrom(const nlohmann::json& j) {
  Candidate c;
  c.stage = j.at("stage");
  c.index = j.at("index");
  c.genome = j.at("genome");
  c.params = j.at("params");
  c.latency_ms = j.at("latency_ms");
  c.accuracy = j.at("proxy_accuracy");
  c.iou = j.value("proxy_iou", 0.0);
  c.loss = j.value("proxy_loss", -1.0);  // -1 where a log lacks it
  c.score = j.at("score");
  c.seed = j.at("seed");
  c.seconds = j.at("seconds");
  return c;
}

// Complete lines of the log and of unmerged worker parts, keyed by (stage, index).
std::map<std::pair<int, int>, Candidate> ReadCandidates(const fs::path& dir) {
  std::map<std::pair<int, int>, Candidate> out;
  ForEachLogRecord(dir.string(), "search_log.jsonl", [&](const std::string& line) {
    const Candidate c = CandidateFrom(nlohmann::json::parse(line));
    out.emplace(std::make_pair(c.stage, c.index), c);
  });
  return out;
}

double LatencyMs(const std::string& genome) {
  ArchSpec spec;
  spec.arch = genome;
  auto net = BuildNetwork(spec);
  net->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::zeros({1, 4, 224, 224});
  net->forward(x);
  std::vector<double> times;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    net->forward(x);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return times[1];
}

// What the proxy and the final retraining of a candidate share.
TrainConfig CandidateTraining(const SearchConfig& config, const std::string& genome, std::uint64_t seed) {
  TrainConfig train;
  train.arch.arch = genome;
  train.data = config.data;
  train.split = config.split;
  train.batch = config.batch;
  train.lr = config.lr;
  train.seed = seed;
  return train;
}

Candidate Evaluate(const SearchConfig& config, int stage, int index, const CellPools& pools) {
  Candidate c;
  c.stage = stage;
  c.index = index;
  c.seed = ItemSeed(config.seed, index, stage);
  std::mt19937_64 rng(c.seed);
  c.genome = SampleGenome(pools, &rng);
  const auto t0 = std::chrono::steady_clock::now();
  TrainConfig train = CandidateTraining(config, c.genome, c.seed);
  train.train_fraction = config.proxy_fraction;
  train.epochs = config.proxy_epochs;
  train.milestones = {config.proxy_epochs};  // a constant learning rate: a short run cannot afford decay
  train.arch.input_size = config.proxy_size;
  train.progress = false;
  train.val_limit = config.val_limit;
  const TrainResult r = Train(train);
  c.accuracy = r.best_val.accuracy;
  c.iou = r.best_val.mean_iou;
  if (!r.history.empty()) c.loss = r.history.back().loss;
  c.params = CountParameters(*r.network);
  c.latency_ms = LatencyMs(c.genome);
  c.score = c.accuracy - config.latency_weight * c.latency_ms - config.param_weight * c.params / 1e6;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}


// Evaluates one candidate in a child process on one thread (deterministic whatever the number of
// workers) and appends its log line to `file`. The child's exit returns all its memory: the
// allocator keeps freed pages for speed (app/main.cc), and in one long-lived process training
// one architecture after another those pages piled up to 10 GB within five candidates.
void InChildProcess(const std::function<void()>& work, const std::string& failure) {
  if (!RunInWorkerProcesses(1, [&](int) { work(); }, nullptr, 100)) throw std::runtime_error(failure);
}

void EvaluateInChild(const SearchConfig& config, int stage, int index, const CellPools& pools, std::FILE* file) {
  InChildProcess(
      [&] {
        torch::set_num_threads(1);
        AppendDurably(file, CandidateJson(Evaluate(config, stage, index, pools)).dump() + "\n", "search log part");
      },
      "candidate " + std::to_string(index) + " of stage " + std::to_string(stage) + " failed");
}

// Runs the candidates of one stage that are not in `done`, over worker processes.
void RunStage(const SearchConfig& config, int stage, int count, const CellPools& pools, const fs::path& dir) {
  const auto done = ReadCandidates(dir);
  std::vector<int> todo;
  for (int i = 0; i < count; ++i) {
    if (!done.count({stage, i})) todo.push_back(i);
  }
  if (config.ranks > 1) {
    // This rank's share; the ranks meet at the barrier.
    fs::create_directories(dir / "parts");
    const fs::path part = dir / "parts" / ("stage" + std::to_string(stage) + "_r" + std::to_string(config.rank) + ".jsonl");
    FILE* file = std::fopen(part.c_str(), "a");
    if (file == nullptr) throw std::runtime_error(part.string() + ": cannot open");
    ProgressLine line(count, config.progress && config.rank == 0);
    for (int i : todo) {
      if (i % config.ranks != config.rank) continue;
      EvaluateInChild(config, stage, i, pools, file);
      line.Update(i + 1, "stage " + std::to_string(stage) + ": rank 0 finished candidate " + std::to_string(i + 1) +
                             " of " + std::to_string(count));
    }
    line.Finish();
    std::fclose(file);
    if (config.barrier) config.barrier();
    return;
  }
  if (todo.empty()) return;
  fs::create_directories(dir / "parts");
  const int workers = std::max(1, std::min<int>(config.workers, static_cast<int>(todo.size())));
  auto work = [&](int k) {
    const fs::path part = dir / "parts" / ("stage" + std::to_string(stage) + "_w" + std::to_string(k) + ".jsonl");
    FILE* file = std::fopen(part.c_str(), "a");
    if (file == nullptr) throw std::runtime_error(part.string() + ": cannot open");
    for (std::size_t i = k; i < todo.size(); i += workers) {
      EvaluateInChild(config, stage, todo[i], pools, file);
    }
    std::fclose(file);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int before = count - static_cast<int>(todo.size());
  ProgressLine line(count, config.progress);
  auto poll = [&] {
    if (!config.progress) return;
    int now = 0;
    double best = 0.0;
    std::string best_genome;
    for (const auto& [key, c] : ReadCandidates(dir)) {
      if (key.first != stage) continue;
      ++now;
      if (c.score > best || best_genome.empty()) {
        best = c.score;
        best_genome = c.genome;
      }
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (now - before) / std::max(1e-9, elapsed);
    line.Update(now, "stage " + std::to_string(stage) + ": candidates " + std::to_string(now) + "/" +
                         std::to_string(count) + "  best " + FormatFixed(best) + " (" + best_genome + ")  left " +
                         (rate > 0 ? FormatDuration((count - now) / rate) : "?"));
  };
  const bool failed = !RunInWorkerProcesses(workers, work, poll);
  line.Finish();
  if (failed) throw std::runtime_error("a search worker failed (see above); rerun with --resume");
}

void WriteLog(const fs::path& dir, const std::vector<Candidate>& all) {
  std::string text;
  for (const auto& c : all) text += CandidateJson(c).dump() + "\n";
  WriteFileAtomically((dir / "search_log.jsonl").string(), text);
  fs::remove_all(dir / "parts");
}

std::vector<Candidate> Best(std::vector<Candidate> candidates, int k) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     return a.score != b.score ? a.score > b.score : a.iou > b.iou;
                   });
  if (static_cast<int>(candidates.size()) > k) candidates.resize(k);
  return candidates;
}

}  // namespace

CellPools CellPools::Full() {
  CellPools p;
  for (char c = 'A'; c <= 'H'; ++c) p.normal.push_back(std::string(1, c));
  p.attention = AttentionCellNames();
  for (char c = 'I'; c <= 'P'; ++c) p.reduction.push_back(std::string(1, c));
  return p;
}

std::string SampleGenome(const CellPools& pools, std::mt19937_64* rng) {
  auto pick = [&](const std::vector<std::string>& pool) {
    std::uniform_int_distribution<std::size_t> d(0, pool.size() - 1);
    return pool[d(*rng)];
  };
  std::string genome;
  for (int p = 0; p < 8; ++p) {
    const bool attention = p == 2 || p == 6, reduction = p == 3 || p == 7;
    genome += (p ? "," : "") + pick(attention ? pools.attention : reduction ? pools.reduction : pools.normal);
  }
  return genome;
}

CellPools PrunedPools(const std::vector<Candidate>& top, const SearchConfig& config) {
  const auto eff = Effectiveness(top);
  const CellPools full = CellPools::Full();
  auto keep = [&](const std::vector<std::string>& pool, std::initializer_list<int> positions, int n) {
    std::vector<std::pair<double, std::string>> ranked;
    for (const auto& cell : pool) {
      double share = 0.0;
      for (int p : positions) share += eff[p].count(cell) ? eff[p].at(cell) : 0.0;
      ranked.push_back({share, cell});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<std::string> out;
    for (int i = 0; i < n && i < static_cast<int>(ranked.size()); ++i) out.push_back(ranked[i].second);
    std::sort(out.begin(), out.end());
    return out;
  };
  CellPools pruned;
  pruned.normal = keep(full.normal, {kNormalPositions[0], kNormalPositions[1], kNormalPositions[2], kNormalPositions[3]},
                       config.keep_normal);
  pruned.attention = keep(full.attention, {kAttentionPositions[0], kAttentionPositions[1]}, config.keep_attention);
  pruned.reduction = keep(full.reduction, {kReductionPositions[0], kReductionPositions[1]}, config.keep_reduction);
  return pruned;
}

namespace {

nlohmann::json SearchSettings(const SearchConfig& config) {
  return {{"data", config.data},
          {"split", config.split.mode + ":" + std::to_string(config.split.folds) + ":" + std::to_string(config.split.fold)},
          {"iterations", config.iterations}, {"second_iterations", config.second_iterations},
          {"proxy_fraction", config.proxy_fraction}, {"proxy_epochs", config.proxy_epochs},
          {"proxy_size", config.proxy_size}, {"val_limit", config.val_limit}, {"batch", config.batch},
          {"lr", config.lr}, {"seed", config.seed}, {"top_k", config.top_k},
          {"latency_weight", config.latency_weight}, {"param_weight", config.param_weight}};
}

// Refuses a folder that holds another search; records this one's settings (rank 0).
void CheckAndRecordSettings(const SearchConfig& config, const fs::path& dir) {
  const nlohmann::json settings = SearchSettings(config);
  const fs::path settings_path = dir / "search_config.json";
  if (config.ranks > 1 && config.barrier) config.barrier();  // every rank checks the folder as it was
  if (!ReadCandidates(dir).empty()) {
    if (!config.resume) throw std::runtime_error(dir.string() + " holds a search: use --resume or another --out");
    std::ifstream file(settings_path);
    nlohmann::json old;
    if (file) file >> old;
    if (old != settings) throw std::runtime_error(settings_path.string() + ": the folder holds a search with other settings");
  }
  if (config.ranks > 1 && config.barrier) config.barrier();
  if (config.rank == 0) WriteFileAtomically(settings_path.string(), settings.dump(2) + "\n");
}

// The best distinct structures, and the reference structure when it is not among them.
std::vector<Candidate> Finalists(const SearchConfig& config, const std::vector<Candidate>& candidates) {
  std::vector<Candidate> finalists;
  std::set<std::string> seen;
  for (const auto& c : Best(candidates, static_cast<int>(candidates.size()))) {
    if (static_cast<int>(finalists.size()) >= config.final_top) break;
    if (seen.insert(c.genome).second) finalists.push_back(c);
  }
  if (!config.reference.empty() && !seen.count(config.reference)) {
    // The hand-picked structure, retrained the same way, as a yardstick (stage 0: not searched).
    Candidate ref;
    ref.stage = 0;
    ref.genome = config.reference;
    ref.seed = ItemSeed(config.seed, 0, 0);
    finalists.push_back(ref);  // its parameters come from the retraining (torch stays out of this process)
  }
  return finalists;
}

// A finalist retrained in full, in a child process as the candidates (see EvaluateInChild),
// resumable through its run folder.
Candidate Retrain(const SearchConfig& config, const fs::path& dir, const Candidate& f) {
  std::string name = f.genome;
  std::replace(name.begin(), name.end(), ',', '_');
  const fs::path run = dir / "final" / name;
  const fs::path outcome = run / "final_result.json";
  if (!fs::exists(outcome)) {
    InChildProcess(
        [&] {
          TrainConfig train = CandidateTraining(config, f.genome, f.seed);
          train.epochs = config.final_epochs;
          train.out_dir = run.string();
          train.resume = true;
          train.progress = config.progress;
          const TrainResult r = Train(train);
          WriteFileAtomically(outcome.string(), nlohmann::json{{"accuracy", r.best_val.accuracy},
                                                               {"fps", r.best_val.fps},
                                                               {"params", CountParameters(*r.network)}}
                                                    .dump() + "\n");
        },
        "retraining " + f.genome + " failed; rerun with --resume");
  }
  const nlohmann::json r = nlohmann::json::parse(ReadWholeFile(outcome.string()));
  Candidate full_run = f;
  full_run.accuracy = r.at("accuracy");
  full_run.params = r.at("params");
  const double fps = r.at("fps");
  full_run.latency_ms = fps > 0 ? 1000.0 / fps : f.latency_ms;
  return full_run;
}

void WriteFinalTables(const SearchConfig& config, const fs::path& dir, const std::vector<Candidate>& final) {
  std::ostringstream md, csv;
  md << "The best structures retrained for " << config.final_epochs
     << " epochs on the full training split at 224 px (paper table 3)"
     << (config.reference.empty() ? "" : "; `reference` was not searched") << ".\n\n"
        "| genome | proxy score | accuracy | parameters | frames/s |\n|---|---|---|---|---|\n";
  csv << "genome,stage,proxy_score,accuracy,params,fps\n";
  for (const auto& f : final) {
    const double fps = f.latency_ms > 0 ? 1000.0 / f.latency_ms : 0.0;
    char line[256];
    if (f.stage == 0) {
      std::snprintf(line, sizeof(line), "| %s (reference) | - | %.3f | %lld | %.1f |\n", f.genome.c_str(), f.accuracy,
                    static_cast<long long>(f.params), fps);
    } else {
      std::snprintf(line, sizeof(line), "| %s | %.3f | %.3f | %lld | %.1f |\n", f.genome.c_str(), f.score, f.accuracy,
                    static_cast<long long>(f.params), fps);
    }
    md << line;
    csv << '"' << f.genome << "\"," << f.stage << "," << f.score << "," << f.accuracy << "," << f.params << "," << fps
        << "\n";
  }
  WriteFileAtomically((dir / "final.md").string(), md.str());
  WriteFileAtomically((dir / "final.csv").string(), csv.str());
}

void WriteSearchPlot(const fs::path& dir, const std::vector<Candidate>& candidates, const std::vector<Candidate>& final) {
  PlotSeries s1{"stage 1"}, s2{"stage 2 (pruned)"}, fin{"retrained"};
  s1.points = s2.points = fin.points = true;
  s2.rgb[0] = 255; s2.rgb[1] = 127; s2.rgb[2] = 14;
  fin.rgb[0] = 214; fin.rgb[1] = 39; fin.rgb[2] = 40;
  for (const auto& c : candidates) {
    auto& s = c.stage == 1 ? s1 : s2;
    s.x.push_back(c.params / 1e6);
    s.y.push_back(c.accuracy);
  }
  for (const auto& f : final) {
    fin.x.push_back(f.params / 1e6);
    fin.y.push_back(f.accuracy);
  }
  PlotConfig plot;
  plot.title = "search: validation accuracy against parameters";
  plot.x_label = "parameters [M]";
  plot.y_label = "accuracy";
  WritePlot((dir / "accuracy_vs_params.png").string(), {s1, s2, fin}, plot);
}

}  // namespace

SearchResult RunSearch(const SearchConfig& config) {
  if (config.iterations < 1) throw std::invalid_argument("--iterations must be >= 1");
  if (config.out_dir.empty()) throw std::invalid_argument("search needs an output folder");
  const fs::path dir = config.out_dir;
  fs::create_directories(dir);
  CheckAndRecordSettings(config, dir);

  const CellPools full = CellPools::Full();
  RunStage(config, 1, config.iterations, full, dir);
  std::vector<Candidate> stage1;
  for (const auto& [key, c] : ReadCandidates(dir)) {
    if (key.first == 1) stage1.push_back(c);
  }
  const std::vector<Candidate> top = Best(stage1, config.top_k);
  SearchResult result;
  result.pruned = PrunedPools(top, config);
  const int second = config.second_iterations < 0 ? config.iterations / 2 : config.second_iterations;
  if (config.rank != 0) {  // other ranks only help with the candidates
    if (second > 0) RunStage(config, 2, second, result.pruned, dir);
    return result;
  }
  WriteEffectiveness(dir.string(), TestEffectiveness(top, stage1, full));
  WriteFileAtomically((dir / "pruned_space.json").string(),
                      nlohmann::json{{"normal", result.pruned.normal},
                                     {"attention", result.pruned.attention},
                                     {"reduction", result.pruned.reduction}}.dump(2) + "\n");
  if (second > 0) RunStage(config, 2, second, result.pruned, dir);
  for (const auto& [key, c] : ReadCandidates(dir)) result.candidates.push_back(c);
  WriteLog(dir, result.candidates);
  for (const auto& f : Finalists(config, result.candidates)) result.final.push_back(Retrain(config, dir, f));
  std::stable_sort(result.final.begin(), result.final.end(),
                   [](const Candidate& a, const Candidate& b) { return a.accuracy > b.accuracy; });
  WriteFinalTables(config, dir, result.final);
  WriteSearchPlot(dir, result.candidates, result.final);
  return result;
}

}  // namespace nasgrasp
