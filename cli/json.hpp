// What every --json document of featc shares (private to cli/): how it
// writes a number, a diagnostic and a failure.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "base/diagnostics.hpp"
#include "mesh/failure.hpp"

namespace featc::cli {

// Numbers as a person would write them: 12 significant digits (no binary
// noise like 0.30000000000000004), integers without a fraction, no -0.
nlohmann::ordered_json jsonNumber(double v);

// Each diagnostic with its severity, code, location, message and notes.
nlohmann::ordered_json diagnosticsJson(const Diagnostics& diagnostics);

// A command's failure: {"code", "message"} and a "hint" where there is one.
nlohmann::ordered_json errorJson(const std::string& code, const std::string& message, const std::string& hint = {});
// A mesher's failure, with its code and remedy as the command line words it.
nlohmann::ordered_json errorJson(const mesh::MeshFailure& failure);

}  // namespace featc::cli
