// The featc command line. Exit codes: 0 success (warnings allowed), 1 errors
// in the script, 2 bad command-line usage.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"

namespace featc::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitScriptError = 1;
inline constexpr int kExitUsage = 2;

// A bad command line: printed with the command's usage, exit code 2.
struct UsageError {
  std::string message;
};

// The view a --view value names; UsageError for any other word.
session::View viewNamed(const std::string& name);


// A script named on the command line; UsageError when it cannot be read.
std::shared_ptr<const SourceFile> readScriptArgument(const std::string& path);

// args excludes the program name.
int runFeatc(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The commands, each given its arguments after the command's name; a bad
// command line throws UsageError, which runFeatc reports.
// `featc mesh` (cli/mesh_command.cpp, docs/mesh.md), `featc diff`
// (cli/diff_command.cpp, docs/difference.md).
int runMesh(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runDiff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// `featc run FILE --view analysis --mesh [--solve]` (cli/solve_command.cpp,
// docs/solve.md).
struct SolveArgs {
  bool solve = false;               // --solve: run ccx on the deck
  bool json = false;                // --json: the run document with mesh, solve and results
  std::optional<std::string> deck;  // -o OUT.inp; default FILE-DIR/STEM.ccx/STEM.inp
  std::optional<std::string> vtu;   // -o OUT.vtu; default beside the deck
};

// After `run` evaluated the script without errors: meshes the analysis view,
// writes the deck and, with --solve, solves and reports. The solver is `ccx`,
// or the program named by the environment variable FEATC_CCX.
int meshAnalysisAndSolve(session::Evaluation& evaluation, const SolveArgs& args, std::ostream& out,
                         std::ostream& err);

}  // namespace featc::cli
