// How featc writes numbers and counts for people.
#include <catch2/catch.hpp>

#include <limits>

#include "base/number.hpp"

using namespace featc;

TEST_CASE("numbers to significant digits, never -0", "[base]") {
  CHECK(formatNumber(0.30000000000000004) == "0.3");
  CHECK(formatNumber(-0.0) == "0");
  CHECK(formatNumber(1234.5678, 3) == "1.23e+03");
  CHECK(formatNumber(100002.500001, 12) == "100002.500001");
}

TEST_CASE("counts in words, however large", "[base]") {
  CHECK(countInWords(12952) == "12,952");
  CHECK(countInWords(999) == "999");
  CHECK(countInWords(46188022) == "46.2 million");
  CHECK(countInWords(1e8) == "100 million");
  CHECK(countInWords(3.1e12) == "3.1 trillion");
  CHECK(countInWords(4.6e199) == "10^199");
  CHECK(countInWords(std::numeric_limits<double>::infinity()) == "10^308 or more");
}
