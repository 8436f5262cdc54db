// Test helper: the real featc executable (or another program) run in a
// directory, as a user runs it, so that exit codes, signals and hangs are
// what a shell sees.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace featc::test {

struct ProcessOutput {
  int code;          // the exit code; 124 when it ran out of time, -1 when a signal killed it
  std::string text;  // standard output and (unless dropped) standard error, interleaved
};

struct ProcessOptions {
  std::string inputFile;    // standard input; none: /dev/null
  std::string environment;  // NAME=VALUE words added to featc's environment
  bool withStderr = true;   // false: standard error is dropped, as for a JSON document on stdout
  int seconds = 300;        // then it is stopped
};

// A shell command's exit code and standard output.
inline ProcessOutput runCommand(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string text;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

// `featc ARGS` in `dir`.
inline ProcessOutput runFeatcProcess(const std::filesystem::path& dir, const std::string& args,
                                     const ProcessOptions& o = {}) {
  return runCommand("cd '" + dir.string() + "' && " + o.environment + " timeout " + std::to_string(o.seconds) +
                    " '" FEATC_BINARY "' " + args + " < " +
                    (o.inputFile.empty() ? std::string("/dev/null") : "'" + o.inputFile + "'") +
                    (o.withStderr ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace featc::test
