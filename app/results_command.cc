// `nasgrasp results-table`: the README's results table from the shipped baselines
// (runner/runs/results_table.h); --check exits 1 when a document's copy differs, --update rewrites it.

#include <iostream>

#include "app/commands.h"
#include "common/atomic_file.h"
#include "runner/runs/results_table.h"

namespace nasgrasp::app {

void RegisterResultsCommand(CLI::App* app) {
  auto results = std::make_shared<std::string>("results");
  auto check = std::make_shared<std::string>();
  auto update = std::make_shared<std::string>();
  auto* cmd = app->add_subcommand("results-table", "The table of shipped results, made from results/*.json");
  cmd->add_option("--results", *results, "Folder of baselines (summary.json files)")->capture_default_str();
  auto* check_opt = cmd->add_option("--check", *check, "Exit 1 when this document's table differs (README.md)");
  cmd->add_option("--update", *update, "Rewrite this document's table")->excludes(check_opt);
  cmd->callback([results, check, update] {
    const std::string table = ResultsTable(*results);
    if (!update->empty()) {
      WriteFileAtomically(*update, WithTable(ReadWholeFile(*update), *update, table));
      std::cout << *update << ": results table updated from " << *results << "/\n";
    } else if (!check->empty()) {
      if (TableInDocument(ReadWholeFile(*check), *check) == table) {
        std::cout << *check << ": the results table matches " << *results << "/\n";
        return;
      }
      std::cout << *check << ": the results table differs from " << *results << "/; the table they give:\n"
                << table << "(nasgrasp results-table --update " << *check << " writes it)\n";
      ExitCode() = 1;
    } else {
      std::cout << table;
    }
  });
}

}  // namespace nasgrasp::app
