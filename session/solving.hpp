// Solving an evaluated script's analysis view with CalculiX
// (docs/solve.md): its mesh made quadratic, the deck written, and on
// request ccx run on it, its results read back per feature and written as
// a VTU. Each step's failure stops the chain; the outcome says which.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "mesh/mixed_mesher.hpp"
#include "session/evaluation.hpp"
#include "solve/deck.hpp"
#include "solve/results.hpp"
#include "solve/run.hpp"

namespace featc::session {

struct SolveRequest {
  std::filesystem::path deck;  // the .inp; ccx writes its results beside it
  std::filesystem::path vtu;   // the results' VTU
  bool solve = false;          // run the solver, else only write the deck
  std::string executable = "ccx";
};

struct SolveOutcome {
  std::optional<Diagnostic> refusal;           // the view cannot be meshed (a limitation of the model)
  Diagnostics missing;                         // a material, support or load the deck needs: nothing meshed
  mesh::MixedMeshResult mesh;                  // the view's mesh, or its failure
  std::optional<solve::QuadraticMesh> quadratic;
  Diagnostics deckDiagnostics;                 // errors at the directives the deck could not honour
  std::optional<std::string> deckWriteProblem;
  std::optional<solve::CalculixRun> run;       // when asked to solve
  std::optional<std::string> frdProblem;       // its results could not be read
  std::vector<solve::FeatureResult> results;   // per feature, when solved
  std::optional<std::string> vtuProblem;       // the results' VTU could not be written
};

// The default deck of a script: STEM.ccx/STEM.inp beside it.
std::filesystem::path defaultDeckPath(const Evaluation& evaluation);

// What a solve of an evaluation whose analysis view is complete lacks
// (solve::missingForSolve): errors for `--mesh` and `--solve`, warnings for
// `featc check`.
Diagnostics missingForSolve(const Evaluation& evaluation);

// Of an evaluation whose analysis view is complete, at the script's `mesh
// size` or `mesh nodes` (else the mesher's defaults); nothing is meshed when
// the deck would lack a material, a support or a load.
SolveOutcome meshAndSolve(Evaluation& evaluation, const SolveRequest& request);

}  // namespace featc::session
