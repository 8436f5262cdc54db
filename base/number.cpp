#include "base/number.hpp"

#include <cstdio>

namespace featc {

std::string formatNumber(double value, int significantDigits) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value == 0 ? 0.0 : value);
  return buffer;
}

}  // namespace featc
