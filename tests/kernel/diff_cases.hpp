// The .feat pairs of tests/diff_cases, built to a placed model.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/support/script.hpp"

namespace featc::test {

inline std::string caseText(const std::string& file) {
  std::ifstream in(std::string(FEATC_SOURCE_DIR) + "/tests/diff_cases/" + file);
  if (!in) throw std::runtime_error("missing test case " + file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A placed model of tests/diff_cases/FILE; throws when it has errors.
inline Built caseModel(const std::string& file) {
  Built b = build(caseText(file));
  if (!b.placed) throw std::runtime_error(file + " does not place");
  return b;
}

}  // namespace featc::test
