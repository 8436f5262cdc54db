#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "base/number.hpp"
#include "views/inverse_edit.hpp"

using featc::views::InverseProblem;
using featc::views::InverseSolution;
using featc::views::solveInverse;

TEST_CASE("a linear relation is solved exactly", "[views]") {
  // An analysis width of W - 20 (two retractions of 10).
  auto s = solveInverse({[](double w) { return std::optional(w - 20); }, 900, 950});
  REQUIRE(s.x);
  CHECK(*s.x == Approx(970).epsilon(1e-12));
  CHECK(s.method == InverseSolution::Method::Exact);
}

TEST_CASE("a non-linear relation goes to the optimiser", "[views]") {
  auto s = solveInverse({[](double p) { return std::optional(p * p + 2); }, 10, 146});
  REQUIRE(s.x);
  CHECK(*s.x == Approx(12).epsilon(1e-9));
  CHECK(s.method == InverseSolution::Method::Optimiser);
}

TEST_CASE("trials that give no valid view are avoided", "[views]") {
  // Below 5 the design is invalid (a size would be negative).
  auto s = solveInverse({[](double p) -> std::optional<double> {
                           if (p <= 5) return std::nullopt;
                           return std::sqrt(p - 5) * 10;
                         },
                         30, 30});
  REQUIRE(s.x);
  CHECK(*s.x == Approx(14).epsilon(1e-9));
}

TEST_CASE("an unreachable or independent value is refused with the reason", "[views]") {
  auto unreachable = solveInverse({[](double p) { return std::optional(p * p); }, 3, -4});
  CHECK_FALSE(unreachable.x);
  CHECK(unreachable.failure == "no design value gives the analysis value -4");
  auto flat = solveInverse({[](double) { return std::optional(7.0); }, 3, 8});
  CHECK_FALSE(flat.x);
  CHECK(flat.failure == "the analysis value does not depend on the value being edited");
}

TEST_CASE("a solution is the shortest decimal within the solver's tolerance", "[views]") {
  // The optimiser's 12.000000001 or so is 12, and sqrt(300) keeps only the
  // digits that hold the analysis value to 1e-9 of it.
  auto twelve = solveInverse({[](double p) { return std::optional(p * p + 2); }, 10, 146});
  REQUIRE(twelve.x);
  CHECK(*twelve.x == 12);
  auto root = solveInverse({[](double p) { return std::optional(p * p); }, 20, 300});
  REQUIRE(root.x);
  CHECK(std::abs(*root.x * *root.x - 300) <= 1e-9 * 300);
  CHECK(*root.x == std::stod(featc::formatNumber(*root.x, 10)));
  CHECK(*root.x != std::stod(featc::formatNumber(*root.x, 9)));
}
