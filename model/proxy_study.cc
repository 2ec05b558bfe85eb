#include "model/proxy_study.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "model/architecture_search.h"
#include "model/grasp_network.h"
#include "model/ablation_table.h"
#include "model/proxy_validation.h"
#include "model/trainer.h"
#include "model/zero_cost.h"
#include "common/atomic_file.h"
#include "common/progress_line.h"
#include "common/seeding.h"
#include "common/worker_processes.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// Salts of the study's streams (common/seeding.h).
constexpr std::uint64_t kGenomeSalt = 21, kSubsetSalt = 22, kTrainingSalt = 100;
const char* const kZeroCost = "zero_cost";

struct Job {
  int arch = 0;
  int budget = -1;  ///< index into config.budgets; -1: the zero-cost scores
  int replicate = 0;
};

std::string BudgetName(const ProxyStudyConfig& config, const Job& job) {
  return job.budget < 0 ? kZeroCost : config.budgets[job.budget].name;
}

// Zero-cost scores of every architecture first (seconds each), then each budget's first seed in
// the given order, then the further seeds.
std::vector<Job> Jobs(const ProxyStudyConfig& config) {
  const int archs = config.archs + 1 + static_cast<int>(config.genomes.size());
  std::vector<Job> jobs;
  for (int a = 0; a < archs; ++a) jobs.push_back({a, -1, 0});
  auto archs_of = [&](const ProxyBudget& b, int n) { return n > 0 ? std::min(n, archs) : archs; };
  for (int b = 0; b < static_cast<int>(config.budgets.size()); ++b) {
    for (int a = 0; a < archs_of(config.budgets[b], config.budgets[b].archs); ++a) jobs.push_back({a, b, 0});
  }
  for (int b = 0; b < static_cast<int>(config.budgets.size()); ++b) {
    const ProxyBudget& budget = config.budgets[b];
    const int n = std::min(archs_of(budget, budget.archs), archs_of(budget, budget.seed_archs));
    for (int r = 1; r < budget.seeds; ++r) {
      for (int a = 0; a < n; ++a) jobs.push_back({a, b, r});
    }
  }
  return jobs;
}

// Common to every architecture at one replicate (the same shuffles and views): differences
// between architectures are then the architectures', and an ablation's pairs are paired.
std::uint64_t TrainingSeed(const ProxyStudyConfig& config, const Job& job) {
  return ItemSeed(config.seed, 0, kTrainingSalt + job.replicate);
}

nlohmann::json RecordJson(const StudyRecord& r) {
  nlohmann::json j{{"arch", r.arch}, {"genome", r.genome}, {"budget", r.budget}, {"replicate", r.replicate},
                   {"params", r.params}, {"seconds", r.seconds}};
  if (r.budget == kZeroCost) {
    j["grad_norm"] = r.grad_norm;
    j["log10_synflow"] = r.log10_synflow;
    j["jacob_cov"] = r.jacob_cov;
    j["flops"] = r.flops;
  } else {
    j["accuracy"] = r.accuracy;
    j["iou"] = r.iou;
    if (r.loss >= 0) j["loss"] = r.loss;
  }
  return j;
}

StudyRecord RecordFrom(const nlohmann::json& j) {
  StudyRecord r;
  r.arch = j.at("arch");
  r.genome = j.at("genome");
  r.budget = j.at("budget");
  r.replicate = j.at("replicate");
  r.params = j.at("params");
  r.seconds = j.at("seconds");
  if (r.budget == kZeroCost) {
    r.grad_norm = j.at("grad_norm");
    r.log10_synflow = j.at("log10_synflow");
    r.jacob_cov = j.at("jacob_cov");
    r.flops = j.at("flops");
  } else {
    r.accuracy = j.at("accuracy");
    r.iou = j.at("iou");
    r.loss = j.value("loss", -1.0);  // -1 where a log lacks it
  }
  return r;
}

using Key = std::tuple<int, std::string, int>;

std::map<Key, StudyRecord> ReadRecords(const fs::path& dir) {
  std::map<Key, StudyRecord> out;
  ForEachLogRecord(dir.string(), "study_log.jsonl", [&](const std::string& line) {
    const StudyRecord r = RecordFrom(nlohmann::json::parse(line));
    out.emplace(Key{r.arch, r.budget, r.replicate}, r);
  });
  return out;
}

// What every training of the study shares: the images (one subset), validation and optimiser.
TrainConfig BaseTraining(const ProxyStudyConfig& config, const Job& job) {
  TrainConfig train;
  train.arch.arch = StudyGenome(config, job.arch);
  train.data = config.data;
  train.split = config.split;
  train.batch = config.batch;
  train.lr = config.lr;
  train.seed = TrainingSeed(config, job);
  // One subset for the study (non-negative: -1 would mean each training's own seed).
  train.subset_seed = static_cast<std::int64_t>(ItemSeed(config.seed, 0, kSubsetSalt) >> 1);
  train.val_limit = config.val_limit;
  train.progress = false;
  return train;
}

StudyRecord ScoreUntrained(const ProxyStudyConfig& config, const Job& job) {
  const TrainConfig train = BaseTraining(config, job);
  const auto refs = IndexDatasets(config.data);
  std::vector<int> indices = MakeSplit(refs, config.split).train;
  std::mt19937_64 rng(ItemSeed(config.seed, 0, kSubsetSalt));
  std::shuffle(indices.begin(), indices.end(), rng);
  std::vector<GraspSample> samples;
  for (std::size_t i = 0; i < indices.size() && static_cast<int>(samples.size()) < config.zero_cost_batch; ++i) {
    GraspSample s = LoadSample(refs[indices[i]]);
    if (!s.positives.empty()) samples.push_back(std::move(s));
  }
  if (samples.size() < 2) throw std::runtime_error("zero-cost scores need 2 or more training images with grasps");
  std::vector<int> batch(samples.size());
  for (std::size_t i = 0; i < batch.size(); ++i) batch[i] = static_cast<int>(i);
  const TrainingBatch b = MakeTrainingBatch(samples, batch, train.arch, ExampleConfig{}, config.seed);
  const ZeroCostScores z = ScoreZeroCost(train.arch, b.x, b.y, train.seed);
  StudyRecord r;
  r.grad_norm = z.grad_norm;
  r.log10_synflow = z.log10_synflow;
  r.jacob_cov = z.jacob_cov;
  r.params = z.params;
  r.flops = z.flops;
  return r;
}

StudyRecord Trained(const ProxyStudyConfig& config, const Job& job) {
  const ProxyBudget& budget = config.budgets[job.budget];
  TrainConfig train = BaseTraining(config, job);
  train.train_fraction = budget.fraction;
  train.epochs = budget.epochs;
  if (!budget.decay) train.milestones = {budget.epochs};  // a constant rate
  train.arch.input_size = budget.size;
  const TrainResult result = Train(train);
  StudyRecord r;
  r.accuracy = result.best_val.accuracy;
  r.iou = result.best_val.mean_iou;
  if (!result.history.empty()) r.loss = result.history.back().loss;
  r.params = CountParameters(*result.network);
  return r;
}

StudyRecord RunJob(const ProxyStudyConfig& config, const Job& job) {
  const auto t0 = std::chrono::steady_clock::now();
  StudyRecord r = job.budget < 0 ? ScoreUntrained(config, job) : Trained(config, job);
  r.arch = job.arch;
  r.genome = StudyGenome(config, job.arch);
  r.budget = BudgetName(config, job);
  r.replicate = job.replicate;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// One job in a child process on one thread (the same result whatever the number of workers; the
// child's exit returns the allocator's pages), its record appended to `file`.
void RunJobInChild(const ProxyStudyConfig& config, const Job& job, std::FILE* file) {
  auto work = [&](int) {
    torch::set_num_threads(1);
    AppendDurably(file, RecordJson(RunJob(config, job)).dump() + "\n", "proxy study log part");
  };
  if (!RunInWorkerProcesses(1, work, nullptr, 100)) {
    throw std::runtime_error("architecture " + std::to_string(job.arch) + " at budget " + BudgetName(config, job) +
                             " failed (see above); rerun with --resume");
  }
}

nlohmann::json StudySettings(const ProxyStudyConfig& config) {
  nlohmann::json budgets = nlohmann::json::object();
  for (const auto& b : config.budgets) budgets[b.name] = b.Serialize();
  return {{"data", config.data},
          {"split", config.split.mode + ":" + std::to_string(config.split.folds) + ":" + std::to_string(config.split.fold)},
          {"archs", config.archs}, {"reference_genome", config.reference_genome}, {"genomes", config.genomes},
          {"budgets", budgets},
          {"reference", config.reference}, {"val_limit", config.val_limit}, {"batch", config.batch},
          {"lr", config.lr}, {"zero_cost_batch", config.zero_cost_batch}, {"seed", config.seed}};
}

// What a record depends on: a study may grow (more architectures, budgets or seeds), but a
// common setting or a budget's training may not change under the records it made.
void CheckSettings(const ProxyStudyConfig& config, const fs::path& dir) {
  const fs::path path = dir / "study_config.json";
  const nlohmann::json now = StudySettings(config);
  if (!ReadRecords(dir).empty()) {
    if (!config.resume) throw std::runtime_error(dir.string() + " holds a proxy study: use --resume or another --out");
    const nlohmann::json old = nlohmann::json::parse(ReadWholeFile(path.string()));
    for (const char* key :
         {"data", "split", "reference_genome", "genomes", "val_limit", "batch", "lr", "zero_cost_batch", "seed"}) {
      const nlohmann::json before = old.value(key, nlohmann::json::array());  // genomes: absent means none
      if (before != now.at(key)) {
        throw std::runtime_error(path.string() + ": the study was made with another " + key + " (" + before.dump() +
                                 ", now " + now.at(key).dump() + ")");
      }
    }
    for (const auto& b : config.budgets) {
      if (!old.at("budgets").contains(b.name)) continue;
      const ProxyBudget before = ProxyBudget::Parse(old.at("budgets").at(b.name).get<std::string>());
      if (before.fraction != b.fraction || before.epochs != b.epochs || before.size != b.size || before.decay != b.decay) {
        throw std::runtime_error(path.string() + ": budget " + b.name + " was " + before.Serialize() + ", now " +
                                 b.Serialize() + "; give the new one another name");
      }
    }
  }
  if (config.rank == 0) WriteFileAtomically(path.string(), now.dump(2) + "\n");
}

void ProgressPoll(const ProxyStudyConfig& config, const fs::path& dir, const std::vector<Job>& jobs, int before,
                  std::chrono::steady_clock::time_point t0, ProgressLine* line) {
  const auto done = ReadRecords(dir);
  int now = 0;
  for (const auto& job : jobs) now += done.count(Key{job.arch, BudgetName(config, job), job.replicate}) > 0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rate = (now - before) / std::max(1e-9, elapsed);
  line->Update(now, "proxy study: jobs " + std::to_string(now) + "/" + std::to_string(jobs.size()) + "  " +
                        std::to_string(static_cast<int>(rate * 3600 + 0.5)) + "/h  left " +
                        (rate > 0 ? FormatDuration((jobs.size() - now) / rate) : "?"));
}

// The jobs not yet in the log, over worker processes (or this rank's share of them).
void RunJobs(const ProxyStudyConfig& config, const fs::path& dir, const std::vector<Job>& jobs) {
  const auto done = ReadRecords(dir);
  std::vector<int> todo;
  for (int i = 0; i < static_cast<int>(jobs.size()); ++i) {
    if (!done.count(Key{jobs[i].arch, BudgetName(config, jobs[i]), jobs[i].replicate})) todo.push_back(i);
  }
  fs::create_directories(dir / "parts");
  const bool mpi = config.ranks > 1;
  const int workers = mpi ? 1 : std::max(1, std::min<int>(config.workers, static_cast<int>(todo.size())));
  auto work = [&](int k) {
    const std::string name = mpi ? "r" + std::to_string(config.rank) : "w" + std::to_string(k);
    const fs::path part = dir / "parts" / (name + ".jsonl");
    std::FILE* file = std::fopen(part.c_str(), "a");
    if (file == nullptr) throw std::runtime_error(part.string() + ": cannot open");
    for (std::size_t t = 0; t < todo.size(); ++t) {
      const bool mine = mpi ? todo[t] % config.ranks == config.rank : static_cast<int>(t % workers) == k;
      if (mine) RunJobInChild(config, jobs[todo[t]], file);
    }
    std::fclose(file);
  };
  ProgressLine line(static_cast<int>(jobs.size()), config.progress && config.rank == 0);
  const auto t0 = std::chrono::steady_clock::now();
  const int before = static_cast<int>(jobs.size() - todo.size());
  bool ok = true;
  if (mpi) {
    work(0);
  } else if (!todo.empty()) {
    ok = RunInWorkerProcesses(workers, work, [&] { ProgressPoll(config, dir, jobs, before, t0, &line); });
  }
  line.Finish();
  if (mpi && config.barrier) config.barrier();
  if (!ok) throw std::runtime_error("a proxy-study worker failed (see above); rerun with --resume");
}

}  // namespace

ProxyBudget ProxyBudget::Parse(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0) {
    throw std::invalid_argument("budget '" + text + "': expected NAME:fraction=F,epochs=E,size=S[,decay][,archs=N][,seeds=K]");
  }
  ProxyBudget b;
  b.name = text.substr(0, colon);
  if (b.name == kZeroCost) throw std::invalid_argument("budget name '" + b.name + "' is reserved for the zero-cost scores");
  std::stringstream fields(text.substr(colon + 1));
  for (std::string field; std::getline(fields, field, ',');) {
    const auto eq = field.find('=');
    const std::string key = field.substr(0, eq), value = eq == std::string::npos ? "" : field.substr(eq + 1);
    try {
      if (key == "decay" && eq == std::string::npos) b.decay = true;
      else if (key == "fraction") b.fraction = std::stod(value);
      else if (key == "epochs") b.epochs = std::stoi(value);
      else if (key == "size") b.size = std::stoi(value);
      else if (key == "archs") b.archs = std::stoi(value);
      else if (key == "seeds") b.seeds = std::stoi(value);
      else if (key == "seed_archs") b.seed_archs = std::stoi(value);
      else throw std::invalid_argument("unknown field");
    } catch (const std::exception&) {
      throw std::invalid_argument("budget " + b.name + ": bad field '" + field +
                                  "' (fraction, epochs, size, decay, archs, seeds, seed_archs)");
    }
  }
  if (!(b.fraction > 0 && b.fraction <= 1)) throw std::invalid_argument("budget " + b.name + ": fraction must be in (0, 1]");
  if (b.epochs < 1) throw std::invalid_argument("budget " + b.name + ": epochs must be >= 1");
  if (b.size < 32 || b.size % 8 != 0) throw std::invalid_argument("budget " + b.name + ": size must be a multiple of 8, >= 32");
  if (b.archs < 0 || b.seeds < 1 || b.seed_archs < 0) {
    throw std::invalid_argument("budget " + b.name + ": archs and seed_archs must be >= 0, seeds >= 1");
  }
  return b;
}

std::string ProxyBudget::Serialize() const {
  std::ostringstream s;
  s << name << ":fraction=" << fraction << ",epochs=" << epochs << ",size=" << size;
  if (decay) s << ",decay";
  if (archs) s << ",archs=" << archs;
  if (seeds != 1) s << ",seeds=" << seeds;
  if (seed_archs) s << ",seed_archs=" << seed_archs;
  return s.str();
}

void ProxyStudyConfig::Validate() const {
  if (budgets.empty()) throw std::invalid_argument("a proxy study needs at least one --budget");
  std::set<std::string> names;
  for (const auto& b : budgets) {
    if (!names.insert(b.name).second) throw std::invalid_argument("budget " + b.name + " is given twice");
  }
  if (!names.count(reference)) throw std::invalid_argument("--reference " + reference + " names no --budget");
  if (archs < 0 || archs + static_cast<int>(genomes.size()) < 1) throw std::invalid_argument("a study needs --archs >= 1 or a --genome");
  for (const auto& g : genomes) {
    ArchSpec spec;
    spec.arch = g;
    try {
      spec.Validate();
    } catch (const std::exception& e) {
      throw std::invalid_argument("--genome " + g + ": " + e.what());
    }
  }
  if (zero_cost_batch < 2) throw std::invalid_argument("--zero-cost-batch must be >= 2");
  if (out_dir.empty()) throw std::invalid_argument("a proxy study needs an output folder");
}

std::string StudyGenome(const ProxyStudyConfig& config, int a) {
  if (a == 0) return config.reference_genome;
  const int given = static_cast<int>(config.genomes.size());
  if (a <= given) return config.genomes[a - 1];
  std::mt19937_64 rng(ItemSeed(config.seed, a - given, kGenomeSalt));
  return SampleGenome(CellPools::Full(), &rng);
}

std::vector<StudyRecord> ReadStudyLog(const std::string& dir) {
  std::vector<StudyRecord> out;
  for (auto& [key, r] : ReadRecords(dir)) out.push_back(r);
  return out;
}

std::vector<StudyRecord> RunProxyStudy(const ProxyStudyConfig& config) {
  config.Validate();
  const fs::path dir = config.out_dir;
  fs::create_directories(dir);
  if (config.ranks > 1 && config.barrier) config.barrier();  // every rank checks the folder as it was
  CheckSettings(config, dir);
  if (config.ranks > 1 && config.barrier) config.barrier();
  const std::vector<Job> jobs = Jobs(config);
  RunJobs(config, dir, jobs);
  const auto done = ReadRecords(dir);
  std::vector<StudyRecord> records;
  for (const auto& job : jobs) records.push_back(done.at(Key{job.arch, BudgetName(config, job), job.replicate}));
  if (config.rank != 0) return records;
  std::string text;
  for (const auto& [key, r] : done) text += RecordJson(r).dump() + "\n";  // records of dropped budgets stay
  WriteFileAtomically((dir / "study_log.jsonl").string(), text);
  fs::remove_all(dir / "parts");
  WriteProxyValidation(dir.string(), records, config.reference);
  WriteAblations(dir.string(), records, config.reference, static_cast<int>(config.genomes.size()));
  return records;
}

}  // namespace nasgrasp
