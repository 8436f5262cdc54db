// How featc writes a number for a person: in messages, reports and decks.
#pragma once

#include <string>

namespace featc {

// `value` to `significantDigits` significant digits in printf's %g style
// (trailing zeros dropped, an exponent only for very large or small
// values), and never "-0".
std::string formatNumber(double value, int significantDigits = 6);

// A count as a person reads it: "12,952", "46.2 million", "3.1 trillion",
// and for the astronomically large "10^199" (or "10^308 or more" when it
// overflowed to infinity).
std::string countInWords(double count);

}  // namespace featc
