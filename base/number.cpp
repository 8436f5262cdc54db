#include "base/number.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace featc {

std::string formatNumber(double value, int significantDigits) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value == 0 ? 0.0 : value);
  return buffer;
}

std::string countInWords(double count) {
  if (!std::isfinite(count)) return "10^308 or more";
  if (count >= 1e15) return "10^" + std::to_string(static_cast<int>(std::floor(std::log10(count))));
  if (count >= 1e12) return formatNumber(count / 1e12, 3) + " trillion";
  if (count >= 1e9) return formatNumber(count / 1e9, 3) + " billion";
  if (count >= 1e6) return formatNumber(count / 1e6, 3) + " million";
  std::string digits = std::to_string(static_cast<long long>(std::llround(count)));
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<std::size_t>(i), ",");
  return digits;
}

}  // namespace featc
