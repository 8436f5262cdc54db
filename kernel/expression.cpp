#include "kernel/expression.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "base/number.hpp"

namespace featc::kernel {

namespace {

using grammar::Expr;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::optional<double> callFunction(const Expr& call, const std::vector<double>& a,
                                   Diagnostics& diagnostics) {
  const std::string& f = call.name;
  if (f == "min" || f == "max") {
    if (a.size() < 2) {
      diagnostics.error("function-arity", call.range, "'" + f + "' takes two or more arguments");
      return std::nullopt;
    }
    double result = a[0];
    for (double v : a) result = f == "min" ? std::min(result, v) : std::max(result, v);
    return result;
  }
  if (f == "abs" || f == "sqrt" || f == "sin" || f == "cos" || f == "tan") {
    if (a.size() != 1) {
      diagnostics.error("function-arity", call.range, "'" + f + "' takes one argument");
      return std::nullopt;
    }
    double x = a[0];
    if (f == "abs") return std::abs(x);
    if (f == "sqrt") {
      if (x < 0) {
        diagnostics.error("domain", call.range,
                          "square root of a negative number (" + formatNumber(x) + ")");
        return std::nullopt;
      }
      return std::sqrt(x);
    }
    if (f == "sin") return std::sin(radians(x));
    if (f == "cos") return std::cos(radians(x));
    // tan is undefined at odd multiples of 90 degrees; radians() never hits
    // them exactly, so catch them here rather than return 1.6e16.
    if (std::fmod(std::abs(x) - 90.0, 180.0) == 0.0) {
      diagnostics.error("domain", call.range, "tan(" + formatNumber(x) + ") is undefined");
      return std::nullopt;
    }
    return std::tan(radians(x));
  }
  diagnostics.error("unknown-function", call.range,
                    "unknown function '" + f + "' (functions: min, max, abs, sqrt, sin, cos, tan)");
  return std::nullopt;
}

std::optional<double> applyBinary(const Expr& e, double l, double r, Diagnostics& diagnostics) {
  switch (e.op) {
    case '+': return l + r;
    case '-': return l - r;
    case '*': return l * r;
    case '/':
      if (r == 0) {
        diagnostics.error("division-by-zero", e.args[1]->range, "division by zero");
        return std::nullopt;
      }
      return l / r;
    case '^': return std::pow(l, r);
  }
  diagnostics.error("internal", e.range, std::string("unknown operator '") + e.op + "'");
  return std::nullopt;
}

std::optional<double> evaluateNode(const Expr& e, const ReferenceResolver& resolve,
                                   Diagnostics& diagnostics) {
  switch (e.kind) {
    case Expr::Kind::Number: return e.value;
    case Expr::Kind::Param:
    case Expr::Kind::FeatureParam: return resolve(e);
    case Expr::Kind::Unary: {
      auto v = evaluateNode(*e.args[0], resolve, diagnostics);
      if (!v) return std::nullopt;
      return e.op == '-' ? -*v : *v;
    }
    case Expr::Kind::Binary: {
      auto l = evaluateNode(*e.args[0], resolve, diagnostics);
      auto r = evaluateNode(*e.args[1], resolve, diagnostics);
      if (!l || !r) return std::nullopt;
      return applyBinary(e, *l, *r, diagnostics);
    }
    case Expr::Kind::Call: {
      std::vector<double> values;
      bool ok = true;
      for (const auto& arg : e.args) {
        auto v = evaluateNode(*arg, resolve, diagnostics);
        ok = ok && v.has_value();
        values.push_back(v.value_or(0));
      }
      if (!ok) return std::nullopt;
      return callFunction(e, values, diagnostics);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> evaluateExpression(const Expr& expr, const ReferenceResolver& resolve,
                                         Diagnostics& diagnostics) {
  auto value = evaluateNode(expr, resolve, diagnostics);
  if (value && !std::isfinite(*value)) {
    diagnostics.error("not-finite", expr.range, "the value is not a finite number");
    return std::nullopt;
  }
  return value;
}

}  // namespace featc::kernel
