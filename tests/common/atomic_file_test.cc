// The append-only logs of resumable jobs (common/atomic_file.h): a line cut off by a kill is not
// read, a log and its ranks' parts are read in one order, and a bad record names its file and line.

#include "common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "parts");
  return dir;
}

TEST(AtomicFileTest, ALogAndItsPartsAreReadWholeLinesOnlyInOneOrder) {
  const fs::path dir = FreshDir("log_records");
  WriteFileAtomically((dir / "log.jsonl").string(), "a\n\nb\ncut off by a kill");
  WriteFileAtomically((dir / "parts" / "r1.jsonl").string(), "d\n");
  WriteFileAtomically((dir / "parts" / "r0.jsonl").string(), "c\n");
  std::vector<std::string> lines;
  ForEachLogRecord(dir.string(), "log.jsonl", [&](const std::string& line) { lines.push_back(line); });
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "b", "c", "d"}));
  // Without the log or the parts folder there is nothing to read, and no error.
  lines.clear();
  ForEachLogRecord((dir / "parts").string(), "log.jsonl", [&](const std::string& line) { lines.push_back(line); });
  EXPECT_EQ(lines, (std::vector<std::string>{}));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, ABadRecordNamesItsFileAndLine) {
  const fs::path dir = FreshDir("bad_record");
  WriteFileAtomically((dir / "log.jsonl").string(), "good\n");
  WriteFileAtomically((dir / "parts" / "r0.jsonl").string(), "good\ngood\nbad\n");
  std::string message;
  try {
    ForEachLogRecord(dir.string(), "log.jsonl", [](const std::string& line) {
      if (line != "good") throw std::invalid_argument("not good");
    });
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, (dir / "parts" / "r0.jsonl").string() + ":3: malformed record: not good");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
