#include "session/difference.hpp"

namespace featc::session {

namespace {

// An empty script shares with every other: a model may grow from nothing.
bool shareAFeature(const kernel::Model& a, const kernel::Model& b) {
  if (a.features.empty() || b.features.empty()) return true;
  for (const kernel::Feature& f : a.features)
    if (b.findFeature(f.name)) return true;
  return false;
}

}  // namespace

ScriptDifference differenceOf(std::shared_ptr<const SourceFile> original, std::shared_ptr<const SourceFile> modified,
                              kernel::Alignment alignment) {
  ScriptDifference d;
  d.original = evaluateScript(std::move(original), {.overrides = {}, .buildGeometry = false});
  d.modified = evaluateScript(std::move(modified), {.overrides = {}, .buildGeometry = false});
  d.diagnostics.append(diagnosticsOf(d.original, View::Design));
  d.diagnostics.append(diagnosticsOf(d.modified, View::Design));
  if (d.diagnostics.hasErrors()) return d;
  if (d.original.model.units != d.modified.model.units) {
    d.problem = {"different-units", "the scripts are in different units (" +
                                        std::string(kernel::unitsName(d.original.model.units)) + " and " +
                                        std::string(kernel::unitsName(d.modified.model.units)) +
                                        "); features cannot be compared"};
    return d;
  }
  if (!shareAFeature(d.original.model, d.modified.model)) {
    d.problem = {"unrelated-scripts", "the scripts have no feature name in common, so they are not one model "
                                      "before and after an edit; featc diff compares features by name"};
    return d;
  }
  auto computed = kernel::computeDifference(d.original.model, d.original.placement, d.modified.model,
                                            d.modified.placement, {.alignment = alignment});
  d.diagnostics.append(computed.diagnostics);
  if (!computed.difference) return d;
  auto combined = kernel::combineModified(*computed.difference, d.modified.model, d.modified.placement);
  d.diagnostics.append(combined.diagnostics);
  d.difference = std::move(computed.difference);
  d.combined = std::move(combined.combined);
  return d;
}

std::optional<std::string> writeDifferenceVtu(const ScriptDifference& d, const std::string& path) {
  return kernel::writeDifferenceVtu(*d.difference, d.original.model, d.original.placement, d.modified.model,
                                    d.modified.placement, path);
}

}  // namespace featc::session
