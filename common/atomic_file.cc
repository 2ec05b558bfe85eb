#include "common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// fsync by path: the data is on disk before the rename makes it visible.
bool SyncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

// A failed write's message, with the space left where it wrote (a full disk is the usual cause).
std::string WriteFailure(const fs::path& dir) {
  std::error_code ec;
  const fs::space_info space = fs::space(dir.empty() ? fs::path(".") : dir, ec);
  if (ec) return "write failed";
  return "write failed (" + std::to_string(space.available / 1024) + " KiB free on its filesystem)";
}

}  // namespace

void WriteAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write) {
  const fs::path target(path);
  // The process id in the temporary name: two workers writing the same file (a dataset's shared
  // object meshes) must not write into each other's temporary.
  const fs::path tmp = target.parent_path() / (".tmp_" + std::to_string(::getpid()) + "_" + target.filename().string());
  std::string error;
  try {
    if (!write(tmp.string())) error = WriteFailure(target.parent_path());
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::error_code ec;
  if (error.empty() && (!fs::exists(tmp, ec) || !SyncFile(tmp.string()))) error = WriteFailure(target.parent_path());
  if (error.empty()) {
    fs::rename(tmp, target, ec);
    if (ec) error = "cannot rename into place: " + ec.message();
  }
  if (!error.empty()) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": " + error);
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  WriteAtomically(path, [&](const std::string& tmp) {
    std::ofstream file(tmp, std::ios::binary);
    file << text;
    file.flush();
    return static_cast<bool>(file);
  });
}

void AppendDurably(std::FILE* file, const std::string& line, const std::string& what) {
  const bool ok = std::fputs(line.c_str(), file) >= 0 && std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
  if (!ok) throw std::runtime_error(what + ": cannot append (" + std::strerror(errno) + ")");
}

std::string ReadWholeFile(const std::string& path) {
  if (!fs::exists(path)) return "";
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot read");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

void ForEachCompleteLine(const std::string& path, const std::function<void(const std::string&, int)>& f) {
  const std::string text = ReadWholeFile(path);
  std::size_t start = 0;
  int line_number = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a line cut off by a kill
    ++line_number;
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (!line.empty()) f(line, line_number);
  }
}

void ForEachLogRecord(const std::string& dir, const std::string& log_name, const std::function<void(const std::string&)>& f) {
  auto read = [&](const fs::path& path) {
    ForEachCompleteLine(path.string(), [&](const std::string& line, int number) {
      try {
        f(line);
      } catch (const std::exception& e) {
        throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": malformed record: " + e.what());
      }
    });
  };
  const fs::path root(dir);
  if (fs::exists(root / log_name)) read(root / log_name);
  if (fs::is_directory(root / "parts")) {
    std::vector<fs::path> parts;
    for (const auto& e : fs::directory_iterator(root / "parts")) parts.push_back(e.path());
    std::sort(parts.begin(), parts.end());  // one order whatever the file system lists
    for (const auto& p : parts) read(p);
  }
}

}  // namespace nasgrasp
