// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "railnoise/core/error.hpp"

namespace railnoise::output {

namespace fs = std::filesystem;

namespace {

struct Held {
  int fd = -1;
  int users = 0;
};

// The locks this process holds, by lock-file path.
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, Held>& registry() {
  static std::map<std::string, Held> r;
  return r;
}

std::string lock_path_of(const std::string& folder) {
  fs::path p = fs::absolute(fs::path(folder)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return (p.parent_path() / fmt::format(".{}.lock", p.filename().string())).string();
}

std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("unknown");
}

// Opens and locks the file; -1 if another process holds it (its pid in *holder). The lock is
// taken again if the file was removed and re-created by another process meanwhile (its inode is
// no longer the path's), so that two processes never both believe they hold it.
int acquire(const std::string& path, const std::string& folder, std::string* holder) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the results folder's parent: {}", folder, ec.message()));
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw IoError(fmt::format("{}: cannot create the lock file {}: {}", folder, path, std::strerror(errno)));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      *holder = holder_of(fd);
      close(fd);
      return -1;
    }
    struct stat by_fd {}, by_path {};
    if (fstat(fd, &by_fd) == 0 && stat(path.c_str(), &by_path) == 0 && by_fd.st_ino == by_path.st_ino) {
      const std::string pid = std::to_string(getpid());
      if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) < 0) {
        // The pid is only for the message of another process; the lock itself holds.
      }
      return fd;
    }
    close(fd);
  }
  throw IoError(fmt::format("{}: the lock file {} keeps changing: is another program removing it?", folder, path));
}

}  // namespace

FolderLock::FolderLock(const std::string& folder) : path_(lock_path_of(folder)) {
  std::lock_guard<std::mutex> guard(registry_mutex());
  auto& held = registry()[path_];
  if (held.users == 0) {
    std::string holder;
    held.fd = acquire(path_, folder, &holder);
    if (held.fd < 0) {
      registry().erase(path_);
      throw IoError(fmt::format("{}: another railnoise run (process {}) is writing this results folder; wait for it "
                                "to finish or give another folder (--out)", folder, holder));
    }
  }
  ++held.users;
}

FolderLock::~FolderLock() {
  std::lock_guard<std::mutex> guard(registry_mutex());
  auto it = registry().find(path_);
  if (it == registry().end() || --it->second.users > 0) return;
  unlink(path_.c_str());  // while still locked: a process waiting on the old inode re-checks it
  close(it->second.fd);
  registry().erase(it);
}

}  // namespace railnoise::output
