#include "grammar/source.hpp"

#include <algorithm>
#include <tuple>

namespace featc {

std::string_view SourceFile::lineText(std::uint32_t line) const {
  std::size_t start = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t stop = text.find('\n', start);
  std::string_view result(text);
  result = result.substr(start, stop == std::string::npos ? std::string::npos : stop - start);
  if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
  return result;
}

std::string formatLocation(const SourceRange& range) {
  return range.path() + ":" + std::to_string(range.begin.line) + ":" +
         std::to_string(range.begin.col);
}

std::string_view severityName(Severity severity) {
  switch (severity) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

namespace {

// The source line and a caret line under `range`; tabs are copied so the
// caret lines up however the terminal expands them.
std::string sourceExcerpt(const SourceRange& range) {
  if (!range.file || range.begin.line == 0) return {};
  std::string_view line = range.file->lineText(range.begin.line);
  std::string caret;
  std::uint32_t first = std::max<std::uint32_t>(range.begin.col, 1);
  for (std::uint32_t c = 1; c < first; ++c)
    caret += (c - 1 < line.size() && line[c - 1] == '\t') ? '\t' : ' ';
  caret += '^';
  if (range.end.line == range.begin.line && range.end.col > first) {
    std::uint32_t last = std::min<std::uint32_t>(range.end.col, line.size());
    if (last > first) caret.append(last - first, '~');
  }
  return "  " + std::string(line) + "\n  " + caret + "\n";
}

std::string formatOne(Severity severity, const SourceRange& range, const std::string& message) {
  std::string text = formatLocation(range) + ": " + std::string(severityName(severity)) + ": " +
                     message + "\n";
  return text + sourceExcerpt(range);
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& diagnostic) {
  std::string text = formatOne(diagnostic.severity, diagnostic.range, diagnostic.message);
  for (const auto& note : diagnostic.notes) text += formatOne(Severity::Note, note.range, note.message);
  return text;
}

Diagnostic& Diagnostics::error(std::string code, SourceRange range, std::string message) {
  items_.push_back({Severity::Error, std::move(code), std::move(range), std::move(message), {}});
  return items_.back();
}

Diagnostic& Diagnostics::warning(std::string code, SourceRange range, std::string message) {
  items_.push_back({Severity::Warning, std::move(code), std::move(range), std::move(message), {}});
  return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void Diagnostics::sortByLocation() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tuple(a.range.path(), a.range.begin.line, a.range.begin.col) <
           std::tuple(b.range.path(), b.range.begin.line, b.range.begin.col);
  });
}

bool Diagnostics::hasErrors() const {
  return std::any_of(items_.begin(), items_.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace featc
