#include "cli/terminal_reader.hpp"

#include <fcntl.h>
#include <sys/select.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace featc::cli {

namespace {

constexpr int kHistoryLines = 1000;

// Words end at blanks and at the operators of an expression, so that
// `set t = W*2` completes W. A minus is no break: file names and flags
// hold one.
char kWordBreaks[] = " \t\n=+*/^(),";

volatile std::sig_atomic_t gInterrupted = 0;

void onInterrupt(int) { gInterrupted = 1; }

// Readline's callbacks are plain functions: what they fill in and use.
struct PendingLine {
  bool done = false, end = false;
  std::string text;
};
PendingLine* gPending = nullptr;
const Completer* gCompleter = nullptr;
std::vector<std::string> gCandidates;

void onLine(char* raw) {
  gPending->done = true;
  gPending->end = raw == nullptr;
  if (raw) gPending->text = raw;
  std::free(raw);
  // Removed before readline would draw the prompt again for the next line.
  rl_callback_handler_remove();
}

char* nextCandidate(const char* text, int state) {
  static std::size_t next = 0;
  if (state == 0) next = 0;
  std::string_view prefix(text);
  while (next < gCandidates.size()) {
    const std::string& candidate = gCandidates[next++];
    if (candidate.starts_with(prefix)) return strdup(candidate.c_str());
  }
  return nullptr;
}

char** complete(const char* text, int start, int) {
  auto words = (*gCompleter)(std::string(rl_line_buffer, static_cast<std::size_t>(start)));
  if (!words) return nullptr;  // readline completes a file name
  rl_attempted_completion_over = 1;
  gCandidates = std::move(*words);
  return rl_completion_matches(text, nextCandidate);
}

// Ctrl-C while a line is typed: readline forgets the line and gives the
// terminal back; the next prompt starts on a fresh line.
void cancelLine() {
  rl_free_line_state();
  rl_callback_sigcleanup();
  rl_replace_line("", 1);
  rl_callback_handler_remove();
  std::fputs("\n", stdout);
  std::fflush(stdout);
}

}  // namespace

std::optional<std::string> historyFile() {
  const char* home = std::getenv("HOME");
  if (!home || !*home) return std::nullopt;
  return std::string(home) + "/.featc_history";
}

TerminalReader::TerminalReader(std::optional<std::string> history, Completer completer)
    : completer_(std::move(completer)) {
  // Our handler, not readline's: readline's ends the process once the line
  // is cleaned up. Without SA_RESTART the wait for a key returns.
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInterrupt_);
  rl_catch_signals = 0;
  rl_readline_name = "featc";  // for $if featc in ~/.inputrc
  rl_attempted_completion_function = complete;
  rl_completer_word_break_characters = kWordBreaks;
  gCompleter = &completer_;
  stifle_history(kHistoryLines);
  if (history) keepHistoryIn(*history);
}

TerminalReader::~TerminalReader() {
  if (history_) history_truncate_file(history_->c_str(), kHistoryLines);
  sigaction(SIGINT, &previousInterrupt_, nullptr);
  gCompleter = nullptr;
}

// append_history writes only to a file that exists: it is made here, for
// the user alone (commands name files and values).
void TerminalReader::keepHistoryIn(const std::string& path) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
  if (fd < 0) {
    historyProblem_ = "the command history cannot be kept in '" + path + "': " + std::strerror(errno);
    return;
  }
  ::close(fd);
  history_ = path;
  read_history(path.c_str());
}

bool TerminalReader::interrupted() { return gInterrupted != 0; }

// SIGINT is held back while readline handles a key and let through only
// while the loop waits for the next one (pselect), so that a Ctrl-C never
// arrives just before the wait and leaves it waiting.
TerminalReader::Read TerminalReader::readLine(const std::string& prompt, std::string& line) {
  sigset_t interrupt, waiting;
  sigemptyset(&interrupt);
  sigaddset(&interrupt, SIGINT);
  sigprocmask(SIG_BLOCK, &interrupt, &waiting);
  sigdelset(&waiting, SIGINT);
  PendingLine pending;
  gPending = &pending;
  gInterrupted = 0;
  rl_callback_handler_install(prompt.c_str(), onLine);
  bool cancelled = false;
  while (!pending.done && !cancelled) {
    fd_set keys;
    FD_ZERO(&keys);
    FD_SET(STDIN_FILENO, &keys);
    int ready = ::pselect(STDIN_FILENO + 1, &keys, nullptr, nullptr, nullptr, &waiting);
    if (gInterrupted) {
      cancelLine();
      cancelled = true;
    } else if (ready > 0) {
      rl_callback_read_char();
    } else if (ready < 0 && errno != EINTR) {
      rl_callback_handler_remove();
      pending.done = pending.end = true;
    }
  }
  gPending = nullptr;
  gInterrupted = 0;
  sigprocmask(SIG_UNBLOCK, &interrupt, nullptr);
  if (cancelled) return Read::Cancelled;
  if (pending.end) return Read::End;
  line = std::move(pending.text);
  return Read::Line;
}

TerminalReader::Read TerminalReader::next(const std::string& prompt, std::string& line) {
  Read read = readLine(prompt, line);
  if (read != Read::Line || line.find_first_not_of(" \t") == std::string::npos) return read;
  add_history(line.c_str());
  if (history_) append_history(1, history_->c_str());
  return read;
}

bool TerminalReader::confirm(const std::string& question) {
  std::string answer;
  return readLine(question + " [y/N] ", answer) == Read::Line && !answer.empty() &&
         (answer[0] == 'y' || answer[0] == 'Y');
}

}  // namespace featc::cli
