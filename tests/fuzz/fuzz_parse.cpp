// libFuzzer target: any bytes given to parseScript and parseExpression must
// come back as an AST and diagnostics, never as a crash, a hang, a leak or an
// exception. Broken invariants trap, so that libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "grammar/parse.hpp"

namespace {

// Every diagnostic points at a 1-based place in its source, formats, and is
// not an internal error (an exception the parser caught).
void checkDiagnostics(const featc::Diagnostics& diagnostics,
                      const std::shared_ptr<const featc::SourceFile>& source) {
  for (const featc::Diagnostic& diagnostic : diagnostics.all()) {
    const featc::SourceRange& range = diagnostic.range;
    if (diagnostic.code == "internal-error" || range.file != source || range.begin.line == 0 ||
        range.begin.col == 0 || range.end.line < range.begin.line)
      __builtin_trap();
    if (featc::formatDiagnostic(diagnostic).empty()) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto source = std::make_shared<const featc::SourceFile>(
      featc::SourceFile{"fuzz.feat", std::string(reinterpret_cast<const char*>(data), size)});

  featc::grammar::ParseResult script = featc::grammar::parseScript(source);
  checkDiagnostics(script.diagnostics, source);

  featc::grammar::ExprParseResult expression = featc::grammar::parseExpression(source);
  checkDiagnostics(expression.diagnostics, source);
  if ((expression.expr == nullptr) != expression.diagnostics.hasErrors()) __builtin_trap();
  return 0;
}
