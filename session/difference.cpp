#include "session/difference.hpp"

namespace featc::session {

ScriptDifference differenceOf(std::shared_ptr<const SourceFile> original, std::shared_ptr<const SourceFile> modified,
                              kernel::Alignment alignment) {
  ScriptDifference d;
  d.original = evaluateScript(std::move(original), {.overrides = {}, .buildGeometry = false});
  d.modified = evaluateScript(std::move(modified), {.overrides = {}, .buildGeometry = false});
  d.diagnostics.append(diagnosticsOf(d.original, View::Design));
  d.diagnostics.append(diagnosticsOf(d.modified, View::Design));
  if (d.diagnostics.hasErrors()) return d;
  if (d.original.model.units != d.modified.model.units) {
    d.problem = "the scripts are in different units (" + std::string(kernel::unitsName(d.original.model.units)) +
                " and " + std::string(kernel::unitsName(d.modified.model.units)) + "); features cannot be compared";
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
