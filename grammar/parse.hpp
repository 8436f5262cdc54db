// Text to AST. Syntax errors are diagnostics, all of them in one run; the AST
// holds every statement that parsed.
#pragma once

#include <memory>

#include "grammar/ast.hpp"
#include "base/diagnostics.hpp"

namespace featc::grammar {

struct ParseResult {
  Script script;
  Diagnostics diagnostics;
};

ParseResult parseScript(std::shared_ptr<const SourceFile> source);

struct ExprParseResult {
  ExprPtr expr;  // null when diagnostics has errors
  Diagnostics diagnostics;
};

// One expression filling the whole source, e.g. the value of `--set t=25`.
ExprParseResult parseExpression(std::shared_ptr<const SourceFile> source);

}  // namespace featc::grammar
