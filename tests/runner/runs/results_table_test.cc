// The README's results table (runner/runs/results_table.h): one row per baseline and detector, most
// successes first; the block between the markers read and replaced; a file that is not a run
// summary and a document without the markers named.

#include "runner/runs/results_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

fs::path Folder() {
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_results_table_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* kSummary = R"({"name": "targets", "per_detector": {
  "a": {"successes": 7, "trials": 10, "ci95": [0.397, 0.892], "failures": {"missed": 1, "collision": 2}},
  "b": {"successes": 9, "trials": 10, "ci95": [0.596, 0.982], "failures": {}}}})";

TEST(ResultsTable, OneRowPerBaselineAndDetectorMostSuccessesFirst) {
  const fs::path dir = Folder();
  std::ofstream(dir / "t.json") << kSummary;
  std::ofstream(dir / "notes.md") << "not a baseline";
  EXPECT_EQ(ResultsTable(dir.string()),
            "| baseline | experiment | detector | succeeded | 95 % CI | failures |\n|---|---|---|---|---|---|\n"
            "| `t.json` | targets | b | 9/10 | 59.6-98.2 % | - |\n"
            "| `t.json` | targets | a | 7/10 | 39.7-89.2 % | collision 2, missed 1 |\n");
  fs::remove_all(dir);
}

TEST(ResultsTable, TheDocumentsBlockIsReadAndReplaced) {
  const std::string doc = std::string("# R\n\n") + kResultsTableBegin + "\nold\n" + kResultsTableEnd + "\nafter\n";
  EXPECT_EQ(TableInDocument(doc, "R.md"), "old\n");
  const std::string updated = WithTable(doc, "R.md", "new\n");
  EXPECT_EQ(TableInDocument(updated, "R.md"), "new\n");
  EXPECT_THAT(updated, HasSubstr("\nafter\n"));
  EXPECT_THAT(ErrorOf([] { TableInDocument("# no table\n", "R.md"); }), HasSubstr("R.md: no results table"));
}

TEST(ResultsTable, AFileThatIsNotASummaryIsNamed) {
  const fs::path dir = Folder();
  std::ofstream(dir / "broken.json") << R"({"name": "x"})";
  EXPECT_THAT(ErrorOf([&] { ResultsTable(dir.string()); }), HasSubstr("broken.json: not a run summary"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
