// One script evaluated into its views (docs/architecture.md): text -> AST ->
// model -> placement -> abstractions and adjustments (analysis view) ->
// design and analysis BReps, built on demand. Each stage runs only when the
// ones before it had no errors, so that one mistake is reported once.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grammar/ast.hpp"
#include "kernel/analysis_brep.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"
#include "views/abstraction.hpp"
#include "views/analysis_features.hpp"
#include "views/analysis_view.hpp"

namespace featc::session {

enum class View { Design, Analysis };

struct EvaluationOptions {
  std::vector<kernel::Override> overrides;  // --set NAME=VALUE
  bool buildGeometry = true;                     // false for `featc check`
};

struct Evaluation {
  std::shared_ptr<const SourceFile> source;
  grammar::Script script;
  kernel::Model model;
  kernel::Placement placement;
  views::AbstractionResult abstraction;
  views::AnalysisView analysis;         // abstractions with their adjustments
  views::AnalysisFeatures analysisFeatures;  // materials, supports, loads
  std::optional<kernel::Solid> design;  // the design BRep, when built
  std::optional<kernel::Solid> analysisShape;  // plates, beams and solids, when built
  // Of every stage that ran: syntax, model, placement and the design BRep;
  // then abstractions, adjustments, analysis features and the analysis shape.
  Diagnostics designDiagnostics;
  Diagnostics analysisDiagnostics;
  bool parsed = false;                  // the script has no syntax errors
  bool placed = false;                  // model and placement are complete
  bool analysed = false;                // the analysis view is complete
};

// What a user of `view` is told, sorted by location. The design view is
// shown even when the analysis view cannot be derived (conflicting
// adjustments, say), so for it the analysis stages' errors are warnings.
Diagnostics diagnosticsOf(const Evaluation& evaluation, View view);

// A script file's text; nullopt with `error` set when it cannot be read (a
// missing file, a directory, no permission).
std::optional<std::shared_ptr<const SourceFile>> readScriptFile(const std::string& path,
                                                                std::string& error);

Evaluation evaluateScript(std::shared_ptr<const SourceFile> source,
                          const EvaluationOptions& options);

// The same from an already parsed script (without syntax errors), as the
// REPL re-derives both views after every edit.
Evaluation evaluateParsed(const grammar::Script& script, const EvaluationOptions& options);

// Builds the design BRep of an evaluation that has none yet.
void buildDesignGeometry(Evaluation& evaluation);
// The analysis view's features as pieces of its shape, in declaration order
// (omitted features left out), of an evaluation whose analysis view is complete.
std::vector<kernel::AnalysisPiece> analysisPieces(const Evaluation& evaluation);
// Builds the analysis view's shape (kernel/analysis_brep.hpp) of an
// evaluation whose analysis view is complete and has none yet.
void buildAnalysisGeometry(Evaluation& evaluation);

// The BRep of a view, built if needed; null when it could not be built (the
// reasons are in the evaluation's diagnostics).
const kernel::Solid* viewShape(Evaluation& evaluation, View view);

// Writes a view's BRep as STEP, STL or BREP (by the extension of `path`);
// an error message on failure.
std::optional<std::string> exportView(Evaluation& evaluation, View view, const std::string& path);

// What an export of `view` to `path` leaves out that the view has: an STL
// holds surfaces only, so the beams of an analysis view are not in it.
// Empty when nothing is left out.
std::optional<std::string> exportOmissions(const Evaluation& evaluation, View view, const std::string& path);

}  // namespace featc::session
