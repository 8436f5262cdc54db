// Test helper: featc's command line run in-process.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace featc::test {

struct Run {
  int code;
  std::string out, err;
};

inline Run runCli(std::vector<std::string> args) {
  std::ostringstream out, err;
  int code = cli::runFeatc(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace featc::test
