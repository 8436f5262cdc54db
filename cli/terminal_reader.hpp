// The REPL's commands read at a terminal with GNU readline: line editing,
// and a Ctrl-C that cancels the line being typed (or a running command that
// asks) instead of ending the process. Readline's types stay in
// cli/terminal_reader.cpp.
#pragma once

#include <csignal>
#include <string>

namespace featc::cli {

class TerminalReader {
 public:
  enum class Read {
    Line,
    Cancelled,  // Ctrl-C: the line typed so far is dropped
    End,        // Ctrl-D on an empty line, or the terminal closed
  };

  TerminalReader();
  ~TerminalReader();
  TerminalReader(const TerminalReader&) = delete;
  TerminalReader& operator=(const TerminalReader&) = delete;

  // A command, kept in the session's history (the up arrow).
  Read next(const std::string& prompt, std::string& line);
  // A yes/no question; "no" unless the answer starts with y (Ctrl-C and
  // Ctrl-D are a no).
  bool confirm(const std::string& question);

  // Whether Ctrl-C was pressed since the last line was read: a running
  // command that can stop asks it.
  static bool interrupted();

 private:
  Read readLine(const std::string& prompt, std::string& line);

  struct sigaction previousInterrupt_ {};
};

}  // namespace featc::cli
