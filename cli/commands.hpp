// The featc command line. Exit codes: 0 success (warnings allowed), 1 errors
// in the script, 2 bad command-line usage.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"

namespace featc::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitScriptError = 1;
inline constexpr int kExitUsage = 2;

// A bad command line: printed with the command's usage, exit code 2.
struct UsageError {
  std::string message;
};

enum class View;  // cli/pipeline.hpp

// The view a --view value names; UsageError for any other word.
View viewNamed(const std::string& name);

// A script named on the command line; UsageError when it cannot be read.
std::shared_ptr<const SourceFile> readScriptArgument(const std::string& path);

// args excludes the program name.
int runFeatc(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace featc::cli
