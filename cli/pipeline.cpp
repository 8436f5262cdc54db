#include "cli/pipeline.hpp"

#include "grammar/parse.hpp"

namespace featc::cli {

namespace {

Evaluation runStages(std::shared_ptr<const SourceFile> source, const PipelineOptions& options) {
  Evaluation e;
  e.source = source;
  auto parsed = grammar::parseScript(source);
  e.script = std::move(parsed.script);
  e.diagnostics.append(parsed.diagnostics);
  if (e.diagnostics.hasErrors()) return e;

  auto built = kernel::buildModel(e.script, options.overrides);
  e.model = std::move(built.model);
  e.diagnostics.append(built.diagnostics);
  if (e.diagnostics.hasErrors()) return e;

  auto placed = kernel::solvePlacement(e.model);
  e.placement = std::move(placed.placement);
  e.diagnostics.append(placed.diagnostics);
  if (e.diagnostics.hasErrors()) return e;
  e.placed = true;

  e.abstraction = views::chooseAbstractions(e.model);
  e.diagnostics.append(e.abstraction.diagnostics);
  if (e.diagnostics.hasErrors()) return e;

  auto analysis = views::deriveAnalysisView(e.model, e.placement, e.abstraction);
  e.diagnostics.append(analysis.diagnostics);
  if (e.diagnostics.hasErrors()) return e;
  e.analysis = std::move(analysis.view);
  e.analysed = true;
  if (!options.buildGeometry) return e;

  auto solid = kernel::buildDesignSolid(e.model, e.placement);
  e.diagnostics.append(solid.diagnostics);
  e.design = std::move(solid.solid);
  return e;
}

}  // namespace

Evaluation evaluateScript(std::shared_ptr<const SourceFile> source,
                          const PipelineOptions& options) {
  Evaluation e = runStages(std::move(source), options);
  e.diagnostics.sortByLocation();
  return e;
}

}  // namespace featc::cli
