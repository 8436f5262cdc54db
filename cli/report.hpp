// What `featc run` prints: the --json document (the machine interface that
// tests and tools rely on) and the human table.
#pragma once

#include <string>

#include "cli/pipeline.hpp"

namespace featc::cli {

enum class View { Design, Analysis };

std::string jsonReport(const Evaluation& evaluation, View view);
std::string textReport(const Evaluation& evaluation, View view);

// Diagnostics as `file:line:col: severity: message` with the source line and a caret.
std::string formatDiagnostics(const Diagnostics& diagnostics);

}  // namespace featc::cli
