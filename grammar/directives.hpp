// The analysis directives of LANGUAGE.md 5.1 and 5.4. Their words are not
// reserved, so Feat.g4 parses a few generic shapes; this file knows which word
// takes which shape and which modifier words, and builds the typed directives
// of ast.hpp. Private to grammar/: parse.cpp hands over plain AST pieces.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "grammar/ast.hpp"
#include "base/diagnostics.hpp"

namespace featc::grammar {

// `WORD NAME [MODIFIER ITEM, ITEM ...];` as in `plate rail drop width;`, `use steel for a, b;`.
struct WordsShape {
  Name word, name;
  std::optional<Name> modifier;
  std::vector<Name> items;
  SourceRange range;
};

// `WORD MODIFIER EXPR [PLACE (NAME | F.ENTITY)];` as in `mesh size 10;`,
// `mesh size 2 near hole1;`, `mesh size 5 on rail_l.top;`.
struct ValueShape {
  Name word, modifier;
  ExprPtr value;
  SourceRange range;
  std::optional<Name> place;
  std::optional<Name> placeName;      // PLACE NAME
  std::optional<EntityRef> placeRef;  // PLACE F.ENTITY
};

// `WORD NAME(ARG = EXPR, ...);` as in `material steel(E = 210000);`.
struct ArgumentsShape {
  Name word, name;
  std::vector<Argument> args;
  SourceRange range;
};

// `WORD F.ENTITY [MODIFIER (EXPR | (X, Y, Z))];` as in `load base.top pressure 0.002;`.
struct EntityShape {
  Name word;
  EntityRef entity;
  std::optional<Name> modifier;
  ExprPtr value;                                 // MODIFIER EXPR
  std::optional<std::array<ExprPtr, 3>> vector;  // MODIFIER (X, Y, Z)
  SourceRange range;
};

// The directive a shape spells, or nullopt after reporting to `diagnostics`
// why it spells none (an unknown word, a modifier the word does not take, or a
// shape the word is not written in).
std::optional<Directive> makeDirective(const WordsShape& shape, Diagnostics& diagnostics);
std::optional<Directive> makeDirective(const ValueShape& shape, Diagnostics& diagnostics);
std::optional<Directive> makeDirective(const ArgumentsShape& shape, Diagnostics& diagnostics);
std::optional<Directive> makeDirective(const EntityShape& shape, Diagnostics& diagnostics);

}  // namespace featc::grammar
