// The feature difference of two scripts (thesis chapter 5) and the combined
// modified model (thesis 6.2), as `featc diff` reports them.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "base/diagnostics.hpp"
#include "kernel/difference.hpp"
#include "session/evaluation.hpp"

namespace featc::session {

// Why two valid scripts have no difference: `code` as --json names it.
struct DifferenceRefusal {
  std::string code, message;
};

struct ScriptDifference {
  Evaluation original, modified;
  Diagnostics diagnostics;  // of both scripts and of the difference
  std::optional<DifferenceRefusal> problem;  // why there is no difference besides the diagnostics
  std::optional<kernel::DifferenceModel> difference;
  std::optional<kernel::CombinedModel> combined;
};

// Both scripts evaluated and, when they have no errors, the same units and
// a feature name in common (else they are not one model before and after an
// edit; an empty script has every name in common), their difference with features aligned by `alignment`.
ScriptDifference differenceOf(std::shared_ptr<const SourceFile> original, std::shared_ptr<const SourceFile> modified,
                              kernel::Alignment alignment);

// The difference as a VTU (kernel::writeDifferenceVtu); an error message on failure.
std::optional<std::string> writeDifferenceVtu(const ScriptDifference& d, const std::string& path);

}  // namespace featc::session
