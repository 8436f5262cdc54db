// The abstract syntax tree of a .feat script (LANGUAGE.md). Every node carries
// the source range it was parsed from. The AST says what was written, checked
// only for shape: names, kinds and values are checked by the kernel.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "base/diagnostics.hpp"

namespace featc::grammar {

struct Name {
  std::string text;
  SourceRange range;
};

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

struct Expr {
  enum class Kind {
    Number,        // value
    Param,         // name: a model parameter, `t`
    FeatureParam,  // name.member: a feature argument, `head.width`
    Unary,         // op '-' applied to args[0]
    Binary,        // args[0] op args[1], op one of + - * / ^
    Call,          // name(args...), a function of LANGUAGE.md section 2
  };
  Kind kind = Kind::Number;
  SourceRange range;
  double value = 0;
  std::string name;
  std::string member;
  char op = 0;
  std::vector<ExprPtr> args;
};

// `A.ENTITY`: a named entity of a feature.
struct EntityRef {
  Name feature;
  Name entity;
  SourceRange range;
};

// `NAME = EXPR` inside a feature's or material's argument list.
struct Argument {
  Name name;
  ExprPtr value;
};

struct UnitsStmt {
  Name unit;  // mm | cm | m | in, checked by the kernel
  SourceRange range;
};

struct ParamStmt {
  Name name;
  ExprPtr value;
  SourceRange range;
};

struct FeatureStmt {
  Name kind;  // block, cylinder, ..., checked by the kernel
  Name name;
  std::vector<Argument> args;
  std::optional<std::array<ExprPtr, 3>> at;  // `at (X, Y, Z)`
  SourceRange atRange;                       // the `at` clause, when present
  SourceRange range;
};

struct ConstraintStmt {
  enum class Kind { Attach, Position };
  Kind kind = Kind::Attach;
  EntityRef a, b;
  bool aligned = false;  // attach ... aligned
  ExprPtr offset;        // position ... = EXPR; null when omitted (offset 0)
  SourceRange range;
};

// --- analysis { } directives (LANGUAGE.md 5.1 and 5.4) ---

// plate F [drop DIM]; beam F [along DIM]; omit F; keep F;
struct AbstractionDirective {
  enum class Kind { Plate, Beam, Omit, Keep };
  Kind kind = Kind::Plate;
  Name feature;
  std::optional<Name> dimension;  // the dropped (plate) or axis (beam) dimension
  SourceRange range;
};

// auto ratio EXPR;
struct AutoRatioDirective {
  ExprPtr ratio;
  SourceRange range;
};

// mesh size EXPR; | mesh nodes EXPR; | mesh size EXPR near F; | mesh size EXPR on F.E;
struct MeshDirective {
  enum class Kind { Size, Nodes };
  Kind kind = Kind::Size;
  ExprPtr value;
  SourceRange range;
  // A local size: near every face of a feature, or on one face of it.
  struct Place {
    bool near = true;
    Name feature;
    std::optional<Name> entity;  // `on F.E`
  };
  std::optional<Place> place;
};

// material NAME(ARG = EXPR, ...);
struct MaterialDirective {
  Name name;
  std::vector<Argument> args;
  SourceRange range;
};

// use MATERIAL [for F, G, ...];  (no features: every feature)
struct UseDirective {
  Name material;
  std::vector<Name> features;
  SourceRange range;
};

// fix F.ENTITY;
struct FixDirective {
  EntityRef entity;
  SourceRange range;
};

// load F.ENTITY pressure EXPR; | load F.ENTITY force (X, Y, Z);
struct LoadDirective {
  enum class Kind { Pressure, Force };
  Kind kind = Kind::Pressure;
  EntityRef entity;
  ExprPtr pressure;                // Pressure
  std::array<ExprPtr, 3> force{};  // Force
  SourceRange range;
};

using Directive = std::variant<AbstractionDirective, AutoRatioDirective, MeshDirective,
                               MaterialDirective, UseDirective, FixDirective, LoadDirective>;

struct AnalysisBlock {
  std::vector<Directive> directives;
  SourceRange range;
};

using Statement = std::variant<UnitsStmt, ParamStmt, FeatureStmt, ConstraintStmt, AnalysisBlock>;

struct Script {
  std::shared_ptr<const SourceFile> source;
  std::vector<Statement> statements;
};

}  // namespace featc::grammar
