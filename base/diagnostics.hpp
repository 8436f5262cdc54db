// What every module reports a user's problem with: a diagnostic with its
// severity, a stable code, the range of source text it points at, the message
// and notes. Library code collects them; only cli/ prints.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/source.hpp"

namespace featc {

enum class Severity { Note, Warning, Error };
std::string_view severityName(Severity severity);

struct DiagnosticNote {
  SourceRange range;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;  // stable kebab-case identifier, e.g. "syntax", "unknown-param"
  SourceRange range;
  std::string message;
  std::vector<DiagnosticNote> notes;
};

// "file:line:col: error: message", the source line and a caret under the
// range, then each note the same way.
std::string formatDiagnostic(const Diagnostic& diagnostic);

class Diagnostics;
// Each of them as formatDiagnostic writes it, in order.
std::string formatDiagnostics(const Diagnostics& diagnostics);

// The diagnostics of one stage. Library code collects them; only cli/ prints.
class Diagnostics {
 public:
  Diagnostic& error(std::string code, SourceRange range, std::string message);
  Diagnostic& warning(std::string code, SourceRange range, std::string message);
  void append(const Diagnostics& other);
  // `other`'s errors as warnings, their messages after `prefix`: for a
  // problem that stops one command but not this one.
  void appendAsWarnings(const Diagnostics& other, const std::string& prefix);
  // Orders by file, line and column, keeping the order of equal locations,
  // so that a user reads the problems from the top of the script down.
  void sortByLocation();

  bool hasErrors() const;
  const std::vector<Diagnostic>& all() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace featc
