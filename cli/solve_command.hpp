// `featc run FILE --view analysis --mesh [--solve]` (docs/cli.md, docs/solve.md):
// the analysis view's mesh as a CalculiX deck, and with --solve the run of
// `ccx` on it, the results per feature and a VTU of them.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "session/evaluation.hpp"

namespace featc::cli {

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
