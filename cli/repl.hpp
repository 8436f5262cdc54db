// `featc repl FILE`: edit a script's parameters in either view, one command
// a line (LANGUAGE.md 5.3, thesis 8.3).
#pragma once

#include <iosfwd>
#include <string>

namespace featc::cli {

// Runs the session until `quit` or the end of the input. On a terminal
// (`interactive`) lines are read with line editing and history, and quitting
// with unsaved edits asks first; otherwise lines come from `in` as they are,
// so that scripts and tests can drive it. Returns the process exit code.
int runRepl(const std::string& path, std::istream& in, std::ostream& out, std::ostream& err,
            bool interactive);

}  // namespace featc::cli
