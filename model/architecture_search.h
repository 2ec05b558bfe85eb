#pragma once
// Neural architecture search as in the paper: uniform random sampling of a cell for each of the
// 8 positions from its pool, every candidate trained on a cheap proxy (a random fraction of the
// training data for a few epochs) and scored by validation accuracy; "effectiveness
// probabilities" of each cell at each position among the top-K candidates; a pruned space (the
// most effective normal, attention and reduction cells); a second stage in it; and the best few
// structures retrained in full and compared. Candidate i's genome, data fraction and training all
// derive from (seed, stage, i), and every candidate trains on one thread, so the log is the same
// whatever the number of worker processes.

#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "model/dataset_split.h"

namespace nasgrasp {

struct CellPools {
  std::vector<std::string> normal, attention, reduction;
  static CellPools Full();  ///< A-H, the six attention cells, I-P
};

/// Uniform: each position draws from its type's pool.
std::string SampleGenome(const CellPools& pools, std::mt19937_64* rng);

struct SearchConfig {
  std::vector<std::string> data;
  SplitSpec split;                ///< its test fold validates the candidates
  int iterations = 100;           ///< first-stage candidates
  int second_iterations = -1;     ///< in the pruned space; -1 = iterations / 2
  double proxy_fraction = 0.1;
  int proxy_epochs = 10;
  int proxy_size = 224;           ///< network input side for the proxy (the same 224 px region, resized)
  int val_limit = 100;            ///< validation images per candidate (the first of the split)
  int batch = 16;
  double lr = 1e-3;
  std::uint64_t seed = 0;
  int workers = 1;
  std::string out_dir;
  bool resume = false;
  int top_k = 50;                 ///< effectiveness among the best K (fewer when fewer ran)
  int keep_normal = 4, keep_attention = 3, keep_reduction = 4;
  int final_top = 5;              ///< retrained in full
  int final_epochs = 10;
  std::string reference = "B,H,SE,L,A,H,SE,K";  ///< also retrained for comparison (empty: none)
  double latency_weight = 0.0;    ///< score = accuracy - weight x latency [ms] - param weight x params [M]
  double param_weight = 0.0;
  bool progress = true;
  /// Several cooperating processes (MPI ranks, each a worker): rank r evaluates the candidates
  /// with index % ranks == r; `barrier` waits for all ranks; only rank 0 writes the tables and
  /// retrains the finalists. With ranks > 1, `workers` is ignored.
  int rank = 0, ranks = 1;
  std::function<void()> barrier;
};

struct Candidate {
  int stage = 1, index = 0;
  std::string genome;
  std::int64_t params = 0;
  double latency_ms = 0.0;  ///< 1x4x224x224 forward, one thread (a timing: not reproducible)
  double accuracy = 0.0;    ///< proxy validation accuracy
  double iou = 0.0;         ///< proxy mean IoU of the top prediction: breaks ties in accuracy
  double loss = -1.0;       ///< the proxy's last training epoch's mean loss; -1: not recorded
  double score = 0.0;       ///< accuracy minus the hardware penalties
  std::uint64_t seed = 0;
  double seconds = 0.0;
};

/// The pruned space: per type, the cells most frequent among `top` over that type's positions.
CellPools PrunedPools(const std::vector<Candidate>& top, const SearchConfig& config);

struct SearchResult {
  std::vector<Candidate> candidates;  ///< both stages, in (stage, index) order
  CellPools pruned;
  std::vector<Candidate> final;       ///< retrained in full, best first (the reference has stage 0)
};

/// Runs (or resumes) the search and writes into out_dir: search_log.jsonl, effectiveness.md/.csv
/// (model/search_effectiveness.h),
/// pruned_space.json, final.md/.csv, accuracy_vs_params.png.
SearchResult RunSearch(const SearchConfig& config);

}  // namespace nasgrasp
