// The project-wide vocabulary for talking about source text: files, locations,
// ranges and the diagnostics that point into them. It lives in grammar/ because
// the grammar is the lowest module; every other module reports through it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace featc {

// A script, a `--set` value or a REPL line: anything a range can point into.
struct SourceFile {
  std::string path;  // as the user named it, e.g. "examples/bed.feat" or "<command line>"
  std::string text;

  // The text of 1-based line `line`, without its line break ("" past the end).
  std::string_view lineText(std::uint32_t line) const;
};

struct SourceLoc {
  std::uint32_t line = 0, col = 0;  // 1-based, always; col counts bytes
};

struct SourceRange {
  std::shared_ptr<const SourceFile> file;
  SourceLoc begin, end;  // end is inclusive: the last character of the range

  std::string path() const { return file ? file->path : std::string("<unknown>"); }
};

// "bed.feat:13:1": how a range is named in messages, notes and --json.
std::string formatLocation(const SourceRange& range);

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

// The diagnostics of one stage. Library code collects them; only cli/ prints.
class Diagnostics {
 public:
  Diagnostic& error(std::string code, SourceRange range, std::string message);
  Diagnostic& warning(std::string code, SourceRange range, std::string message);
  void append(const Diagnostics& other);
  // Orders by file, line and column, keeping the order of equal locations,
  // so that a user reads the problems from the top of the script down.
  void sortByLocation();

  bool hasErrors() const;
  const std::vector<Diagnostic>& all() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace featc
