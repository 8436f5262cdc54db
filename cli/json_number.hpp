// How every --json document of featc writes a number (private to cli/).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "base/number.hpp"

namespace featc::cli {

// Numbers as a person would write them: 12 significant digits (no binary
// noise like 0.30000000000000004), integers without a fraction, no -0.
inline nlohmann::ordered_json jsonNumber(double v) {
  double rounded = std::strtod(formatNumber(v, 12).c_str(), nullptr);
  if (rounded == 0) return 0;
  if (std::abs(rounded) < 1e15 && rounded == std::floor(rounded))
    return static_cast<std::int64_t>(rounded);
  return rounded;
}

}  // namespace featc::cli
