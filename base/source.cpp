#include "base/source.hpp"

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

}  // namespace featc
