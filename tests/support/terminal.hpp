// Test helper: featc run in a pseudo-terminal, as a person at a terminal
// runs it: keys typed in, what it draws read back. Readline, Ctrl-C and
// Ctrl-D behave there as they do for a person, not as through a pipe.
#pragma once

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

namespace featc::test {

class Terminal {
 public:
  // Runs FEATC_BINARY with `args` in the source directory, HOME set to
  // `home` (the history file's place) and no ~/.inputrc of the user's.
  Terminal(const std::vector<std::string>& args, const std::string& home) {
    winsize size{};
    size.ws_row = 40;
    size.ws_col = 200;  // no line wraps in what is read back
    pid_ = forkpty(&fd_, nullptr, nullptr, &size);
    if (pid_ == 0) {
      ::setenv("HOME", home.c_str(), 1);
      ::setenv("INPUTRC", "/dev/null", 1);
      ::setenv("TERM", "dumb", 1);
      if (::chdir(FEATC_SOURCE_DIR) != 0) ::_exit(127);
      std::vector<char*> argv{const_cast<char*>(FEATC_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(FEATC_BINARY, argv.data());
      ::_exit(127);
    }
  }
  ~Terminal() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  void type(const std::string& keys) {
    for (std::size_t done = 0; done < keys.size();) {
      ssize_t n = ::write(fd_, keys.data() + done, keys.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

  // Reads until `text` appears after what earlier waits found; false when
  // it has not within `seconds` or featc ended first.
  bool waitFor(const std::string& text, double seconds = 120) {
    auto deadline = deadlineIn(seconds);
    for (;;) {
      if (auto at = output_.find(text, seen_); at != std::string::npos) {
        seen_ = at + text.size();
        return true;
      }
      if (!readFor(deadline)) return false;
    }
  }

  // The exit code once featc ends (128 + the signal that ended it, as a
  // shell says), -1 when it has not within `seconds`.
  int exitCode(double seconds = 120) {
    auto deadline = deadlineIn(seconds);
    while (readFor(deadline)) {
    }
    int status = 0;
    for (;;) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) return -1;
      ::usleep(10000);
    }
    exited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  // Everything featc drew so far.
  const std::string& output() const { return output_; }

 private:
  static std::chrono::steady_clock::time_point deadlineIn(double seconds) {
    return std::chrono::steady_clock::now() +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }

  // One read of what featc drew; false at the deadline or once it closed
  // the terminal.
  bool readFor(std::chrono::steady_clock::time_point deadline) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd ready{fd_, POLLIN, 0};
    if (::poll(&ready, 1, static_cast<int>(left.count())) <= 0) return false;
    char buffer[4096];
    ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) return false;  // EIO: featc has ended
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  std::string output_;
  std::size_t seen_ = 0;
};

}  // namespace featc::test
