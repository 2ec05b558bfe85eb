// The command line's conventions (app/main.cc): exit codes 0 ok, 1 a check failed, 2 bad input,
// parse errors included; --version; progress as plain lines when stderr is not a terminal, and
// none with --quiet.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::RunNasgrasp;

TEST(MainTest, ParseErrorsExitTwo) {
  for (const char* args : {"run --bogus", "frobnicate", "", "run", "search --iterations many --data x --out y",
                           "dataset generate --out /tmp/x --scenes"}) {
    const CommandOutput out = RunNasgrasp(args);
    EXPECT_EQ(out.exit_code, 2) << "nasgrasp " << args << "\n" << out.text;
    EXPECT_FALSE(out.text.empty()) << args;
  }
  const CommandOutput bogus = RunNasgrasp(std::string("run ") + NASGRASP_SOURCE_ROOT + "/experiments/targets.yaml --bogus");
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_THAT(bogus.text, HasSubstr("--bogus"));
}

TEST(MainTest, HelpAndVersionExitZero) {
  const CommandOutput help = RunNasgrasp("--help");
  EXPECT_EQ(help.exit_code, 0) << help.text;
  EXPECT_THAT(help.text, HasSubstr("--quiet"));
  const CommandOutput sub_help = RunNasgrasp("search --help");
  EXPECT_EQ(sub_help.exit_code, 0);
  EXPECT_THAT(sub_help.text, HasSubstr("--iterations"));
  const CommandOutput version = RunNasgrasp("--version");
  EXPECT_EQ(version.exit_code, 0) << version.text;
  EXPECT_THAT(version.text, ::testing::MatchesRegex("nasgrasp [0-9]+\\.[0-9]+\\.[0-9]+ \\(physics_version [0-9]+, "
                                                    "look_version [0-9]+\\)\n"));
}

// A run whose stderr goes to a file: a few plain progress lines, no carriage returns; none quiet.
TEST(MainTest, RedirectedProgressIsPlainLinesAndQuietHasNone) {
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_main_progress_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "exp.yaml") << "name: progress_check\nseed: 4\ndetector: {baseline: antipodal}\n"
                                  << "objects:\n  - {name: box, poses: random, count: 20}\n"
                                  << "outputs: {strips: none}\n";
  const CommandOutput run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "a").string() +
                                        " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  EXPECT_EQ(run.text.find('\r'), std::string::npos);
  const auto progress_lines = std::count(run.text.begin(), run.text.end(), '\n');
  EXPECT_THAT(run.text, HasSubstr("trials 20/20"));
  EXPECT_LE(progress_lines, 20) << run.text;  // about one a tenth, plus the summary

  const CommandOutput quiet = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "b").string() +
                                          " --jobs 2 --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.text;
  EXPECT_THAT(quiet.text, ::testing::Not(HasSubstr("trials/s")));
  EXPECT_THAT(quiet.text, HasSubstr("progress_check: "));  // the result is still printed
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
