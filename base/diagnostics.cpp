#include "base/diagnostics.hpp"

#include <algorithm>
#include <tuple>

namespace featc {

std::string_view severityName(Severity severity) {
  switch (severity) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

namespace {

constexpr std::size_t kExcerptWidth = 160;  // longer lines are shown around the range

// The source line and a caret line under `range`; tabs are copied so the
// caret lines up however the terminal expands them, other control bytes are
// shown as '?' so that a binary file cannot garble the terminal, and a long
// line is cut to the part around the range.
std::string sourceExcerpt(const SourceRange& range) {
  if (!range.file || range.begin.line == 0) return {};
  std::string_view line = range.file->lineText(range.begin.line);
  std::size_t first = std::max<std::uint32_t>(range.begin.col, 1) - 1;  // 0-based
  std::size_t last = range.end.line == range.begin.line && range.end.col > range.begin.col
                         ? std::min<std::size_t>(range.end.col, line.size()) - 1
                         : first;
  std::size_t from = first > kExcerptWidth / 2 ? first - kExcerptWidth / 2 : 0;
  std::string shown, caret;
  if (from > 0) {
    shown = "...";
    caret = "   ";
  }
  for (std::size_t c = from; c < line.size() && c < from + kExcerptWidth; ++c) {
    unsigned char byte = static_cast<unsigned char>(line[c]);
    shown += byte == '\t' || (byte >= 0x20 && byte != 0x7F) ? line[c] : '?';
    if (c < first) caret += byte == '\t' ? '\t' : ' ';
  }
  caret += '^';
  if (last > first) caret.append(std::min(last, from + kExcerptWidth) - first, '~');
  return "  " + shown + "\n  " + caret + "\n";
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

std::string formatDiagnostics(const Diagnostics& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics.all()) text += formatDiagnostic(d);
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

void Diagnostics::appendAsWarnings(const Diagnostics& other, const std::string& prefix) {
  for (Diagnostic d : other.items_) {
    if (d.severity == Severity::Error) d.message = prefix + d.message;
    d.severity = Severity::Warning;
    items_.push_back(std::move(d));
  }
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
