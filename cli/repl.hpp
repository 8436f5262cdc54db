// `featc repl FILE`: edit a script's parameters in either view, one command
// a line (LANGUAGE.md 5.3, thesis 8.3).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "session/session.hpp"

namespace featc::cli {

// How the REPL words what the session did.
// An edit that was not made: its problem, then the script's diagnostics.
std::string rejectionText(const session::EditOutcome& outcome);
// "analysis F.A = V by D = X (exact, N derivations)".
std::string analysisEditText(const std::string& target, double value, const session::AnalysisSolution& solution);
// One line per change, or "no changes".
std::string changesText(const std::vector<session::Change>& changes);
// The edits an undo or redo changed: undone "t = 25 (now 20)", redone
// "t = 25 (was 20)".
std::string stepsText(const std::vector<session::Step>& steps, bool undone);
// Why save refused to write over the script.
std::string conflictText(const session::SaveConflict& conflict);
// What reload re-applied, and each edit it did not with the reason.
std::string reloadText(const std::string& script, const session::ReloadOutcome& outcome);
// A mesh's or remesh's report, or why it made none.
std::string meshOutcomeText(const session::MeshOutcome& outcome, const std::string& script);

// Runs the session until `quit` or the end of the input. On a terminal
// (`interactive`) lines are read with line editing, a history kept across
// sessions and completion; quitting with unsaved edits asks first (Ctrl-D
// too), and Ctrl-C cancels a line or a mesh. Otherwise lines come from `in`
// as they are, so that scripts and tests can drive it, and quitting with
// unsaved edits fails unless it is `quit!`. Returns the process exit code.
int runRepl(const std::string& path, std::istream& in, std::ostream& out, std::ostream& err,
            bool interactive);

}  // namespace featc::cli
