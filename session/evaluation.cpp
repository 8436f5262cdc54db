#include "session/evaluation.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grammar/parse.hpp"

namespace featc::session {

namespace {

// Model and placement, then abstractions and adjustments; stops at the first
// stage with errors.
void deriveViews(Evaluation& e, const EvaluationOptions& options) {
  auto built = kernel::buildModel(e.script, options.overrides);
  e.model = std::move(built.model);
  e.designDiagnostics.append(built.diagnostics);
  if (e.designDiagnostics.hasErrors()) return;

  auto placed = kernel::solvePlacement(e.model);
  e.placement = std::move(placed.placement);
  e.designDiagnostics.append(placed.diagnostics);
  if (e.designDiagnostics.hasErrors()) return;
  e.placed = true;

  e.abstraction = views::chooseAbstractions(e.model);
  e.analysisDiagnostics.append(e.abstraction.diagnostics);
  if (e.analysisDiagnostics.hasErrors()) return;

  auto analysis = views::deriveAnalysisView(e.model, e.placement, e.abstraction);
  e.analysisDiagnostics.append(analysis.diagnostics);
  if (e.analysisDiagnostics.hasErrors()) return;
  e.analysis = std::move(analysis.view);

  auto features = views::resolveAnalysisFeatures(e.model, e.analysis);
  e.analysisDiagnostics.append(features.diagnostics);
  if (e.analysisDiagnostics.hasErrors()) return;
  e.analysisFeatures = std::move(features.features);
  e.analysed = true;
}

void finish(Evaluation& e, const EvaluationOptions& options) {
  if (e.placed && options.buildGeometry) buildDesignGeometry(e);
}

}  // namespace

std::optional<std::shared_ptr<const SourceFile>> readScriptFile(const std::string& path,
                                                                std::string& error) {
  std::error_code code;
  if (std::filesystem::is_directory(path, code)) {
    error = "cannot read '" + path + "': it is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in) {
    error = "cannot read '" + path + "': " + std::strerror(errno);
    return std::nullopt;
  }
  return std::make_shared<const SourceFile>(SourceFile{path, text.str()});
}

Evaluation evaluateScript(std::shared_ptr<const SourceFile> source,
                          const EvaluationOptions& options) {
  Evaluation e;
  e.source = source;
  auto parsed = grammar::parseScript(source);
  e.script = std::move(parsed.script);
  e.designDiagnostics.append(parsed.diagnostics);
  e.parsed = !e.designDiagnostics.hasErrors();
  if (e.parsed) deriveViews(e, options);
  finish(e, options);
  return e;
}

Evaluation evaluateParsed(const grammar::Script& script, const EvaluationOptions& options) {
  Evaluation e;
  e.source = script.source;
  e.script = script;
  e.parsed = true;
  deriveViews(e, options);
  finish(e, options);
  return e;
}

Diagnostics diagnosticsOf(const Evaluation& e, View view) {
  Diagnostics diagnostics = e.designDiagnostics;
  if (view == View::Analysis)
    diagnostics.append(e.analysisDiagnostics);
  else
    diagnostics.appendAsWarnings(e.analysisDiagnostics, "the analysis view cannot be derived: ");
  diagnostics.sortByLocation();
  return diagnostics;
}

void buildDesignGeometry(Evaluation& e) {
  if (e.design) return;
  auto solid = kernel::buildDesignSolid(e.model, e.placement);
  e.designDiagnostics.append(solid.diagnostics);
  e.design = std::move(solid.solid);
}

std::vector<kernel::AnalysisPiece> analysisPieces(const Evaluation& e) {
  std::vector<kernel::AnalysisPiece> pieces;
  for (std::uint32_t i = 0; i < e.model.features.size(); ++i) {
    const auto& a = e.analysis.features[i];
    using Dimension = kernel::AnalysisPiece::Dimension;
    Dimension dimension = Dimension::Solid;
    switch (a.abstraction.kind) {
      case views::Abstraction::Omitted: continue;
      case views::Abstraction::Plate: dimension = Dimension::Face; break;
      case views::Abstraction::Beam: dimension = Dimension::Edge; break;
      case views::Abstraction::Solid: break;
    }
    pieces.push_back({kernel::FeatureId{i}, dimension, a.local});
  }
  return pieces;
}

void buildAnalysisGeometry(Evaluation& e) {
  if (e.analysisShape || !e.analysed) return;
  auto shape = kernel::buildAnalysisBrep(e.model, e.placement, analysisPieces(e));
  e.analysisDiagnostics.append(shape.diagnostics);
  e.analysisShape = std::move(shape.solid);
}

const kernel::Solid* viewShape(Evaluation& e, View view) {
  if (view == View::Design) {
    buildDesignGeometry(e);
    return e.design ? &*e.design : nullptr;
  }
  buildAnalysisGeometry(e);
  return e.analysisShape ? &*e.analysisShape : nullptr;
}

std::optional<std::string> exportView(Evaluation& e, View view, const std::string& path) {
  auto format = kernel::exportFormatFor(path);
  if (!format) return "unknown format of '" + path + "' (use .step, .stl or .brep)";
  const kernel::Solid* shape = viewShape(e, view);
  if (!shape) return "the " + std::string(view == View::Design ? "design" : "analysis") +
                     " geometry could not be built";
  return kernel::exportSolid(*shape, path, *format, e.model.units);
}

std::optional<std::string> exportOmissions(const Evaluation& e, View view, const std::string& path) {
  if (view != View::Analysis || kernel::exportFormatFor(path) != kernel::ExportFormat::Stl) return std::nullopt;
  std::string beams;
  for (std::size_t i = 0; i < e.analysis.features.size(); ++i)
    if (e.analysis.features[i].abstraction.kind == views::Abstraction::Beam)
      beams += (beams.empty() ? "'" : ", '") + e.model.features[i].name + "'";
  if (beams.empty()) return std::nullopt;
  return "an STL holds surfaces only: the beams " + beams + " are not in '" + path + "'";
}

}  // namespace featc::session
