#include "solve/run.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace featc::solve {

namespace {

std::string trimmed(const std::string& line) {
  std::size_t begin = line.find_first_not_of(' '), end = line.find_last_not_of(' ');
  return begin == std::string::npos ? "" : line.substr(begin, end - begin + 1);
}

// The first *ERROR lines of the solver's output, each with the line after it
// (CalculiX puts the card image or the detail there), and how many more
// there are in `log`; empty when there are none.
std::string errorLines(const std::string& output, const std::filesystem::path& log) {
  constexpr std::size_t kShown = 5;
  std::istringstream in(output);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(trimmed(line));
  std::string found;
  std::size_t count = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("*ERROR", 0) != 0 || ++count > kShown) continue;
    found += lines[i] + "\n";
    if (i + 1 < lines.size() && !lines[i + 1].empty() && lines[i + 1].rfind("*ERROR", 0) != 0)
      found += lines[i + 1] + "\n";
  }
  if (count > kShown)
    found += "(and " + std::to_string(count - kShown) + " more *ERROR lines in " + log.string() + ")\n";
  return found;
}

// The last non-empty lines of the output, when the solver said no *ERROR.
std::string lastLines(const std::string& output, std::size_t count) {
  std::istringstream in(output);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" _*") != std::string::npos) lines.push_back(trimmed(line));
  std::string text;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
    text += lines[i] + "\n";
  return text;
}

// ", its last words:" and the output's last lines, or nothing when it said nothing.
std::string lastWords(const std::string& output) {
  std::string last = lastLines(output, 3);
  return last.empty() ? "" : ", its last words:\n" + last;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Status {
  bool started = false;
  int signal = 0;  // the signal that killed it, 0 when it exited
  int code = 0;    // its exit status
};

// How `executable -i job` ended, run in `directory` with both outputs to `log`.
Status runIn(const std::filesystem::path& directory, const std::string& executable, const std::string& job,
          const std::filesystem::path& log) {
  pid_t child = ::fork();
  if (child < 0) return {};
  if (child == 0) {
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(directory.c_str()) != 0) ::_exit(126);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
    std::vector<char*> argv{const_cast<char*>(executable.c_str()), const_cast<char*>("-i"),
                            const_cast<char*>(job.c_str()), nullptr};
    ::execvp(argv[0], argv.data());
    std::string why = "cannot run '" + executable + "': " + std::strerror(errno) + "\n";
    if (::write(STDERR_FILENO, why.data(), why.size()) < 0) ::_exit(127);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return {};
  if (WIFSIGNALED(status)) return {true, WTERMSIG(status), 0};
  return {true, 0, WEXITSTATUS(status)};
}

}  // namespace

CalculixRun runCalculix(const std::filesystem::path& deck, const std::string& executable) {
  CalculixRun run;
  std::filesystem::path directory = deck.parent_path().empty() ? "." : deck.parent_path();
  std::string job = deck.stem().string();
  run.log = directory / (job + ".log");
  run.frd = directory / (job + ".frd");
  // An earlier run's results must not pass for this run's.
  std::error_code ignored;
  for (const char* results : {".frd", ".dat", ".sta", ".cvg"})
    std::filesystem::remove(directory / (job + results), ignored);

  auto start = std::chrono::steady_clock::now();
  Status status = runIn(directory, executable, job, run.log);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::string output = readText(run.log);
  std::string errors = errorLines(output, run.log);
  if (!status.started) {
    run.message = "cannot start '" + executable + "': " + std::strerror(errno);
  } else if (status.code == 127 && output.rfind("cannot run", 0) == 0) {
    run.message = lastLines(output, 1);
  } else if (status.signal != 0 || status.code != 0) {
    run.message = executable + " failed (" +
                  (status.signal ? "killed by signal " + std::to_string(status.signal) + ", " + ::strsignal(status.signal)
                                 : "exit status " + std::to_string(status.code)) +
                  ")" + (errors.empty() ? lastWords(output) : ":\n" + errors);
  } else if (!errors.empty()) {
    run.message = executable + " reported errors:\n" + errors;
  } else if (!std::filesystem::exists(run.frd)) {
    run.message = executable + " wrote no results (" + run.frd.string() + ")" + lastWords(output);
  }
  while (!run.message.empty() && run.message.back() == '\n') run.message.pop_back();
  run.ok = run.message.empty();
  return run;
}

}  // namespace featc::solve
