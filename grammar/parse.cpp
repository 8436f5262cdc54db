// Text to AST with the ANTLR parser generated from Feat.g4. ANTLR's types stay
// in this file: parse.hpp speaks only of the AST and diagnostics.
#include "grammar/parse.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "FeatLexer.h"
#include "FeatParser.h"
#include "antlr4-runtime.h"
#include "grammar/directives.hpp"

namespace featc::grammar {
namespace {

using antlr4::ParserRuleContext;
using antlr4::Token;
using featc_antlr::FeatLexer;
using featc_antlr::FeatParser;

// The parser recurses once per open bracket; deeper input is refused before
// parsing so that no input can overflow the stack.
constexpr std::size_t kMaxBracketDepth = 200;
// Operators of one statement become an expression tree as deep as their
// count, which the later stages walk recursively: bounded for the same reason.
constexpr std::size_t kMaxOperatorsPerStatement = 1000;
// Longer tokens are cut in messages.
constexpr std::size_t kMaxQuotedLength = 32;

// ------------------------------------------------------------------ locations

// Byte offsets to 1-based lines and columns. The lexer sees one character per
// byte (see lexerInput), so ANTLR's token indices are byte offsets.
class Locator {
 public:
  explicit Locator(std::shared_ptr<const SourceFile> source) : source_(std::move(source)) {
    lineStarts_.push_back(0);
    const std::string& text = source_->text;
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') lineStarts_.push_back(i + 1);
  }

  const std::string& text() const { return source_->text; }

  // The bytes first..last, both included.
  SourceRange range(std::size_t first, std::size_t last) const {
    return {source_, locate(first), locate(last)};
  }

  // The end of the input is shown just after its last visible character.
  SourceRange rangeOf(const Token* token) const {
    if (token->getType() == Token::EOF) {
      std::size_t end = text().find_last_not_of(" \t\r\n\f\v");
      std::size_t offset = end == std::string::npos ? 0 : end + 1;
      return range(offset, offset);
    }
    return range(token->getStartIndex(), std::max(token->getStartIndex(), token->getStopIndex()));
  }

  // Where a missing token belongs: right after `token`.
  SourceRange justAfter(const Token* token) const {
    return range(token->getStopIndex() + 1, token->getStopIndex() + 1);
  }

  SourceRange rangeOf(ParserRuleContext* context) const {
    return span(rangeOf(context->getStart()), rangeOf(context->getStop()));
  }

  static SourceRange span(const SourceRange& first, const SourceRange& last) {
    return {first.file, first.begin, last.end};
  }

 private:
  SourceLoc locate(std::size_t offset) const {
    auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    auto line = static_cast<std::size_t>(next - lineStarts_.begin());
    return {static_cast<std::uint32_t>(line),
            static_cast<std::uint32_t>(offset - lineStarts_[line - 1] + 1)};
  }

  std::shared_ptr<const SourceFile> source_;
  std::vector<std::size_t> lineStarts_;
};

// ANTLR decodes its input as UTF-8 (throwing on invalid bytes) and counts
// columns in code points. Handing it each byte as one code point (read as
// Latin-1, written as UTF-8) makes every byte string lexable and keeps token
// indices equal to byte offsets; identifiers and numbers are ASCII anyway.
// A UTF-8 byte order mark is blanked, keeping the offsets.
std::string lexerInput(std::string_view text) {
  std::string input;
  input.reserve(text.size() * 2);
  bool bom = text.substr(0, 3) == "\xEF\xBB\xBF";
  for (std::size_t i = 0; i < text.size(); ++i) {
    auto byte = static_cast<unsigned char>(text[i]);
    if (bom && i < 3) {
      input += ' ';
    } else if (byte < 0x80) {
      input += static_cast<char>(byte);
    } else {
      input += static_cast<char>(0xC0 | (byte >> 6));
      input += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return input;
}

// ------------------------------------------------------------------- messages

bool isErrorToken(const Token* token) {
  return token->getType() == FeatLexer::ERROR_CHAR ||
         token->getType() == FeatLexer::UNTERMINATED_COMMENT;
}

bool isReservedWord(std::size_t type) { return type >= FeatLexer::UNITS && type <= FeatLexer::VIA; }

// The length of the well-formed UTF-8 sequence at the start of `bytes`, 0 if
// there is none.
std::size_t utf8SequenceLength(std::string_view bytes) {
  auto at = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  unsigned char lead = at(0);
  std::size_t length = lead >= 0xC2 && lead <= 0xDF   ? 2
                       : lead >= 0xE0 && lead <= 0xEF ? 3
                       : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                      : 0;
  if (length == 0 || bytes.size() < length) return 0;
  // The second byte's range excludes overlong forms, surrogates and code points past U+10FFFF.
  unsigned char low = lead == 0xE0 ? 0xA0 : lead == 0xF0 ? 0x90 : 0x80;
  unsigned char high = lead == 0xED ? 0x9F : lead == 0xF4 ? 0x8F : 0xBF;
  if (at(1) < low || at(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if ((at(i) & 0xC0) != 0x80) return 0;
  return length;
}

// Source bytes as message text: printable ASCII and well-formed UTF-8 as they
// are, anything else as \xNN, so that messages are always valid UTF-8.
std::string printable(std::string_view bytes) {
  std::string text;
  for (std::size_t i = 0; i < bytes.size();) {
    auto byte = static_cast<unsigned char>(bytes[i]);
    std::size_t sequence = byte >= 0x80 ? utf8SequenceLength(bytes.substr(i)) : 0;
    if (byte >= 0x20 && byte < 0x7F) {
      text += static_cast<char>(byte);
      ++i;
    } else if (sequence > 0) {
      text += bytes.substr(i, sequence);
      i += sequence;
    } else {
      constexpr char kHex[] = "0123456789ABCDEF";
      text += {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xF]};
      ++i;
    }
  }
  return text;
}

// How messages name the expected tokens: "';'", "a name", "an expression".
class ExpectedTokens {
 public:
  ExpectedTokens(const antlr4::misc::IntervalSet& set, const antlr4::dfa::Vocabulary& vocabulary,
                 std::string_view endName)
      : set_(set), vocabulary_(vocabulary), endName_(endName) {}

  // "';' or ','"; "" when the set is empty or too long to help.
  std::string describe() const {
    bool operators = containsAll(
        {FeatLexer::PLUS, FeatLexer::MINUS, FeatLexer::STAR, FeatLexer::SLASH, FeatLexer::CARET});
    bool statements = containsAll({FeatLexer::UNITS, FeatLexer::PARAM, FeatLexer::ATTACH,
                                   FeatLexer::POSITION, FeatLexer::ANALYSIS});
    bool expressions = containsAll({FeatLexer::NUMBER, FeatLexer::ID, FeatLexer::LPAREN});
    std::vector<std::string> names;
    for (ssize_t type : set_.toList()) {
      if (type == static_cast<ssize_t>(Token::EOF)) continue;  // named last
      std::string name = operators && isOperator(type)           ? "an operator"
                         : statements && startsStatement(type)   ? "a statement"
                         : expressions && startsExpression(type) ? "an expression"
                                                                 : tokenName(type);
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    if (set_.contains(Token::EOF)) names.emplace_back(endName_);
    if (names.empty() || names.size() > 4) return {};
    std::string text = names.front();
    for (std::size_t i = 1; i < names.size(); ++i)
      text += (i + 1 == names.size() ? " or " : ", ") + names[i];
    return text;
  }

  bool contains(std::size_t type) const { return set_.contains(type); }

 private:
  bool containsAll(std::initializer_list<std::size_t> types) const {
    return std::all_of(types.begin(), types.end(), [&](std::size_t t) { return set_.contains(t); });
  }
  static bool isOperator(ssize_t type) {
    return type >= FeatLexer::PLUS && type <= FeatLexer::CARET;
  }
  static bool startsStatement(ssize_t type) {
    return type == FeatLexer::ID || (type >= FeatLexer::UNITS && type <= FeatLexer::ANALYSIS);
  }
  static bool startsExpression(ssize_t type) {
    return type == FeatLexer::NUMBER || type == FeatLexer::ID || type == FeatLexer::LPAREN ||
           type == FeatLexer::PLUS || type == FeatLexer::MINUS;
  }
  std::string tokenName(ssize_t type) const {
    if (type == FeatLexer::ID) return "a name";
    if (type == FeatLexer::NUMBER) return "a number";
    return vocabulary_.getDisplayName(static_cast<std::size_t>(type));  // quoted: "';'"
  }

  const antlr4::misc::IntervalSet& set_;
  const antlr4::dfa::Vocabulary& vocabulary_;
  std::string_view endName_;
};

// ANTLR's default error recovery, adjusted where it would lose statements or
// report errors that are not there (sync, recover, recoverInline,
// singleTokenDeletion), and messages in plain words instead of
// "mismatched input 'x' expecting ';'" and "missing ';' at 'x'".
class PlainErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  // `endName` names the end of the input: "end of file" or "end of input".
  PlainErrorStrategy(std::string endName, const Locator& locator, Diagnostics& diagnostics)
      : endName_(std::move(endName)), locator_(locator), diagnostics_(diagnostics) {}

 protected:
  void reportNoViableAlternative(antlr4::Parser* parser,
                                 const antlr4::NoViableAltException& e) override {
    // The expected tokens describe the decision's first token only.
    Token* token = e.getOffendingToken();
    antlr4::misc::IntervalSet expected;
    if (token == e.getStartToken()) expected = e.getExpectedTokens();
    report(parser, token, unexpected(parser, token, expected));
  }

  void reportInputMismatch(antlr4::Parser* parser,
                           const antlr4::InputMismatchException& e) override {
    report(parser, e.getOffendingToken(),
           unexpected(parser, e.getOffendingToken(), e.getExpectedTokens()));
  }

  void reportUnwantedToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    Token* token = parser->getCurrentToken();
    report(parser, token, unexpected(parser, token, getExpectedTokens(parser)));
  }

  void reportMissingToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    Token* token = parser->getCurrentToken();
    std::string expected =
        ExpectedTokens(getExpectedTokens(parser), parser->getVocabulary(), endName_).describe();
    // A missing ';' belongs where the statement should have ended, like a
    // compiler says it, not at the start of the next line.
    Token* previous = parser->getTokenStream()->LT(-1);
    if (!expected.empty() && previous) {
      diagnostics_.error("syntax", locator_.justAfter(previous),
                         "expected " + expected + " after " + quote(previous));
      return;
    }
    report(parser, token,
           expected.empty() ? "unexpected " + quote(token)
                            : "expected " + expected + " before " + quote(token));
  }

  // At the entry of a loop (before the first statement of a script or the
  // first directive of a block) the default strategy gives up the enclosing
  // rule on a stray token, losing all that follows; skip to where the loop can
  // go on instead, as the default strategy does between iterations.
  void sync(antlr4::Parser* parser) override {
    const antlr4::atn::ATN& atn = parser->getATN();
    antlr4::atn::ATNState* state = atn.states[parser->getState()];
    if (state->getStateType() != antlr4::atn::ATNState::STAR_LOOP_ENTRY ||
        inErrorRecoveryMode(parser)) {
      DefaultErrorStrategy::sync(parser);
      return;
    }
    antlr4::misc::IntervalSet next = atn.nextTokens(state);
    if (next.contains(Token::EPSILON) || next.contains(parser->getTokenStream()->LA(1))) return;
    reportUnwantedToken(parser);
    consumeUntil(parser, parser->getExpectedTokens().Or(getErrorRecoverySet(parser)));
  }

  // After an error the default strategy skips to a token that may follow one
  // of the rules being parsed: a name among them, since names start features.
  // But names also fill statements, so it would stop inside the broken
  // statement and report errors that are not there: `block b(w = 1 h = 2);`
  // would give three. Skip to the statement's ';' instead (past it when the
  // error is in the statement's own rule, which has no other use for it), or
  // to a bracket, brace or reserved word that may follow.
  void recover(antlr4::Parser* parser, std::exception_ptr) override {
    auto index = static_cast<int>(parser->getInputStream()->index());
    auto state = static_cast<ssize_t>(parser->getState());
    // As the default strategy does: a second error at the same token and state
    // consumes it, so that recovery always ends.
    if (lastErrorIndex == index && lastErrorStates.contains(state)) parser->consume();
    lastErrorIndex = static_cast<int>(parser->getInputStream()->index());
    lastErrorStates.add(state);
    antlr4::misc::IntervalSet stops = getErrorRecoverySet(parser);
    stops.remove(ssize_t{FeatLexer::ID});
    stops.add(ssize_t{FeatLexer::SEMI});
    consumeUntil(parser, stops);
    std::size_t rule = parser->getContext()->getRuleIndex();
    if (parser->getTokenStream()->LA(1) == FeatLexer::SEMI &&
        (rule == FeatParser::RuleStatement || rule == FeatParser::RuleDirective))
      parser->consume();
  }

  // A reserved word where a name belongs was meant as a name: take it as one
  // (reported, and the statement left out) so that the statement parses on
  // and only its own errors are reported. Recovering the default way would
  // start a statement at `units` in `param units = 1;`.
  Token* recoverInline(antlr4::Parser* parser) override {
    Token* token = parser->getCurrentToken();
    if (!isReservedWord(token->getType()) ||
        !getExpectedTokens(parser).contains(std::size_t{FeatLexer::ID}))
      return DefaultErrorStrategy::recoverInline(parser);
    if (!inErrorRecoveryMode(parser)) {
      beginErrorCondition(parser);
      report(parser, token, unexpected(parser, token, getExpectedTokens(parser)));
    }
    parser->consume();  // in error recovery mode: kept in the tree as an error node
    reportMatch(parser);
    return token;
  }

  // A ';' ends a statement: deleting it as extraneous would pull the next
  // statement into this one and report errors there that it does not have.
  Token* singleTokenDeletion(antlr4::Parser* parser) override {
    if (parser->getCurrentToken()->getType() == FeatLexer::SEMI) return nullptr;
    return DefaultErrorStrategy::singleTokenDeletion(parser);
  }

 private:
  // "unexpected 'foo'; expected ';' or ','".
  std::string unexpected(antlr4::Parser* parser, Token* token,
                         const antlr4::misc::IntervalSet& expectedSet) const {
    ExpectedTokens expected(expectedSet, parser->getVocabulary(), endName_);
    if (isReservedWord(token->getType()) && expected.contains(FeatLexer::ID))
      return quote(token) + " is a reserved word and cannot be used as a name";
    std::string message = "unexpected " + quote(token);
    std::string names = expected.describe();
    return names.empty() ? message : message + "; expected " + names;
  }

  std::string quote(Token* token) const {
    if (token->getType() == Token::EOF) return endName_;
    std::string text = token->getText();
    if (text.size() > kMaxQuotedLength) text = text.substr(0, kMaxQuotedLength) + "...";
    return "'" + printable(text) + "'";
  }

  static void report(antlr4::Parser* parser, Token* token, const std::string& message) {
    parser->notifyErrorListeners(token, message, nullptr);
  }

  std::string endName_;
  const Locator& locator_;
  Diagnostics& diagnostics_;
};

// Every syntax error the parser reports becomes a diagnostic. Errors at error
// tokens are left out: reportLexicalErrors has reported those already.
class DiagnosticListener : public antlr4::BaseErrorListener {
 public:
  DiagnosticListener(const Locator& locator, Diagnostics& diagnostics)
      : locator_(locator), diagnostics_(diagnostics) {}

  void syntaxError(antlr4::Recognizer*, Token* token, std::size_t, std::size_t,
                   const std::string& message, std::exception_ptr) override {
    if (isErrorToken(token)) return;
    diagnostics_.error("syntax", locator_.rangeOf(token), message);
  }

 private:
  const Locator& locator_;
  Diagnostics& diagnostics_;
};

// --------------------------------------------------------- checks on tokens

// Error tokens: runs of unknown characters and an unterminated block comment.
void reportLexicalErrors(const std::vector<Token*>& tokens, const Locator& locator,
                         Diagnostics& diagnostics) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    Token* token = tokens[i];
    if (token->getType() == FeatLexer::UNTERMINATED_COMMENT) {
      std::size_t start = token->getStartIndex();
      diagnostics.error("syntax", locator.range(start, start + 1),
                        "unterminated block comment: '/*' without '*/'");
    } else if (token->getType() == FeatLexer::ERROR_CHAR) {
      std::size_t last = i;
      while (last + 1 < tokens.size() && tokens[last + 1]->getType() == FeatLexer::ERROR_CHAR &&
             tokens[last + 1]->getStartIndex() == tokens[last]->getStopIndex() + 1)
        ++last;
      std::size_t first = token->getStartIndex(), end = tokens[last]->getStopIndex();
      std::string_view bytes = std::string_view(locator.text()).substr(first, end - first + 1);
      // A UTF-8 character takes several bytes; its continuation bytes are 10xxxxxx.
      auto characters = std::count_if(bytes.begin(), bytes.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
      });
      diagnostics.error(
          "syntax", locator.range(first, end),
          std::string(characters > 1 ? "unexpected characters '" : "unexpected character '") +
              printable(bytes) + "'");
      i = last;
    }
  }
}

// False, after one diagnostic, when the input is too deeply nested or has a
// statement too long to parse and walk safely (see the limits above).
bool withinParserLimits(const std::vector<Token*>& tokens, const Locator& locator,
                        Diagnostics& diagnostics) {
  std::size_t depth = 0, operators = 0;
  for (Token* token : tokens) {
    switch (token->getType()) {
      case FeatLexer::LPAREN:
      case FeatLexer::LBRACE:
        if (++depth > kMaxBracketDepth) {
          diagnostics.error(
              "too-deep", locator.rangeOf(token),
              "nesting too deep: more than " + std::to_string(kMaxBracketDepth) + " open brackets");
          return false;
        }
        break;
      case FeatLexer::RPAREN:
      case FeatLexer::RBRACE:
        if (depth > 0) --depth;
        break;
      case FeatLexer::SEMI: operators = 0; break;
      case FeatLexer::PLUS:
      case FeatLexer::MINUS:
      case FeatLexer::STAR:
      case FeatLexer::SLASH:
      case FeatLexer::CARET:
        if (++operators > kMaxOperatorsPerStatement) {
          diagnostics.error("too-deep", locator.rangeOf(token),
                            "expression too long: more than " +
                                std::to_string(kMaxOperatorsPerStatement) +
                                " operators in one statement");
          return false;
        }
        break;
      default: break;
    }
  }
  return true;
}

// Whether the parser reported an error inside `tree`: a rule it abandoned, or
// a token it deleted or made up while recovering.
bool hasSyntaxError(antlr4::tree::ParseTree* tree) {
  if (dynamic_cast<antlr4::tree::ErrorNode*>(tree)) return true;
  auto* rule = dynamic_cast<ParserRuleContext*>(tree);
  if (rule && rule->exception) return true;
  return std::any_of(tree->children.begin(), tree->children.end(), hasSyntaxError);
}

// ------------------------------------------------------------ parse tree to AST

// Builds the AST of parse trees without syntax errors (hasSyntaxError), so
// every child the grammar requires is there.
class AstBuilder {
 public:
  AstBuilder(const Locator& locator, Diagnostics& diagnostics)
      : locator_(locator), diagnostics_(diagnostics) {}

  // Nothing for a statement with a syntax error. An analysis block keeps its
  // well-formed directives.
  std::optional<Statement> statement(FeatParser::StatementContext* context) {
    if (auto* analysis = dynamic_cast<FeatParser::AnalysisStatementContext*>(context))
      return analysis->exception ? std::nullopt : std::optional<Statement>(block(analysis));
    if (hasSyntaxError(context)) return std::nullopt;
    if (auto* units = dynamic_cast<FeatParser::UnitsStatementContext*>(context))
      return UnitsStmt{name(units->ID()), locator_.rangeOf(units)};
    if (auto* param = dynamic_cast<FeatParser::ParamStatementContext*>(context))
      return ParamStmt{name(param->ID()), expr(param->expr()), locator_.rangeOf(param)};
    if (auto* feature = dynamic_cast<FeatParser::FeatureStatementContext*>(context))
      return featureStatement(feature);
    if (auto* attach = dynamic_cast<FeatParser::AttachStatementContext*>(context))
      return attachStatement(attach);
    if (auto* position = dynamic_cast<FeatParser::PositionStatementContext*>(context))
      return positionStatement(position);
    return std::nullopt;
  }

  ExprPtr expr(FeatParser::ExprContext* context) {
    std::vector<FeatParser::TermContext*> terms = context->term();
    ExprPtr result = term(terms.front());
    for (std::size_t i = 1; i < terms.size(); ++i)
      result = binary(context->ops[i - 1], result, term(terms[i]));
    return result;
  }

 private:
  Name name(antlr4::tree::TerminalNode* node) const {
    return {node->getText(), locator_.rangeOf(node->getSymbol())};
  }

  EntityRef entityRef(FeatParser::EntityRefContext* context) const {
    return {name(context->ID(0)), name(context->ID(1)), locator_.rangeOf(context)};
  }

  std::vector<Argument> arguments(FeatParser::ArgumentsContext* context) {
    std::vector<Argument> result;
    if (!context) return result;
    for (FeatParser::ArgumentContext* argument : context->argument())
      result.push_back({name(argument->ID()), expr(argument->expr())});
    return result;
  }

  std::array<ExprPtr, 3> vector(FeatParser::VectorContext* context) {
    return {expr(context->expr(0)), expr(context->expr(1)), expr(context->expr(2))};
  }

  FeatureStmt featureStatement(FeatParser::FeatureStatementContext* context) {
    FeatureStmt feature;
    feature.kind = name(context->ID(0));
    feature.name = name(context->ID(1));
    feature.args = arguments(context->arguments());
    if (FeatParser::AtClauseContext* at = context->atClause()) {
      feature.at = vector(at->vector());
      feature.atRange = locator_.rangeOf(at);
    }
    feature.range = locator_.rangeOf(context);
    return feature;
  }

  ConstraintStmt attachStatement(FeatParser::AttachStatementContext* context) {
    ConstraintStmt attach;
    attach.kind = ConstraintStmt::Kind::Attach;
    attach.a = entityRef(context->entityRef(0));
    attach.b = entityRef(context->entityRef(1));
    attach.aligned = context->ALIGNED() != nullptr;
    attach.range = locator_.rangeOf(context);
    return attach;
  }

  ConstraintStmt positionStatement(FeatParser::PositionStatementContext* context) {
    ConstraintStmt position;
    position.kind = ConstraintStmt::Kind::Position;
    position.a = entityRef(context->entityRef(0));
    position.b = entityRef(context->entityRef(1));
    if (context->expr()) position.offset = expr(context->expr());
    position.range = locator_.rangeOf(context);
    return position;
  }

  AnalysisBlock block(FeatParser::AnalysisStatementContext* context) {
    AnalysisBlock analysis;
    for (FeatParser::DirectiveContext* directiveContext : context->directive()) {
      if (hasSyntaxError(directiveContext)) continue;
      if (std::optional<Directive> built = directive(directiveContext))
        analysis.directives.push_back(std::move(*built));
    }
    analysis.range = locator_.rangeOf(context);
    return analysis;
  }

  std::optional<Directive> directive(FeatParser::DirectiveContext* context) {
    SourceRange range = locator_.rangeOf(context);
    if (auto* words = dynamic_cast<FeatParser::WordsDirectiveContext*>(context)) {
      std::vector<antlr4::tree::TerminalNode*> ids = words->ID();
      WordsShape shape{name(ids[0]), name(ids[1]), std::nullopt, {}, range};
      if (ids.size() > 2) shape.modifier = name(ids[2]);
      for (std::size_t i = 3; i < ids.size(); ++i) shape.items.push_back(name(ids[i]));
      return makeDirective(shape, diagnostics_);
    }
    if (auto* value = dynamic_cast<FeatParser::ValueDirectiveContext*>(context)) {
      ValueShape shape{name(value->ID(0)), name(value->ID(1)), expr(value->expr()), range, {}, {}, {}};
      if (value->ID().size() > 2) shape.place = name(value->ID(2));
      if (value->ID().size() > 3) shape.placeName = name(value->ID(3));
      if (value->entityRef()) shape.placeRef = entityRef(value->entityRef());
      return makeDirective(shape, diagnostics_);
    }
    if (auto* args = dynamic_cast<FeatParser::ArgumentsDirectiveContext*>(context))
      return makeDirective(
          ArgumentsShape{name(args->ID(0)), name(args->ID(1)), arguments(args->arguments()), range},
          diagnostics_);
    if (auto* entity = dynamic_cast<FeatParser::EntityDirectiveContext*>(context)) {
      EntityShape shape{name(entity->ID(0)), entityRef(entity->entityRef()),
                        std::nullopt,        nullptr,
                        std::nullopt,        range};
      if (entity->ID(1)) shape.modifier = name(entity->ID(1));
      if (entity->expr()) shape.value = expr(entity->expr());
      if (entity->vector()) shape.vector = vector(entity->vector());
      return makeDirective(shape, diagnostics_);
    }
    return std::nullopt;
  }

  ExprPtr term(FeatParser::TermContext* context) {
    std::vector<FeatParser::UnaryContext*> factors = context->unary();
    ExprPtr result = unary(factors.front());
    for (std::size_t i = 1; i < factors.size(); ++i)
      result = binary(context->ops[i - 1], result, unary(factors[i]));
    return result;
  }

  ExprPtr unary(FeatParser::UnaryContext* context) {
    return withSigns(context->signs, power(context->power()));
  }

  // a ^ s1 b ^ s2 c is a ^ (s1 (b ^ (s2 c))): `^` is right-associative and
  // binds tighter than the signs of its exponents.
  ExprPtr power(FeatParser::PowerContext* context) {
    std::vector<FeatParser::ExponentContext*> exponents = context->exponent();
    std::vector<antlr4::tree::TerminalNode*> carets = context->CARET();
    if (exponents.empty()) return primary(context->primary());
    ExprPtr result = primary(exponents.back()->primary());
    for (std::size_t i = exponents.size() - 1; i > 0; --i) {
      result = withSigns(exponents[i]->signs, result);
      result = binary(carets[i]->getSymbol(), primary(exponents[i - 1]->primary()), result);
    }
    result = withSigns(exponents.front()->signs, result);
    return binary(carets.front()->getSymbol(), primary(context->primary()), result);
  }

  ExprPtr primary(FeatParser::PrimaryContext* context) {
    if (auto* number = dynamic_cast<FeatParser::NumberPrimaryContext*>(context))
      return numberLiteral(number->NUMBER()->getSymbol());
    if (auto* paren = dynamic_cast<FeatParser::ParenPrimaryContext*>(context))
      return expr(paren->expr());
    Expr result;
    result.range = locator_.rangeOf(context);
    if (auto* call = dynamic_cast<FeatParser::CallPrimaryContext*>(context)) {
      result.kind = Expr::Kind::Call;
      result.name = call->ID()->getText();
      for (FeatParser::ExprContext* argument : call->expr()) result.args.push_back(expr(argument));
    } else if (auto* member = dynamic_cast<FeatParser::FeatureParamPrimaryContext*>(context)) {
      result.kind = Expr::Kind::FeatureParam;
      result.name = member->ID(0)->getText();
      result.member = member->ID(1)->getText();
    } else {
      result.kind = Expr::Kind::Param;
      result.name = context->getStart()->getText();
    }
    return std::make_shared<const Expr>(std::move(result));
  }

  // std::from_chars: locale-independent, unlike strtod.
  ExprPtr numberLiteral(Token* token) {
    Expr number;
    number.kind = Expr::Kind::Number;
    number.range = locator_.rangeOf(token);
    std::string text = token->getText();
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number.value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(number.value)) {
      diagnostics_.error("number-out-of-range", number.range,
                         "number '" + printable(text) + "' is out of range");
      number.value = HUGE_VAL;
    }
    return std::make_shared<const Expr>(std::move(number));
  }

  // Signs apply right to left: - + - x is -(+(-x)); a '+' changes nothing.
  ExprPtr withSigns(const std::vector<Token*>& signs, ExprPtr operand) {
    for (auto sign = signs.rbegin(); sign != signs.rend(); ++sign) {
      if ((*sign)->getType() != FeatLexer::MINUS) continue;
      Expr negation;
      negation.kind = Expr::Kind::Unary;
      negation.op = '-';
      negation.range = Locator::span(locator_.rangeOf(*sign), operand->range);
      negation.args = {std::move(operand)};
      operand = std::make_shared<const Expr>(std::move(negation));
    }
    return operand;
  }

  ExprPtr binary(Token* op, ExprPtr left, ExprPtr right) {
    Expr result;
    result.kind = Expr::Kind::Binary;
    result.op = op->getText().front();
    result.range = Locator::span(left->range, right->range);
    result.args = {std::move(left), std::move(right)};
    return std::make_shared<const Expr>(std::move(result));
  }

  const Locator& locator_;
  Diagnostics& diagnostics_;
};

// ----------------------------------------------------------------- the run

// One ANTLR run over a source: its tokens, checked, and a parser over them
// that reports through the diagnostics.
class AntlrRun {
 public:
  AntlrRun(const Locator& locator, std::string endName, Diagnostics& diagnostics)
      : input_(lexerInput(locator.text())),
        lexer_(&input_),
        tokens_(&lexer_),
        parser_(&tokens_),
        listener_(locator, diagnostics) {
    // With its catch-all ERROR_CHAR rule the lexer never reports an error itself.
    lexer_.removeErrorListeners();
    tokens_.fill();
    std::vector<Token*> all = tokens_.getTokens();
    reportLexicalErrors(all, locator, diagnostics);
    safe_ = withinParserLimits(all, locator, diagnostics);
    parser_.removeErrorListeners();
    parser_.addErrorListener(&listener_);
    parser_.setErrorHandler(
        std::make_shared<PlainErrorStrategy>(std::move(endName), locator, diagnostics));
  }

  // False when withinParserLimits refused the input: then do not parse it.
  bool safe() const { return safe_; }
  FeatParser& parser() { return parser_; }

 private:
  antlr4::ANTLRInputStream input_;
  FeatLexer lexer_;
  antlr4::CommonTokenStream tokens_;
  FeatParser parser_;
  DiagnosticListener listener_;
  bool safe_ = false;
};

// An exception out of ANTLR is a bug, in it or in this file; the user still
// gets a diagnostic rather than a crash.
void reportInternalError(const std::shared_ptr<const SourceFile>& source, const char* what,
                         Diagnostics& diagnostics) {
  diagnostics.error("internal-error", {source, {1, 1}, {1, 1}},
                    std::string("internal error in the parser: ") + what);
}

// The diagnostics in source order: lexical errors are found before the
// parser's. All of them are errors.
Diagnostics inSourceOrder(const Diagnostics& diagnostics) {
  std::vector<Diagnostic> items = diagnostics.all();
  std::stable_sort(items.begin(), items.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.range.begin.line, a.range.begin.col) <
           std::tie(b.range.begin.line, b.range.begin.col);
  });
  Diagnostics sorted;
  for (Diagnostic& item : items)
    sorted.error(std::move(item.code), std::move(item.range), std::move(item.message));
  return sorted;
}

}  // namespace

ParseResult parseScript(std::shared_ptr<const SourceFile> source) {
  ParseResult result;
  result.script.source = source;
  try {
    Locator locator(source);
    AntlrRun run(locator, "end of file", result.diagnostics);
    if (!run.safe()) return result;
    FeatParser::ScriptContext* tree = run.parser().script();
    AstBuilder builder(locator, result.diagnostics);
    for (FeatParser::StatementContext* statement : tree->statement())
      if (std::optional<Statement> built = builder.statement(statement))
        result.script.statements.push_back(std::move(*built));
  } catch (const std::exception& e) {
    reportInternalError(source, e.what(), result.diagnostics);
  } catch (...) {
    reportInternalError(source, "unknown exception", result.diagnostics);
  }
  result.diagnostics = inSourceOrder(result.diagnostics);
  return result;
}

ExprParseResult parseExpression(std::shared_ptr<const SourceFile> source) {
  ExprParseResult result;
  try {
    Locator locator(source);
    AntlrRun run(locator, "end of input", result.diagnostics);
    if (!run.safe()) return result;
    FeatParser::ExpressionInputContext* tree = run.parser().expressionInput();
    if (hasSyntaxError(tree)) return result;
    result.expr = AstBuilder(locator, result.diagnostics).expr(tree->expr());
  } catch (const std::exception& e) {
    reportInternalError(source, e.what(), result.diagnostics);
  } catch (...) {
    reportInternalError(source, "unknown exception", result.diagnostics);
  }
  if (result.diagnostics.hasErrors()) result.expr = nullptr;
  result.diagnostics = inSourceOrder(result.diagnostics);
  return result;
}

}  // namespace featc::grammar
