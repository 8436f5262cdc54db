#include "views/inverse_edit.hpp"

#include <cmath>
#include <cstdlib>
#include <nlopt.hpp>

#include "base/number.hpp"
#include "kernel/expression.hpp"

namespace featc::views {

double analysisValue(const kernel::Feature& feature, const AnalysisFeature& analysis,
                     const std::string& arg) {
  std::string canonical = kernel::canonicalArgName(feature.kind, arg);
  // Only a dropped dimension is 0 in the analysis view: a kept one that the
  // adjustments empty is an error of the view.
  for (const auto& [name, value] : analysisDims(feature, analysis))
    if (name == canonical && value > 0) return value;
  return feature.arg(canonical);
}

namespace {

class InverseSolver {
 public:
  explicit InverseSolver(const InverseProblem& problem) : problem_(problem) {}

  InverseSolution solve() {
    auto g0 = residual(problem_.start);
    if (!g0) return fail("the current design has no valid analysis view");
    if (closeEnough(*g0)) return done(problem_.start, InverseSolution::Method::Exact);
    if (auto x = solveLinear(*g0)) return done(*x, InverseSolution::Method::Exact);
    if (auto x = minimise()) return done(*x, InverseSolution::Method::Optimiser);
    return fail("no design value gives the analysis value " +
                formatNumber(problem_.target));
  }

 private:
  std::optional<double> residual(double x) {
    ++evaluations_;
    auto value = problem_.analysisValueAt(x);
    if (!value) return std::nullopt;
    return *value - problem_.target;
  }

  bool closeEnough(double g) const {
    return std::abs(g) <= 1e-9 * std::max(1.0, std::abs(problem_.target));
  }

  // Two probes either side of the start: when the three residuals lie on a
  // line, its root is the answer (checked once more).
  std::optional<double> solveLinear(double g0) {
    double x0 = problem_.start;
    double h = std::max(1e-3 * std::abs(x0), 1e-6);
    auto gPlus = residual(x0 + h), gMinus = residual(x0 - h);
    if (!gPlus || !gMinus) return std::nullopt;
    double slope = (*gPlus - *gMinus) / (2 * h);
    double curvature = std::abs(*gPlus - 2 * g0 + *gMinus);
    if (slope == 0) {
      flat_ = true;
      return std::nullopt;
    }
    if (curvature > 1e-9 * std::max(1.0, std::abs(*gPlus) + std::abs(*gMinus))) return std::nullopt;
    double x = x0 - g0 / slope;
    auto g = residual(x);
    if (g && closeEnough(*g)) return x;
    return std::nullopt;
  }

  std::optional<double> minimise() {
    if (flat_) return std::nullopt;
    nlopt::opt optimiser(nlopt::LN_BOBYQA, 1);
    optimiser.set_min_objective(&InverseSolver::objective, this);
    optimiser.set_xtol_rel(1e-14);
    optimiser.set_maxeval(400);
    optimiser.set_initial_step(std::max(0.1 * std::abs(problem_.start), 1.0));
    std::vector<double> x{problem_.start};
    double best = 0;
    try {
      optimiser.optimize(x, best);
    } catch (const std::exception&) {
      // nlopt stops with roundoff_limited and the like when it cannot improve
      // further: x holds its best point, judged below like any other.
    }
    auto g = residual(x[0]);
    if (g && closeEnough(*g)) return x[0];
    return std::nullopt;
  }

  // Invalid designs are the worst possible trial, so the optimiser walks away.
  static double objective(const std::vector<double>& x, std::vector<double>&, void* self) {
    auto g = static_cast<InverseSolver*>(self)->residual(x[0]);
    return g ? *g * *g : HUGE_VAL;
  }

  // The solution as the decimal with the fewest significant digits whose
  // analysis value is still within the tolerance: the value a person would
  // have typed, which the edit then holds, shows and saves as it is.
  InverseSolution done(double x, InverseSolution::Method method) {
    return {shortestDecimalWithinTolerance(x), method, evaluations_, {}};
  }

  double shortestDecimalWithinTolerance(double x) {
    constexpr int kRoundTripDigits = 17;  // a double's every digit: x itself
    for (int digits = 1; digits < kRoundTripDigits; ++digits) {
      double decimal = std::strtod(formatNumber(x, digits).c_str(), nullptr);
      auto g = residual(decimal);
      if (g && closeEnough(*g)) return decimal;
    }
    return x;
  }
  InverseSolution fail(std::string why) {
    if (flat_) why = "the analysis value does not depend on the value being edited";
    return {std::nullopt, InverseSolution::Method::Exact, evaluations_, std::move(why)};
  }

  const InverseProblem& problem_;
  int evaluations_ = 0;
  bool flat_ = false;
};

}  // namespace

InverseSolution solveInverse(const InverseProblem& problem) {
  return InverseSolver(problem).solve();
}

}  // namespace featc::views
