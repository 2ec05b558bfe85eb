#pragma once
// An exclusive advisory lock on a folder (flock on a lock file inside it), held for the lifetime of
// the object and dropped by the kernel when the process dies, so a killed run never leaves a
// stale lock behind.

#include <string>

namespace nasgrasp {

class FolderLock {
 public:
  /// Locks `dir` (which must exist) through `dir`/`name`.
  /// @throws std::runtime_error naming the folder when another process holds the lock.
  FolderLock(const std::string& dir, const std::string& name = ".lock");
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace nasgrasp
