#include "kernel/model.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "base/number.hpp"
#include "kernel/expression.hpp"

namespace featc::kernel {

// ---------------------------------------------------------------- vocabulary

std::string_view unitsName(Units units) {
  switch (units) {
    case Units::Mm: return "mm";
    case Units::Cm: return "cm";
    case Units::M: return "m";
    case Units::In: return "in";
  }
  return "mm";
}

std::string formatLength(double value, Units units) { return formatNumber(value) + " " + std::string(unitsName(units)); }

namespace {

struct KindInfo {
  std::string_view name;
  FeatureKind kind;
  Shape shape;
  Nature nature;
};

constexpr KindInfo kKinds[] = {
    {"block", FeatureKind::Block, Shape::Box, Nature::Additive},
    {"cylinder", FeatureKind::Cylinder, Shape::Cylinder, Nature::Additive},
    {"plate", FeatureKind::Plate, Shape::Box, Nature::Additive},
    {"disc", FeatureKind::Disc, Shape::Cylinder, Nature::Additive},
    {"beam", FeatureKind::Beam, Shape::Box, Nature::Additive},
    {"rod", FeatureKind::Rod, Shape::Cylinder, Nature::Additive},
    {"slot", FeatureKind::Slot, Shape::Box, Nature::Subtractive},
    {"hole", FeatureKind::Hole, Shape::Cylinder, Nature::Subtractive},
};

const KindInfo& info(FeatureKind kind) {
  for (const auto& k : kKinds)
    if (k.kind == kind) return k;
  throw std::logic_error("unknown feature kind");
}

std::optional<FeatureKind> kindFromName(std::string_view name) {
  for (const auto& k : kKinds)
    if (k.name == name) return k.kind;
  return std::nullopt;
}

// plate and disc call their height `thickness` (LANGUAGE.md section 3).
bool heightIsThickness(FeatureKind kind) {
  return kind == FeatureKind::Plate || kind == FeatureKind::Disc;
}

constexpr std::pair<std::string_view, Entity> kEntities[] = {
    {"left", Entity::Left},     {"right", Entity::Right},   {"front", Entity::Front},
    {"back", Entity::Back},     {"bottom", Entity::Bottom}, {"top", Entity::Top},
    {"axis", Entity::Axis},     {"side", Entity::Side},
};

std::string joinNames(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + std::string(names[i]);
  return text;
}

}  // namespace

std::string canonicalArgName(FeatureKind kind, std::string_view name) {
  if (heightIsThickness(kind) && name == "height") return "thickness";
  return std::string(name);
}

std::string_view kindName(FeatureKind kind) { return info(kind).name; }
Shape shapeOf(FeatureKind kind) { return info(kind).shape; }
Nature natureOf(FeatureKind kind) { return info(kind).nature; }
std::string_view shapeName(Shape shape) { return shape == Shape::Box ? "box" : "cylinder"; }

const std::vector<std::string_view>& argumentNames(FeatureKind kind) {
  static const std::vector<std::string_view> box{"width", "length", "height"};
  static const std::vector<std::string_view> board{"width", "length", "thickness"};
  static const std::vector<std::string_view> cylinder{"radius", "height"};
  static const std::vector<std::string_view> disc{"radius", "thickness"};
  if (kind == FeatureKind::Plate) return board;
  if (kind == FeatureKind::Disc) return disc;
  return shapeOf(kind) == Shape::Box ? box : cylinder;
}

std::string_view entityName(Entity entity) {
  for (const auto& [name, e] : kEntities)
    if (e == entity) return name;
  return "?";
}

std::optional<Entity> entityFromName(std::string_view name) {
  for (const auto& [n, e] : kEntities)
    if (n == name) return e;
  return std::nullopt;
}

bool shapeHasEntity(Shape shape, Entity entity) {
  if (shape == Shape::Box) return entity != Entity::Axis && entity != Entity::Side;
  return entity == Entity::Bottom || entity == Entity::Top || entity == Entity::Axis || entity == Entity::Side;
}

int localAxisOf(Entity entity) {
  switch (entity) {
    case Entity::Left:
    case Entity::Right: return 0;
    case Entity::Front:
    case Entity::Back: return 1;
    default: return 2;
  }
}

Entity faceAlong(int axis, bool upper) {
  static constexpr Entity kByAxis[3][2] = {
      {Entity::Left, Entity::Right}, {Entity::Front, Entity::Back}, {Entity::Bottom, Entity::Top}};
  return kByAxis[axis][upper ? 1 : 0];
}

double Feature::arg(std::string_view name) const {
  std::string canonical = canonicalArgName(kind, name);
  for (const auto& a : args)
    if (a.name == canonical) return a.value;
  throw std::logic_error("feature '" + this->name + "' has no argument '" + canonical + "'");
}

std::array<double, 3> Feature::extent() const {
  if (shape() == Shape::Box) return {arg("width"), arg("length"), arg("height")};
  double d = 2 * arg("radius");
  return {d, d, arg("height")};
}

std::optional<FeatureId> Model::findFeature(std::string_view name) const {
  for (std::uint32_t i = 0; i < features.size(); ++i)
    if (features[i].name == name) return FeatureId{i};
  return std::nullopt;
}

std::optional<ParamId> Model::findParam(std::string_view name) const {
  for (std::uint32_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return ParamId{i};
  return std::nullopt;
}

// ------------------------------------------------------------ model building

namespace {

bool before(const SourceRange& a, const SourceRange& b) {
  return std::tie(a.begin.line, a.begin.col) < std::tie(b.begin.line, b.begin.col);
}

// Parameters and feature arguments form one expression graph; its nodes are
// evaluated on demand, so names may be used before they are defined, and a
// node met again while it is being evaluated closes a cycle.
class ValueGraph {
 public:
  ValueGraph(Model& model, Diagnostics& diagnostics) : model_(model), diagnostics_(diagnostics) {
    for (std::uint32_t p = 0; p < model.params.size(); ++p) {
      nodes_.push_back({&model.params[p].value, model.params[p].expr.get(),
                        model.params[p].range, "parameter '" + model.params[p].name + "'", false});
      paramNode_.emplace(model.params[p].name, nodes_.size() - 1);
    }
    for (auto& f : model.features)
      for (auto& a : f.args) {
        nodes_.push_back({&a.value, a.expr.get(), a.range, "'" + f.name + "." + a.name + "'", true});
        argNode_.emplace(f.name + "." + a.name, nodes_.size() - 1);
      }
  }

  // Evaluates every node; false when any has no value.
  bool evaluateAll() {
    bool ok = true;
    for (std::size_t n = 0; n < nodes_.size(); ++n) ok = evaluate(n).has_value() && ok;
    return ok;
  }

  // Every size must be positive (sizes without a value have their error already).
  void reportNonPositiveSizes() {
    for (const auto& node : nodes_)
      if (node.isSize && node.state == State::Done && *node.value <= 0)
        diagnostics_.error("non-positive-size", node.range,
                           node.label + " must be positive, got " + formatNumber(*node.value));
  }

  // Sizes outside what featc models, and a largest size too many times the
  // smallest (of the positive ones: the others have their error already).
  void reportUnmodelledSizes(Units units) {
    const Node* smallest = nullptr;
    const Node* largest = nullptr;
    auto withUnits = [units](double v) { return formatLength(v, units); };
    for (const auto& node : nodes_) {
      if (!node.isSize || node.state != State::Done || *node.value <= 0) continue;
      double v = *node.value;
      if (v < kSmallestSize || v > kLargestSize) {
        diagnostics_.error("size-out-of-range", node.range,
                           node.label + " = " + withUnits(v) + " is " + (v < kSmallestSize ? "below the smallest" : "above the largest") +
                               " size featc models (" + withUnits(kSmallestSize) + " to " + withUnits(kLargestSize) + ")");
        continue;
      }
      if (!smallest || v < *smallest->value) smallest = &node;
      if (!largest || v > *largest->value) largest = &node;
    }
    if (smallest && *largest->value > kLargestSizeRatio * *smallest->value)
      diagnostics_.error("size-ratio", smallest->range,
                         smallest->label + " = " + withUnits(*smallest->value) + " is less than 1/" +
                             formatNumber(kLargestSizeRatio) + " of " + largest->label + " = " +
                             withUnits(*largest->value) + ": a model's sizes may span a factor of " +
                             formatNumber(kLargestSizeRatio) + " at most")
          .notes.push_back({largest->range, "the largest size"});
  }

  std::optional<double> resolve(const grammar::Expr& ref) {
    if (ref.kind == grammar::Expr::Kind::Param) {
      auto it = paramNode_.find(ref.name);
      if (it == paramNode_.end()) {
        diagnostics_.error("unknown-param", ref.range, "unknown parameter '" + ref.name + "'");
        return std::nullopt;
      }
      return evaluate(it->second);
    }
    auto feature = model_.findFeature(ref.name);
    if (!feature) {
      diagnostics_.error("unknown-feature", ref.range, "unknown feature '" + ref.name + "'");
      return std::nullopt;
    }
    const Feature& f = model_.feature(*feature);
    std::string member = canonicalArgName(f.kind, ref.member);
    auto it = argNode_.find(f.name + "." + member);
    if (it == argNode_.end()) {
      const auto& names = argumentNames(f.kind);
      if (std::find(names.begin(), names.end(), member) == names.end())
        diagnostics_.error("unknown-member", ref.range,
                           std::string(kindName(f.kind)) + " '" + f.name + "' has no parameter '" +
                               ref.member + "' (its parameters: " + joinNames(names) + ")");
      return std::nullopt;  // a missing argument: reported at the feature
    }
    return evaluate(it->second);
  }

 private:
  enum class State { Unvisited, InProgress, Done, Failed };
  struct Node {
    double* value;
    const grammar::Expr* expr;
    SourceRange range;
    std::string label;
    bool isSize;  // a feature argument, which must be positive
    State state = State::Unvisited;
  };

  std::optional<double> evaluate(std::size_t n) {
    Node& node = nodes_[n];
    if (node.state == State::Done) return *node.value;
    if (node.state == State::Failed) return std::nullopt;
    if (node.state == State::InProgress) {
      reportCycle(n);
      return std::nullopt;
    }
    node.state = State::InProgress;
    stack_.push_back(n);
    auto value = node.expr ? evaluateExpression(
                                 *node.expr, [this](const grammar::Expr& r) { return resolve(r); },
                                 diagnostics_)
                           : std::nullopt;
    stack_.pop_back();
    Node& done = nodes_[n];  // a cycle report may have marked it Failed
    if (done.state == State::InProgress) done.state = value ? State::Done : State::Failed;
    if (done.state != State::Done) return std::nullopt;
    *done.value = *value;
    return value;
  }

  // Reported once, at the member declared first, naming every member in
  // dependency order starting there.
  void reportCycle(std::size_t closing) {
    auto start = std::find(stack_.begin(), stack_.end(), closing);
    std::vector<std::size_t> members(start, stack_.end());
    auto first = std::min_element(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return before(nodes_[a].range, nodes_[b].range);
    });
    std::rotate(members.begin(), first, members.end());
    std::string chain;
    for (std::size_t m : members)
      chain += nodes_[m].label + " (" + formatLocation(nodes_[m].range) + ") -> ";
    chain += nodes_[members.front()].label;
    auto& d = diagnostics_.error("cycle", nodes_[members.front()].range,
                                 "cyclic definition: " + chain);
    for (std::size_t m : members) {
      d.notes.push_back({nodes_[m].range, nodes_[m].label + " is part of the cycle"});
      nodes_[m].state = State::Failed;
    }
  }

  Model& model_;
  Diagnostics& diagnostics_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> stack_;
  std::unordered_map<std::string, std::size_t> paramNode_, argNode_;
};

class ModelBuilder {
 public:
  ModelBuilder(const grammar::Script& script, Model& model, Diagnostics& diagnostics)
      : script_(script), model_(model), diagnostics_(diagnostics) {}

  void build(const std::vector<Override>& overrides) {
    model_.source = script_.source;
    for (const auto& statement : script_.statements)
      std::visit([this](const auto& s) { declare(s); }, statement);
    applyOverrides(overrides);
    checkAtClauses();
    ValueGraph graph(model_, diagnostics_);
    graph.evaluateAll();
    graph.reportNonPositiveSizes();
    graph.reportUnmodelledSizes(model_.units);
    for (const auto& statement : script_.statements)
      if (auto* c = std::get_if<grammar::ConstraintStmt>(&statement)) addConstraint(*c, graph);
    evaluateAtClauses(graph);
  }

 private:
  void declare(const grammar::UnitsStmt& s) {
    if (unitsRange_) {
      diagnostics_.error("duplicate-units", s.range, "the units are already set")
          .notes.push_back({*unitsRange_, "set here"});
      return;
    }
    unitsRange_ = s.range;
    static const std::map<std::string, Units> names{
        {"mm", Units::Mm}, {"cm", Units::Cm}, {"m", Units::M}, {"in", Units::In}};
    auto it = names.find(s.unit.text);
    if (it == names.end()) {
      diagnostics_.error("unknown-units", s.unit.range,
                         "unknown units '" + s.unit.text + "' (expected mm, cm, m or in)");
      return;
    }
    model_.units = it->second;
  }

  void declare(const grammar::ParamStmt& s) {
    if (auto existing = model_.findParam(s.name.text)) {
      diagnostics_.error("duplicate-param", s.name.range,
                         "parameter '" + s.name.text + "' is already defined")
          .notes.push_back({model_.params[existing->v].range, "first defined here"});
      return;
    }
    model_.params.push_back({s.name.text, s.value, s.name.range, 0});
  }

  void declare(const grammar::FeatureStmt& s) {
    auto kind = kindFromName(s.kind.text);
    if (!kind) {
      std::vector<std::string_view> kinds;
      for (const auto& k : kKinds) kinds.push_back(k.name);
      diagnostics_.error("unknown-kind", s.kind.range,
                         "unknown feature kind '" + s.kind.text + "' (kinds: " + joinNames(kinds) +
                             ")");
      return;
    }
    if (auto existing = model_.findFeature(s.name.text)) {
      diagnostics_.error("duplicate-feature", s.name.range,
                         "feature '" + s.name.text + "' is already defined")
          .notes.push_back({model_.feature(*existing).nameRange, "first defined here"});
      return;
    }
    Feature f;
    f.name = s.name.text;
    f.kind = *kind;
    f.nameRange = s.name.range;
    f.range = s.range;
    f.args = featureArgs(s, *kind);
    model_.features.push_back(std::move(f));
    featureStmts_.push_back(&s);
  }

  void declare(const grammar::ConstraintStmt&) {}  // after every feature is known

  void declare(const grammar::AnalysisBlock& s) { model_.analysis.push_back(s); }

  // The arguments in canonical order; unknown, repeated and missing ones are
  // errors. A missing argument keeps a slot without expression.
  std::vector<FeatureArg> featureArgs(const grammar::FeatureStmt& s, FeatureKind kind) {
    const auto& names = argumentNames(kind);
    std::vector<FeatureArg> args;
    for (auto name : names) args.push_back({std::string(name), nullptr, s.name.range, 0});
    for (const auto& a : s.args) {
      std::string canonical = canonicalArgName(kind, a.name.text);
      auto slot = std::find_if(args.begin(), args.end(),
                               [&](const FeatureArg& f) { return f.name == canonical; });
      if (slot == args.end()) {
        diagnostics_.error("unknown-argument", a.name.range,
                           std::string(kindName(kind)) + " has no argument '" + a.name.text +
                               "' (its arguments: " + joinNames(names) + ")");
      } else if (slot->expr) {
        diagnostics_.error("duplicate-argument", a.name.range,
                           "argument '" + canonical + "' is given twice")
            .notes.push_back({slot->range, "first given here"});
      } else {
        slot->expr = a.value;
        slot->range = a.name.range;
      }
    }
    for (const auto& a : args)
      if (!a.expr)
        diagnostics_.error("missing-argument", s.name.range,
                           std::string(kindName(kind)) + " '" + s.name.text +
                               "' is missing argument '" + a.name + "'");
    return args;
  }

  void applyOverrides(const std::vector<Override>& overrides) {
    for (const auto& o : overrides) {
      if (FeatureArg* arg = findArg(o.name)) {
        arg->expr = o.expr;
        continue;
      }
      auto p = model_.findParam(o.name);
      if (!p) throw std::invalid_argument("nothing to override named '" + o.name + "'");
      model_.params[p->v].expr = o.expr;
    }
  }

  // FEATURE.ARG, by its canonical name; null for a parameter name.
  FeatureArg* findArg(const std::string& name) {
    auto dot = name.find('.');
    if (dot == std::string::npos) return nullptr;
    auto id = model_.findFeature(name.substr(0, dot));
    if (!id) return nullptr;
    Feature& f = model_.features[id->v];
    std::string arg = canonicalArgName(f.kind, name.substr(dot + 1));
    for (auto& a : f.args)
      if (a.name == arg && a.expr) return &a;
    return nullptr;
  }

  void checkAtClauses() {
    for (std::size_t i = 1; i < featureStmts_.size(); ++i)
      if (featureStmts_[i]->at)
        diagnostics_.error("at-not-root", featureStmts_[i]->atRange,
                           "only the first feature (the root) may have 'at'; place '" +
                               featureStmts_[i]->name.text + "' by constraints");
  }

  void evaluateAtClauses(ValueGraph& graph) {
    if (featureStmts_.empty() || !featureStmts_[0]->at) return;
    std::array<double, 3> at{};
    for (int i = 0; i < 3; ++i) {
      auto v = evaluateExpression(
          *(*featureStmts_[0]->at)[i], [&](const grammar::Expr& r) { return graph.resolve(r); },
          diagnostics_);
      if (!v) return;
      at[i] = *v;
    }
    model_.features[0].at = at;
    model_.features[0].atRange = featureStmts_[0]->atRange;
  }

  std::optional<FeatureId> resolveFeature(const grammar::Name& name) {
    auto id = model_.findFeature(name.text);
    if (!id) diagnostics_.error("unknown-feature", name.range, "unknown feature '" + name.text + "'");
    return id;
  }

  std::optional<Entity> resolveEntity(const grammar::EntityRef& ref, FeatureId feature) {
    const Feature& f = model_.feature(feature);
    auto entity = entityFromName(ref.entity.text);
    if (!entity || !shapeHasEntity(f.shape(), *entity)) {
      std::string names = f.shape() == Shape::Box ? "left, right, front, back, bottom, top"
                                                   : "bottom, top, axis";
      diagnostics_.error("unknown-entity", ref.entity.range,
                         std::string(kindName(f.kind)) + " '" + f.name + "' has no entity '" +
                             ref.entity.text + "' (its entities: " + names + ")");
      return std::nullopt;
    }
    if (*entity == Entity::Side) {
      diagnostics_.error("side-constraint", ref.entity.range,
                         "'" + ref.feature.text + ".side' is not planar and cannot be constrained; a " +
                             std::string(kindName(f.kind)) + " is placed by its bottom, top or axis");
      return std::nullopt;
    }
    return entity;
  }

  void addConstraint(const grammar::ConstraintStmt& s, ValueGraph& graph) {
    auto a = resolveFeature(s.a.feature);
    auto b = resolveFeature(s.b.feature);
    std::optional<Entity> ea, eb;
    if (a) ea = resolveEntity(s.a, *a);
    if (b) eb = resolveEntity(s.b, *b);
    std::optional<double> offset = 0.0;
    if (s.offset)
      offset = evaluateExpression(
          *s.offset, [&](const grammar::Expr& r) { return graph.resolve(r); }, diagnostics_);
    if (!ea || !eb || !offset) return;
    const bool position = s.kind == grammar::ConstraintStmt::Kind::Position;
    if (*eb == Entity::Axis) {
      diagnostics_.error("axis-reference", s.b.entity.range,
                         "an axis can only be the placed side (the first) of a 'position'");
      return;
    }
    if (*ea == Entity::Axis && !position) {
      diagnostics_.error("axis-attach", s.a.entity.range,
                         "an axis cannot be attached; use 'position " + s.a.feature.text +
                             ".axis to ...' to place it in a plane");
      return;
    }
    if (*a == *b) {
      diagnostics_.error("self-constraint", s.b.feature.range,
                         "'" + s.a.feature.text + "' is constrained to itself");
      return;
    }
    if (a->v == 0) {
      diagnostics_.error("constrained-root", s.a.feature.range,
                         "'" + s.a.feature.text +
                             "' is the root (the first feature) and cannot be constrained; "
                             "constrain the other feature to it instead");
      return;
    }
    model_.constraints.push_back({position ? ConstraintKind::Position : ConstraintKind::Attach, *a,
                                  *b, *ea, *eb, s.aligned, *offset, s.range});
  }

  const grammar::Script& script_;
  Model& model_;
  Diagnostics& diagnostics_;
  std::optional<SourceRange> unitsRange_;
  std::vector<const grammar::FeatureStmt*> featureStmts_;  // parallel to model_.features
};

}  // namespace

ModelResult buildModel(const grammar::Script& script, const std::vector<Override>& overrides) {
  ModelResult result;
  ModelBuilder(script, result.model, result.diagnostics).build(overrides);
  return result;
}

const grammar::Expr* findOverrideTarget(const grammar::Script& script, const std::string& name) {
  auto dot = name.find('.');
  for (const auto& statement : script.statements) {
    if (auto* p = std::get_if<grammar::ParamStmt>(&statement))
      if (dot == std::string::npos && p->name.text == name) return p->value.get();
    auto* f = std::get_if<grammar::FeatureStmt>(&statement);
    if (!f || dot == std::string::npos || f->name.text != name.substr(0, dot)) continue;
    auto kind = kindFromName(f->kind.text);
    if (!kind) return nullptr;
    std::string arg = canonicalArgName(*kind, name.substr(dot + 1));
    for (const auto& a : f->args)
      if (canonicalArgName(*kind, a.name.text) == arg) return a.value.get();
  }
  return nullptr;
}

std::optional<double> evaluate(const Model& model, const grammar::Expr& expr,
                               Diagnostics& diagnostics) {
  return evaluateExpression(
      expr,
      [&](const grammar::Expr& r) -> std::optional<double> {
        if (r.kind == grammar::Expr::Kind::Param) {
          if (auto p = model.findParam(r.name)) return model.params[p->v].value;
          diagnostics.error("unknown-param", r.range, "unknown parameter '" + r.name + "'");
          return std::nullopt;
        }
        auto f = model.findFeature(r.name);
        if (!f) {
          diagnostics.error("unknown-feature", r.range, "unknown feature '" + r.name + "'");
          return std::nullopt;
        }
        const Feature& feature = model.feature(*f);
        std::string member = canonicalArgName(feature.kind, r.member);
        for (const auto& a : feature.args)
          if (a.name == member) return a.value;
        diagnostics.error("unknown-member", r.range,
                          "'" + r.name + "' has no parameter '" + r.member + "'");
        return std::nullopt;
      },
      diagnostics);
}

}  // namespace featc::kernel
