// Test helper: a fresh directory under the system's temporary directory,
// removed afterwards.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace featc::test {

struct TempDir {
  std::filesystem::path path;

  explicit TempDir(const std::string& prefix) {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path))
      names.push_back(entry.path().filename().string());
    return names;
  }
};

// This test process's own scratch directory: CTest runs test cases in
// parallel processes, and a shared file name lets one case's output change
// another's input.
inline const TempDir& processScratch() {
  static const TempDir dir("featc_test");
  return dir;
}

}  // namespace featc::test
