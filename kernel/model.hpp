// The model of a script: evaluated parameters, features with their arguments,
// and constraints with their entities resolved (LANGUAGE.md sections 2-4).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/ast.hpp"
#include "base/diagnostics.hpp"
#include "kernel/ids.hpp"

namespace featc::kernel {

enum class Units { Mm, Cm, M, In };
std::string_view unitsName(Units units);
// A length as messages give it: "7 mm".
std::string formatLength(double value, Units units);

enum class FeatureKind { Block, Cylinder, Plate, Disc, Beam, Rod, Slot, Hole };
enum class Shape { Box, Cylinder };
enum class Nature { Additive, Subtractive };

std::string_view kindName(FeatureKind kind);
Shape shapeOf(FeatureKind kind);
Nature natureOf(FeatureKind kind);
std::string_view shapeName(Shape shape);
// The argument names a kind takes, in the order of LANGUAGE.md section 3.
const std::vector<std::string_view>& argumentNames(FeatureKind kind);
// The name an argument is known by: a plate's or disc's `height` is its
// `thickness`; every other name is its own.
std::string canonicalArgName(FeatureKind kind, std::string_view name);

// The entities of LANGUAGE.md section 3. Faces are named by their outward
// normal in the feature's local frame; Axis is a cylinder's axis line, Side
// its lateral face, which analysis features may name and constraints may
// not (it is not planar).
enum class Entity { Left, Right, Front, Back, Bottom, Top, Axis, Side };
std::string_view entityName(Entity entity);
std::optional<Entity> entityFromName(std::string_view name);
bool shapeHasEntity(Shape shape, Entity entity);
// The local axis a face is normal to (x for left and right, ...), and the
// axis itself for Axis and Side (which surrounds it): z.
int localAxisOf(Entity entity);
// The box face normal to local axis `axis` on its upper (`right`, `back`,
// `top`) or lower side.
Entity faceAlong(int axis, bool upper);

struct Param {
  std::string name;
  grammar::ExprPtr expr;
  SourceRange range;  // the parameter's name where it is declared
  double value = 0;
};

struct FeatureArg {
  std::string name;  // canonical name (`thickness`, never its alias `height`)
  grammar::ExprPtr expr;
  SourceRange range;  // the argument's name
  double value = 0;
};

struct Feature {
  std::string name;
  FeatureKind kind = FeatureKind::Block;
  SourceRange nameRange;
  SourceRange range;                       // the whole statement
  std::vector<FeatureArg> args;            // in argumentNames(kind) order
  std::optional<std::array<double, 3>> at;  // the root's `at (...)`
  SourceRange atRange;                      // where it is written
  Shape shape() const { return shapeOf(kind); }
  Nature nature() const { return natureOf(kind); }
  // The evaluated argument `name` ("height" also finds a plate's thickness).
  double arg(std::string_view name) const;
  // Extent along local x, y, z: width/length/height for boxes, the
  // diameter twice and the height for cylinders.
  std::array<double, 3> extent() const;
};

enum class ConstraintKind { Attach, Position };

struct Constraint {
  ConstraintKind kind = ConstraintKind::Attach;
  FeatureId a, b;  // a is placed by the constraint, b is the reference
  Entity entityA = Entity::Left, entityB = Entity::Left;
  bool aligned = false;
  double offset = 0;  // position's `= EXPR`, 0 for attach
  SourceRange range;  // the whole statement
};

// The sizes featc models (docs/language.md, *Limits*), in the script's units:
// OpenCASCADE's booleans work to an absolute 1e-7, so a size must be well
// above it; beyond the largest size or ratio a double's 16 digits no longer
// hold the smallest features to that tolerance. A coordinate may lie
// kLargestCoordinateRatio times the smallest size from the origin, which
// keeps eight digits for the smallest feature, and kLargestSize at most.
constexpr double kSmallestSize = 1e-5;
constexpr double kLargestSize = 1e7;
constexpr double kLargestSizeRatio = 1e6;
constexpr double kLargestCoordinateRatio = 1e8;

struct Model {
  std::shared_ptr<const SourceFile> source;
  Units units = Units::Mm;
  std::vector<Param> params;
  std::vector<Feature> features;  // in declaration order; features[0] is the root
  std::vector<Constraint> constraints;  // in declaration order
  std::vector<grammar::AnalysisBlock> analysis;  // interpreted by views/

  const Feature& feature(FeatureId id) const { return features[id.v]; }
  const Constraint& constraint(ConstraintId id) const { return constraints[id.v]; }
  std::optional<FeatureId> findFeature(std::string_view name) const;
  std::optional<ParamId> findParam(std::string_view name) const;
};

// An edit of the design: replaces the expression of a model parameter
// (`name` "t") or of a feature argument (`name` "head.width"), as `--set` and
// the REPL's `set` do. The name must exist (see findOverrideTarget).
struct Override {
  std::string name;
  grammar::ExprPtr expr;
};

// The expression the script gives a model parameter or FEATURE.ARG `name`;
// null when the script has no such target.
const grammar::Expr* findOverrideTarget(const grammar::Script& script, const std::string& name);

struct ModelResult {
  Model model;  // complete only when diagnostics has no errors
  Diagnostics diagnostics;
};

ModelResult buildModel(const grammar::Script& script,
                       const std::vector<Override>& overrides = {});

// Evaluates an expression against a built model's values (used for the
// analysis directives); errors are reported at the expression.
std::optional<double> evaluate(const Model& model, const grammar::Expr& expr,
                               Diagnostics& diagnostics);

}  // namespace featc::kernel
