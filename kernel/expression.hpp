// Arithmetic of LANGUAGE.md section 2: operators, functions (angles in
// degrees) and references resolved by the caller.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "grammar/ast.hpp"
#include "base/diagnostics.hpp"

namespace featc::kernel {

// Gives the value of a Param or FeatureParam reference, or nullopt when it has
// none; the resolver reports its own errors.
using ReferenceResolver = std::function<std::optional<double>(const grammar::Expr& reference)>;

// nullopt when the expression has no value; every problem not caused by a
// reference (division by zero, unknown function, ...) is reported at its
// sub-expression.
std::optional<double> evaluateExpression(const grammar::Expr& expr,
                                         const ReferenceResolver& resolve,
                                         Diagnostics& diagnostics);

}  // namespace featc::kernel
