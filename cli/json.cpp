#include "cli/json.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "base/number.hpp"
#include "cli/mesh_report.hpp"

namespace featc::cli {

using nlohmann::ordered_json;

ordered_json jsonNumber(double v) {
  double rounded = std::strtod(formatNumber(v, 12).c_str(), nullptr);
  if (rounded == 0) return 0;
  if (std::abs(rounded) < 1e15 && rounded == std::floor(rounded)) return static_cast<std::int64_t>(rounded);
  return rounded;
}

ordered_json diagnosticsJson(const Diagnostics& diagnostics) {
  ordered_json list = ordered_json::array();
  for (const Diagnostic& d : diagnostics.all()) {
    ordered_json j;
    j["severity"] = severityName(d.severity);
    j["code"] = d.code;
    j["file"] = d.range.path();
    j["line"] = d.range.begin.line;
    j["col"] = d.range.begin.col;
    j["message"] = d.message;
    if (!d.notes.empty()) {
      ordered_json notes = ordered_json::array();
      for (const auto& n : d.notes)
        notes.push_back(
            {{"file", n.range.path()}, {"line", n.range.begin.line}, {"col", n.range.begin.col}, {"message", n.message}});
      j["notes"] = notes;
    }
    list.push_back(j);
  }
  return list;
}

ordered_json errorJson(const std::string& code, const std::string& message, const std::string& hint) {
  ordered_json j{{"code", code}, {"message", message}};
  if (!hint.empty()) j["hint"] = hint;
  return j;
}

ordered_json errorJson(const mesh::MeshFailure& failure) {
  return errorJson(std::string(toString(failure.code)), failure.message, hintFor(failure));
}

}  // namespace featc::cli
