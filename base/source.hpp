// The project-wide vocabulary for talking about source text: files, locations
// and ranges. Diagnostics point into them (base/diagnostics.hpp).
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

}  // namespace featc
