#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace featc {

namespace {

namespace fs = std::filesystem;

// The file a path names after its symlinks: a write through a link replaces
// the file it points at, and the link stays.
fs::path realTarget(fs::path path) {
  for (int hops = 0; hops < 40 && fs::is_symlink(path); ++hops) {
    fs::path next = fs::read_symlink(path);
    path = next.is_absolute() ? next : path.parent_path() / next;
  }
  return path;
}

// Flushes a written file to the disk, so that the rename publishes complete
// contents even if the machine stops right after it.
std::optional<std::string> syncFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return std::strerror(errno);
  bool synced = ::fsync(fd) == 0;
  int error = errno;
  ::close(fd);
  if (!synced) return std::strerror(error);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> writeThroughTemporary(
    const std::string& path, const std::function<std::optional<std::string>(const std::string&)>& write) {
  fs::path target = realTarget(path);
  // Through a link, the file written is named too.
  std::string named = "'" + path + "'" + (target != fs::path(path) ? " (a link to '" + target.string() + "')" : "");
  auto cannot = [&](const std::string& why) { return "cannot write " + named + ": " + why; };
  struct stat existing {};
  bool exists = ::stat(target.c_str(), &existing) == 0;
  // A file without write permission is kept as it is, whoever runs featc.
  if (exists && (existing.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0) return cannot("it is read-only");
  std::string temporary = target.string() + ".tmp-" + std::to_string(::getpid());
  std::optional<std::string> failure = write(temporary);
  if (!failure && exists) {
    // The file keeps its mode and, where featc may set it, its owner.
    if (::chmod(temporary.c_str(), existing.st_mode & 07777) != 0) failure = std::strerror(errno);
    if (!failure && ::chown(temporary.c_str(), existing.st_uid, existing.st_gid) != 0 && errno != EPERM)
      failure = std::strerror(errno);
  }
  if (!failure) failure = syncFile(temporary);
  if (!failure && std::rename(temporary.c_str(), target.c_str()) != 0) failure = std::strerror(errno);
  if (!failure) return std::nullopt;
  std::error_code ignored;
  fs::remove(temporary, ignored);
  return cannot(*failure);
}

std::optional<std::string> writeAtomically(const std::string& path,
                                           const std::function<void(std::ostream&)>& write) {
  return writeThroughTemporary(path, [&](const std::string& temporary) -> std::optional<std::string> {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) return std::strerror(errno);
    out.precision(17);
    write(out);
    out.close();
    if (!out) return "the write failed";
    return std::nullopt;
  });
}

}  // namespace featc
