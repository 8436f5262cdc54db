// Test helper: a feature entity named by a number ("design face 4",
// "model edge 7", "face_17") where the script's name should stand.
#pragma once

#include <optional>
#include <regex>
#include <string>

namespace featc::test {

inline std::optional<std::string> numberedEntity(const std::string& text) {
  static const std::regex numbered(R"(design face [0-9]+|model edge [0-9]+|face_[0-9]+)");
  std::smatch match;
  if (std::regex_search(text, match, numbered)) return match.str();
  return std::nullopt;
}

}  // namespace featc::test
