// `nasgrasp proxy-study`: does a cheap proxy rank architectures as the reference budget does
// (model/proxy_study.h, model/proxy_validation.h)?

#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "common/atomic_file.h"
#include "model/proxy_study.h"

namespace nasgrasp::app {
namespace {

struct ProxyStudyFlags {
  ProxyStudyConfig config;
  std::string split = "object:5:0";
  std::vector<std::string> budgets;
};

}  // namespace

void RegisterProxyStudyCommand(CLI::App* app) {
  auto f = std::make_shared<ProxyStudyFlags>();
  auto& c = f->config;
  auto* cmd = app->add_subcommand("proxy-study", "Rank correlation of search proxies against a reference training");
  cmd->add_option("--data", c.data, "Datasets: cornell:DIR, jacquard:DIR, sim:DIR")->required();
  cmd->add_option("--split", f->split, "MODE:FOLDS:FOLD; its fold validates")->capture_default_str();
  cmd->add_option("--archs", c.archs, "Uniformly drawn architectures, after the reference genome")->capture_default_str();
  cmd->add_option("--reference-genome", c.reference_genome, "Architecture 0")->capture_default_str();
  cmd->add_option("--genome", c.genomes, "Architectures 1.. before the uniform draws (repeat; ablations)");
  cmd->add_option("--budget", f->budgets,
                  "NAME:fraction=F,epochs=E,size=S[,decay][,archs=N][,seeds=K][,seed_archs=M] (repeat)")
      ->required();
  cmd->add_option("--reference", c.reference, "The budget whose ranking is the truth")->capture_default_str();
  cmd->add_option("--val-limit", c.val_limit, "Validation images (the first of the fold)")->capture_default_str();
  cmd->add_option("--batch", c.batch)->capture_default_str();
  cmd->add_option("--lr", c.lr, "Adam learning rate of every training")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--zero-cost-batch", c.zero_cost_batch, "Training images the zero-cost scores see")
      ->capture_default_str();
  cmd->add_option("--seed", c.seed)->capture_default_str();
  cmd->add_option("--workers", c.workers, "Worker processes (one thread each)")->capture_default_str();
  cmd->add_option("--out", c.out_dir, "Study folder")->required();
  cmd->add_flag("--resume", c.resume, "Continue (or grow) a study in --out");
  cmd->callback([f] {
    f->config.split = SplitSpec::Parse(f->split);
    for (const auto& b : f->budgets) f->config.budgets.push_back(ProxyBudget::Parse(b));
    const MpiRanks& mpi = CurrentMpiRanks();
    if (mpi.active()) {
      f->config.rank = mpi.rank;
      f->config.ranks = mpi.size;
      f->config.barrier = MpiBarrier;
    }
    const auto records = RunProxyStudy(f->config);
    if (mpi.rank != 0) return;
    std::cout << records.size() << " jobs in " << f->config.out_dir << "/study_log.jsonl\n";
    // The table as written, so that what the terminal shows is what the folder holds.
    const std::string table = f->config.out_dir + "/proxy_validation.md";
    if (std::filesystem::exists(table)) {
      std::cout << ReadWholeFile(table) << "tables: " << table << "; plot: proxy_vs_reference.png\n";
    } else {
      std::cout << "no proxy table yet: the reference budget " << f->config.reference
                << " needs records of at least 3 architectures\n";
    }
  });
}

}  // namespace nasgrasp::app
