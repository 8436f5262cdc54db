// Test helper: the real featc executable run in a directory, as a user runs
// it, so that exit codes, signals and hangs are what a shell sees.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace featc::test {

struct ProcessOutput {
  int code;          // the exit code; 124 when it ran out of time, -1 when a signal killed it
  std::string text;  // standard output and standard error, interleaved
};

// `featc ARGS` in `dir` with standard input from `inputFile` (or nothing)
// and `environment` (NAME=VALUE words) added, stopped after `seconds`.
inline ProcessOutput runFeatcProcess(const std::filesystem::path& dir, const std::string& args,
                                     const std::string& inputFile = "", const std::string& environment = "",
                                     int seconds = 300) {
  std::string command = "cd '" + dir.string() + "' && " + environment + " timeout " + std::to_string(seconds) +
                        " '" FEATC_BINARY "' " +
                        args + " < " + (inputFile.empty() ? std::string("/dev/null") : "'" + inputFile + "'") +
                        " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string text;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

}  // namespace featc::test
