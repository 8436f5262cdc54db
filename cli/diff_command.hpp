// `featc diff ORIGINAL.feat MODIFIED.feat [--align origin|centre] [--json] [-o DIFF.vtu]`:
// the feature difference of two scripts (thesis chapter 5) and the combined
// modified model (6.2). Exit codes as in commands.hpp.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace featc::cli {

// args excludes the program name and "diff".
int runDiff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace featc::cli
