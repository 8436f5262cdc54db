// Short ways to parse test snippets and to look at the results.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "grammar/parse.hpp"

namespace featc::grammar::test {

inline std::shared_ptr<const SourceFile> sourceOf(std::string text) {
  return std::make_shared<const SourceFile>(SourceFile{"test.feat", std::move(text)});
}

inline ParseResult parse(std::string text) { return parseScript(sourceOf(std::move(text))); }

inline ExprParseResult parseExpr(std::string text) {
  return parseExpression(sourceOf(std::move(text)));
}

// "line:col" of where a range begins.
inline std::string at(const SourceRange& range) {
  return std::to_string(range.begin.line) + ":" + std::to_string(range.begin.col);
}

// "line:col-line:col": both ends of a range, the end inclusive.
inline std::string span(const SourceRange& range) {
  return at(range) + "-" + std::to_string(range.end.line) + ":" + std::to_string(range.end.col);
}

// An expression as a prefix form: "(- (^ 2 2))", "head.width", "(max a 1)".
inline std::string show(const ExprPtr& expr) {
  if (!expr) return "null";
  switch (expr->kind) {
    case Expr::Kind::Number: {
      std::string text = std::to_string(expr->value);
      text.erase(text.find_last_not_of('0') + 1);  // 12.500000 -> 12.5, 12.000000 -> 12.
      if (text.back() == '.') text.pop_back();
      return text;
    }
    case Expr::Kind::Param: return expr->name;
    case Expr::Kind::FeatureParam: return expr->name + "." + expr->member;
    case Expr::Kind::Unary: return std::string("(") + expr->op + " " + show(expr->args[0]) + ")";
    case Expr::Kind::Binary:
      return std::string("(") + expr->op + " " + show(expr->args[0]) + " " + show(expr->args[1]) +
             ")";
    case Expr::Kind::Call: {
      std::string text = "(" + expr->name;
      for (const ExprPtr& arg : expr->args) text += " " + show(arg);
      return text + ")";
    }
  }
  return "?";
}

// Each diagnostic as "line:col message".
inline std::vector<std::string> messages(const Diagnostics& diagnostics) {
  std::vector<std::string> result;
  for (const Diagnostic& diagnostic : diagnostics.all())
    result.push_back(at(diagnostic.range) + " " + diagnostic.message);
  return result;
}

// The statements of a result that hold a T.
template <class T>
std::vector<T> statementsOf(const ParseResult& result) {
  std::vector<T> found;
  for (const Statement& statement : result.script.statements)
    if (const T* item = std::get_if<T>(&statement)) found.push_back(*item);
  return found;
}

// The directives of the script's analysis blocks that hold a T.
template <class T>
std::vector<T> directivesOf(const ParseResult& result) {
  std::vector<T> found;
  for (const AnalysisBlock& block : statementsOf<AnalysisBlock>(result))
    for (const Directive& directive : block.directives)
      if (const T* item = std::get_if<T>(&directive)) found.push_back(*item);
  return found;
}

}  // namespace featc::grammar::test
