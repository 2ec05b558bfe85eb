#pragma once
// Does a cheap proxy rank architectures as a reference training does? A proxy study trains a
// fixed set of architectures (the reference genome, model II, then uniform draws from the full
// space) under several budgets, one of them the reference, and scores each untrained network with
// the zero-cost scores; model/proxy_validation.h turns the log into rank correlations. Every
// architecture trains on the same images (one subset seed for the study), each from the same
// initial weights whatever the budget, so that budgets differ only in what they cost. Jobs run in
// child processes on one thread each, over workers or MPI ranks, and each finished job is a line
// of study_log.jsonl: a killed study resumes where it stopped, and the log is the same whatever
// the number of workers.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/dataset_split.h"

namespace nasgrasp {

/// One training budget. Text form: NAME:fraction=F,epochs=E,size=S[,decay][,archs=N][,seeds=K]
/// (decay: the trainer's steps of lr x 0.1 at 50 % and 75 % of the epochs; without it a constant
/// rate, as the search's proxy).
struct ProxyBudget {
  std::string name;
  double fraction = 1.0;  ///< of the training split
  int epochs = 1;
  int size = 224;         ///< network input side; the 224 px region is resized to it
  bool decay = false;
  int archs = 0;          ///< trains only the first this many architectures (0 = all)
  int seeds = 1;          ///< seeds per architecture (the second seed: the seed-to-seed ceiling)
  int seed_archs = 0;     ///< with seeds > 1, the further seeds only for the first this many (0 = all)
  /// @throws std::invalid_argument naming the field for a malformed or out-of-range budget.
  static ProxyBudget Parse(const std::string& text);
  std::string Serialize() const;
};

struct ProxyStudyConfig {
  std::vector<std::string> data;
  SplitSpec split;                ///< its test fold validates
  int archs = 30;                 ///< uniform draws, after the reference genome and `genomes`
  std::string reference_genome = "B,H,SE,L,A,H,SE,K";
  std::vector<std::string> genomes;  ///< given architectures 1..n (ablations: model II with a cell swapped)
  std::vector<ProxyBudget> budgets;
  std::string reference = "reference";  ///< the budget whose ranking is the truth
  int val_limit = 300;            ///< validation images (the first of the fold)
  int batch = 16;
  double lr = 1e-3;
  int zero_cost_batch = 16;       ///< training images the zero-cost scores see
  std::uint64_t seed = 0;
  int workers = 1;
  std::string out_dir;
  bool resume = false;
  bool progress = true;
  int rank = 0, ranks = 1;        ///< MPI: rank r runs the jobs with index % ranks == r
  std::function<void()> barrier;
  /// @throws std::invalid_argument for no budgets, duplicate names, a missing reference or a bad
  /// genome.
  void Validate() const;
};

/// Architecture a of the study: the reference genome for a = 0, then `genomes`, then uniform
/// draws (the k-th draw is the same whatever the number of given genomes).
std::string StudyGenome(const ProxyStudyConfig& config, int a);

/// A line of the log: one architecture trained at one budget and seed, or scored untrained
/// (budget "zero_cost").
struct StudyRecord {
  int arch = 0;
  std::string genome, budget;
  int replicate = 0;              ///< 0, 1, ...: the seed's number
  double accuracy = 0.0, iou = 0.0;
  double loss = -1.0;  ///< a trained budget's last epoch's mean training loss; -1: not recorded
  double grad_norm = 0.0, log10_synflow = 0.0, jacob_cov = 0.0;  ///< zero_cost only
  std::int64_t params = 0;
  double flops = 0.0;
  double seconds = 0.0;           ///< wall time of the job (a timing: not reproducible)
};

/// Runs (or resumes) the study into out_dir: study_config.json and study_log.jsonl; then the
/// tables of model/proxy_validation.h (rank 0). @returns every record, in job order.
std::vector<StudyRecord> RunProxyStudy(const ProxyStudyConfig& config);

/// The records of a study folder's log and of unmerged worker parts, in job order.
/// @throws std::runtime_error naming the file and line of a malformed record.
std::vector<StudyRecord> ReadStudyLog(const std::string& dir);

}  // namespace nasgrasp
