// How featc writes a number for a person: in messages, reports and decks.
#pragma once

#include <string>

namespace featc {

// `value` to `significantDigits` significant digits in printf's %g style
// (trailing zeros dropped, an exponent only for very large or small
// values), and never "-0".
std::string formatNumber(double value, int significantDigits = 6);

}  // namespace featc
