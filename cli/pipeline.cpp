#include "cli/pipeline.hpp"

#include "grammar/parse.hpp"

namespace featc::cli {

namespace {

// Model, placement, abstractions and adjustments; stops at the first stage
// with errors.
void deriveViews(Evaluation& e, const PipelineOptions& options) {
  auto built = kernel::buildModel(e.script, options.overrides);
  e.model = std::move(built.model);
  e.diagnostics.append(built.diagnostics);
  if (e.diagnostics.hasErrors()) return;

  auto placed = kernel::solvePlacement(e.model);
  e.placement = std::move(placed.placement);
  e.diagnostics.append(placed.diagnostics);
  if (e.diagnostics.hasErrors()) return;
  e.placed = true;

  e.abstraction = views::chooseAbstractions(e.model);
  e.diagnostics.append(e.abstraction.diagnostics);
  if (e.diagnostics.hasErrors()) return;

  auto analysis = views::deriveAnalysisView(e.model, e.placement, e.abstraction);
  e.diagnostics.append(analysis.diagnostics);
  if (e.diagnostics.hasErrors()) return;
  e.analysis = std::move(analysis.view);
  e.analysed = true;
}

void finish(Evaluation& e, const PipelineOptions& options) {
  if (e.analysed && options.buildGeometry) buildDesignGeometry(e);
  e.diagnostics.sortByLocation();
}

}  // namespace

Evaluation evaluateScript(std::shared_ptr<const SourceFile> source,
                          const PipelineOptions& options) {
  Evaluation e;
  e.source = source;
  auto parsed = grammar::parseScript(source);
  e.script = std::move(parsed.script);
  e.diagnostics.append(parsed.diagnostics);
  if (!e.diagnostics.hasErrors()) deriveViews(e, options);
  finish(e, options);
  return e;
}

Evaluation evaluateParsed(const grammar::Script& script, const PipelineOptions& options) {
  Evaluation e;
  e.source = script.source;
  e.script = script;
  deriveViews(e, options);
  finish(e, options);
  return e;
}

void buildDesignGeometry(Evaluation& e) {
  if (e.design) return;
  auto solid = kernel::buildDesignSolid(e.model, e.placement);
  e.diagnostics.append(solid.diagnostics);
  e.design = std::move(solid.solid);
}

}  // namespace featc::cli
