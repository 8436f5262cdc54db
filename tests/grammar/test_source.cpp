#include <catch2/catch.hpp>

#include "base/diagnostics.hpp"

using namespace featc;

namespace {

Diagnostic errorAt(const std::string& text, std::uint32_t col, std::uint32_t endCol) {
  auto file = std::make_shared<const SourceFile>(SourceFile{"f.feat", text});
  return {Severity::Error, "syntax", {file, {1, col}, {1, endCol}}, "bad", {}};
}

}  // namespace

TEST_CASE("an excerpt shows control bytes as '?'", "[grammar]") {
  CHECK(formatDiagnostic(errorAt("a\x01\x1b[2Jb@", 7, 7)) ==
        "f.feat:1:7: error: bad\n  a??[2Jb@\n        ^\n");
}

TEST_CASE("a long line is shown around the range", "[grammar]") {
  std::string line = std::string(300, 'x') + "@" + std::string(300, 'y');
  std::string text = formatDiagnostic(errorAt(line, 301, 301));
  std::string shown = "  ..." + std::string(80, 'x') + "@" + std::string(79, 'y') + "\n";
  std::string caret = "     " + std::string(80, ' ') + "^\n";
  CHECK(text == "f.feat:1:301: error: bad\n" + shown + caret);
}

TEST_CASE("notes follow their diagnostic, each with its excerpt", "[grammar]") {
  auto d = errorAt("param a = 1;", 7, 7);
  d.notes.push_back({d.range, "first defined here"});
  CHECK(formatDiagnostic(d) ==
        "f.feat:1:7: error: bad\n  param a = 1;\n        ^\n"
        "f.feat:1:7: note: first defined here\n  param a = 1;\n        ^\n");
}
