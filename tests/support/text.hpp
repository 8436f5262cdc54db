// Test helpers on script text.
#pragma once

#include <catch2/catch.hpp>

#include <string>

namespace featc::test {

// `text` with `from` replaced by `to`; `from` must be in it.
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace featc::test
