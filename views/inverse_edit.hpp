// Edits in the analysis view (LANGUAGE.md 5.3): find the design value whose
// analysis value (design value plus adjustments, re-derived for every
// trial) is the one asked for.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "kernel/model.hpp"
#include "views/analysis_view.hpp"

namespace featc::views {

// The value an argument of a feature has in the analysis view: its adjusted
// extent, or for a dropped dimension (a plate's thickness, a beam's
// cross-section) the design value, which the analysis keeps as an input.
double analysisValue(const kernel::Feature& feature, const AnalysisFeature& analysis,
                     const std::string& arg);

struct InverseProblem {
  // The analysis value for design value x; nullopt where x gives no valid
  // design or analysis view (a non-positive size, a conflict).
  std::function<std::optional<double>(double x)> analysisValueAt;
  double start = 0;   // the current design value
  double target = 0;  // the analysis value asked for
};

struct InverseSolution {
  enum class Method { Exact, Optimiser };
  std::optional<double> x;  // the design value; empty when none was found
  Method method = Method::Exact;
  int evaluations = 0;  // derivations of the analysis view
  std::string failure;  // why there is no x
};

// Exact where the analysis value is linear in x around the start (the usual
// case: adjustments are offsets or multiples of half a thickness), otherwise
// nlopt's BOBYQA on the squared residual.
InverseSolution solveInverse(const InverseProblem& problem);

}  // namespace featc::views
