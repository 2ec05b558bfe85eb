// `nasgrasp search`: the architecture search (model/architecture_search.h).

#include <iostream>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "model/architecture_search.h"

namespace nasgrasp::app {
namespace {

struct SearchFlags {
  SearchConfig config;
  std::string split = "image:5:0";
};

}  // namespace

void RegisterSearchCommand(CLI::App* app) {
  auto f = std::make_shared<SearchFlags>();
  auto& c = f->config;
  auto* cmd = app->add_subcommand("search", "Random architecture search with a cheap proxy");
  cmd->add_option("--data", c.data, "Datasets: cornell:DIR, jacquard:DIR, sim:DIR")->required();
  cmd->add_option("--split", f->split, "MODE:FOLDS:FOLD; its fold validates")->capture_default_str();
  cmd->add_option("--iterations", c.iterations, "First-stage candidates")->capture_default_str();
  cmd->add_option("--second-iterations", c.second_iterations, "Candidates in the pruned space (-1: half)")
      ->capture_default_str();
  cmd->add_option("--proxy-fraction", c.proxy_fraction, "Fraction of the training data per candidate")
      ->capture_default_str();
  cmd->add_option("--proxy-epochs", c.proxy_epochs)->capture_default_str();
  cmd->add_option("--proxy-size", c.proxy_size, "Network input side for the proxy: the 224 px region is resized to it")
      ->capture_default_str();
  cmd->add_option("--val-limit", c.val_limit, "Validation images per candidate")->capture_default_str();
  cmd->add_option("--batch", c.batch)->capture_default_str();
  cmd->add_option("--lr", c.lr, "Adam learning rate of every proxy training")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", c.seed)->capture_default_str();
  cmd->add_option("--workers", c.workers, "Worker processes (one thread each)")->capture_default_str();
  cmd->add_option("--top-k", c.top_k, "Effectiveness among the best K")->capture_default_str();
  cmd->add_option("--final-top", c.final_top, "Structures retrained in full")->capture_default_str();
  cmd->add_option("--final-epochs", c.final_epochs)->capture_default_str();
  cmd->add_option("--reference", c.reference, "A genome retrained with the finalists for comparison ('' = none)")
      ->capture_default_str();
  cmd->add_option("--latency-weight", c.latency_weight, "Score penalty per ms of latency")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--param-weight", c.param_weight, "Score penalty per million parameters")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", c.out_dir, "Search folder")->required();
  cmd->add_flag("--resume", c.resume, "Continue a killed search");
  cmd->callback([f] {
    f->config.split = SplitSpec::Parse(f->split);
    const MpiRanks& mpi = CurrentMpiRanks();
    if (mpi.active()) {
      f->config.rank = mpi.rank;
      f->config.ranks = mpi.size;
      f->config.barrier = MpiBarrier;
    }
    const SearchResult r = RunSearch(f->config);
    if (mpi.rank != 0) return;
    std::cout << r.candidates.size() << " candidates; pruned space: normal";
    for (const auto& x : r.pruned.normal) std::cout << " " << x;
    std::cout << ", attention";
    for (const auto& x : r.pruned.attention) std::cout << " " << x;
    std::cout << ", reduction";
    for (const auto& x : r.pruned.reduction) std::cout << " " << x;
    std::cout << "\n";
    if (!r.final.empty()) {
      const Candidate& best = r.final.front();
      std::cout << "best after full training: " << best.genome << (best.stage == 0 ? " (the reference)" : "")
                << " (accuracy " << best.accuracy << ")\n";
    }
    std::cout << "tables: " << f->config.out_dir << "/effectiveness.md, final.md; plot: accuracy_vs_params.png\n";
  });
}

}  // namespace nasgrasp::app
