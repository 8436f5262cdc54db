#include "base/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace featc {

std::optional<std::string> writeThroughTemporary(
    const std::string& path, const std::function<std::optional<std::string>(const std::string&)>& write) {
  std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  std::optional<std::string> failure = write(temporary);
  if (!failure && std::rename(temporary.c_str(), path.c_str()) != 0) failure = std::strerror(errno);
  if (!failure) return std::nullopt;
  std::error_code ignored;
  std::filesystem::remove(temporary, ignored);
  return "cannot write '" + path + "': " + *failure;
}

std::optional<std::string> writeAtomically(const std::string& path,
                                           const std::function<void(std::ostream&)>& write) {
  return writeThroughTemporary(path, [&](const std::string& temporary) -> std::optional<std::string> {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) return std::strerror(errno);
    out.precision(17);
    write(out);
    out.flush();
    if (!out) return "the write failed";
    return std::nullopt;
  });
}

}  // namespace featc
