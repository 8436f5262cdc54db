// The REPL's commands read at a terminal with GNU readline: line editing, a
// history kept across sessions, Tab completion, and a Ctrl-C that cancels
// the line being typed (or a running command that asks) instead of ending
// the process. Readline's types stay in cli/terminal_reader.cpp.
#pragma once

#include <csignal>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace featc::cli {

// The words that may complete the word being typed, given the line before
// it; nullopt for file names.
using Completer = std::function<std::optional<std::vector<std::string>>(const std::string& before)>;

// ~/.featc_history, beside the user's other readline histories
// (~/.bash_history, ~/.python_history); none without HOME.
std::optional<std::string> historyFile();

class TerminalReader {
 public:
  enum class Read {
    Line,
    Cancelled,  // Ctrl-C: the line typed so far is dropped
    End,        // Ctrl-D on an empty line, or the terminal closed
  };

  // Reads the history from `history` and appends every command to it;
  // historyProblem() says why it cannot be kept, when it cannot.
  TerminalReader(std::optional<std::string> history, Completer completer);
  ~TerminalReader();
  TerminalReader(const TerminalReader&) = delete;
  TerminalReader& operator=(const TerminalReader&) = delete;

  // A command, kept in the history.
  Read next(const std::string& prompt, std::string& line);
  // A yes/no question; "no" unless the answer starts with y (Ctrl-C and
  // Ctrl-D are a no).
  bool confirm(const std::string& question);
  const std::optional<std::string>& historyProblem() const { return historyProblem_; }

  // Whether Ctrl-C was pressed since the last line was read: a running
  // command that can stop asks it.
  static bool interrupted();

 private:
  Read readLine(const std::string& prompt, std::string& line);
  void keepHistoryIn(const std::string& path);

  std::optional<std::string> history_;
  std::optional<std::string> historyProblem_;
  Completer completer_;
  struct sigaction previousInterrupt_ {};
};

}  // namespace featc::cli
