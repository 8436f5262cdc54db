#include "views/analysis_view.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "base/number.hpp"
#include "kernel/expression.hpp"

namespace featc::views {

namespace {

using kernel::ConstraintId;
using kernel::Entity;
using kernel::FeatureId;

// Faces lie on a local axis, at its low (left, front, bottom) or high end.
int faceAxis(Entity e) { return kernel::localAxisOf(e); }
bool isHighSide(Entity e) { return e == Entity::Right || e == Entity::Back || e == Entity::Top; }

// Local axes the abstraction collapses: a plate's dropped one, a beam's two
// cross-section axes.
std::array<bool, 3> collapsedAxes(const FeatureAbstraction& a) {
  std::array<bool, 3> collapsed{false, false, false};
  for (int axis = 0; axis < 3; ++axis) {
    if (a.kind == Abstraction::Plate) collapsed[axis] = axis == a.axis;
    if (a.kind == Abstraction::Beam) collapsed[axis] = axis != a.axis;
  }
  return collapsed;
}

// A movement along one world axis: `amount` along +e[axis].
struct WorldShift {
  int axis = 0;
  double amount = 0;
};

// The outward normal of a face in the world, as (axis, sign).
std::pair<int, int> worldNormal(const Frame& frame, Entity face) {
  int local = faceAxis(face);
  for (int w = 0; w < 3; ++w)
    if (frame.rotation[w][local]) return {w, frame.rotation[w][local] * (isHighSide(face) ? 1 : -1)};
  return {2, 1};
}

std::string faceName(const kernel::Feature& f, Entity e) {
  return f.name + "." + std::string(kernel::entityName(e));
}

bool nearlyEqual(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

class AdjustmentSolver {
 public:
  AdjustmentSolver(const kernel::Model& model, const kernel::Placement& placement,
                   const AbstractionResult& abstraction, AnalysisResult& result)
      : model_(model), placement_(placement), abstraction_(abstraction), result_(result) {
    touching_.resize(model.features.size());
    for (std::uint32_t c = 0; c < model.constraints.size(); ++c) {
      const auto& constraint = model.constraints[c];
      touching_[constraint.a.v].push_back(c);
      touching_[constraint.b.v].push_back(c);
    }
  }

  void solve() {
    reportOmittedReferences();
    for (std::uint32_t c = 0; c < model_.constraints.size() && !conflict_; ++c)
      applyRule(ConstraintId{c});
    if (!conflict_) buildFeatures();
  }

 private:
  struct Side {
    FeatureId feature;
    Entity entity;
  };
  struct Movement {
    double delta;                       // along the face's outward normal
    std::vector<ConstraintId> chain;    // the constraints that led to it
  };

  const FeatureAbstraction& abstractionOf(FeatureId f) const {
    return abstraction_.features[f.v];
  }

  // Subtractive and omitted features are never adjusted and cause none.
  bool takesPart(FeatureId f) const {
    return model_.feature(f).nature() == kernel::Nature::Additive &&
           abstractionOf(f).kind != Abstraction::Omitted;
  }

  // Displaced: moved by the abstraction onto the mid-surface or mid-line.
  bool isDisplaced(const Side& s) const {
    if (s.entity == Entity::Axis) return false;
    auto collapsed = collapsedAxes(abstractionOf(s.feature));
    return collapsed[faceAxis(s.entity)];
  }

  // How far the abstraction moves a displaced face: half the dropped
  // dimension, towards the inside.
  WorldShift displacement(const Side& s) const {
    const auto& f = model_.feature(s.feature);
    double half = f.extent()[faceAxis(s.entity)] / 2;
    auto [axis, sign] = worldNormal(placement_.frame(s.feature), s.entity);
    return {axis, -half * sign};
  }

  double deltaOf(const Side& s, const WorldShift& shift) const {
    auto [axis, sign] = worldNormal(placement_.frame(s.feature), s.entity);
    return axis == shift.axis ? shift.amount * sign : 0;
  }

  std::pair<Side, Side> sidesOf(const kernel::Constraint& c) const {
    return {{c.a, c.entityA}, {c.b, c.entityB}};
  }

  void reportOmittedReferences() {
    for (const auto& c : model_.constraints) {
      if (abstractionOf(c.b).kind != Abstraction::Omitted ||
          abstractionOf(c.a).kind == Abstraction::Omitted)
        continue;
      auto& w = result_.diagnostics.warning(
          "omitted-reference", c.range,
          "'" + model_.feature(c.a).name + "' is constrained to '" + model_.feature(c.b).name +
              "', which the analysis view omits; the constraint holds against the omitted "
              "feature's design geometry");
      if (abstractionOf(c.b).directive)
        w.notes.push_back({*abstractionOf(c.b).directive, "omitted here"});
    }
  }

  // Whether the design keeps the constraint's entities in one plane: only
  // there can abstraction open a gap or an overhang, and only there does a
  // moved face drag the other along.
  static bool isCoplanar(const kernel::Constraint& c) {
    return c.kind == kernel::ConstraintKind::Attach || nearlyEqual(c.offset, 0);
  }

  // The adjustment rule: a constraint between a displaced and an in-place
  // entity moves the in-place face with the displaced one.
  void applyRule(ConstraintId id) {
    const auto& c = model_.constraint(id);
    if (!takesPart(c.a) || !takesPart(c.b) || !isCoplanar(c)) return;
    auto [a, b] = sidesOf(c);
    bool displacedA = isDisplaced(a), displacedB = isDisplaced(b);
    if (displacedA && displacedB) {
      WorldShift sa = displacement(a), sb = displacement(b);
      double gap = std::abs(sa.amount - sb.amount);
      if (!nearlyEqual(gap, 0))
        warnUnbridgeable(c, "both '" + faceName(model_.feature(a.feature), a.entity) + "' and '" +
                                faceName(model_.feature(b.feature), b.entity) +
                                "' lie on mid-surfaces or mid-lines",
                         gap);
      return;
    }
    if (!displacedA && !displacedB) return;
    Side displaced = displacedA ? a : b, inPlace = displacedA ? b : a;
    move(inPlace, displacement(displaced), {id});
  }

  void warnUnbridgeable(const kernel::Constraint& c, const std::string& why, double gap) {
    result_.diagnostics.warning("unbridgeable", c.range,
                                "the analysis view cannot keep this constraint: " + why +
                                    ", leaving a gap of " + formatNumber(gap));
  }

  // Moves a face by `shift` and drags along, transitively, every in-place
  // face the design keeps coplanar with it.
  void move(const Side& start, const WorldShift& shift, std::vector<ConstraintId> chain) {
    std::deque<std::pair<Side, std::vector<ConstraintId>>> pending{{start, std::move(chain)}};
    while (!pending.empty() && !conflict_) {
      auto [side, why] = pending.front();
      pending.pop_front();
      if (side.entity == Entity::Axis) {
        warnUnbridgeable(model_.constraint(why.back()),
                         "'" + faceName(model_.feature(side.feature), side.entity) +
                             "' is an axis and cannot follow the face it is constrained to",
                         std::abs(shift.amount));
        continue;
      }
      if (!record(side, deltaOf(side, shift), why)) continue;
      for (auto c : touching_[side.feature.v]) {
        const auto& constraint = model_.constraints[c];
        if (!isCoplanar(constraint) || !takesPart(constraint.a) || !takesPart(constraint.b))
          continue;
        auto [a, b] = sidesOf(constraint);
        bool fromA = a.feature == side.feature && a.entity == side.entity;
        bool fromB = b.feature == side.feature && b.entity == side.entity;
        if (!fromA && !fromB) continue;
        Side other = fromA ? b : a;
        if (isDisplaced(other)) continue;  // displaced faces never move
        auto next = why;
        next.push_back(ConstraintId{c});
        pending.push_back({other, next});
      }
    }
  }

  // False when the face already has this movement (nothing new to drag) or
  // a conflicting one (reported).
  bool record(const Side& side, double delta, const std::vector<ConstraintId>& why) {
    auto key = std::pair(side.feature.v, side.entity);
    auto existing = moved_.find(key);
    if (existing == moved_.end()) {
      moved_.emplace(key, Movement{delta, why});
      order_.push_back(key);
      return true;
    }
    if (nearlyEqual(existing->second.delta, delta)) return false;
    reportConflict(side, existing->second, Movement{delta, why});
    return false;
  }

  void reportConflict(const Side& side, const Movement& first, const Movement& second) {
    std::string face = faceName(model_.feature(side.feature), side.entity);
    const auto& at = model_.constraint(second.chain.front());
    auto& e = result_.diagnostics.error(
        "conflicting-adjustments", at.range,
        "conflicting adjustments of '" + face + "': " + signedNumber(first.delta) + " (from " +
            formatLocation(model_.constraint(first.chain.front()).range) + ") and " +
            signedNumber(second.delta) + " (from " + formatLocation(at.range) +
            "); no analysis view can keep both");
    std::vector<ConstraintId> involved = first.chain;
    involved.insert(involved.end(), second.chain.begin(), second.chain.end());
    std::sort(involved.begin(), involved.end());
    involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
    for (auto c : involved)
      e.notes.push_back({model_.constraint(c).range, "constraint involved"});
    conflict_ = true;
  }

  static std::string signedNumber(double v) {
    return (v > 0 ? "+" : "") + formatNumber(v);
  }

  void buildFeatures() {
    auto& features = result_.view.features;
    for (std::uint32_t i = 0; i < model_.features.size(); ++i) {
      const auto& f = model_.features[i];
      features.push_back({abstraction_.features[i], kernel::localBox(f), {}});
    }
    for (const auto& key : order_) {
      const Movement& m = moved_.at(key);
      auto& af = features[key.first];
      int axis = faceAxis(key.second);
      if (isHighSide(key.second))
        af.local.max[axis] += m.delta;
      else
        af.local.min[axis] -= m.delta;
      af.adjustments.push_back({key.second, m.delta, m.chain.back()});
    }
    for (std::uint32_t i = 0; i < features.size(); ++i) {
      auto& af = features[i];
      auto collapsed = collapsedAxes(af.abstraction);
      auto& [lo, hi] = af.local;
      bool emptied = false;
      for (int axis = 0; axis < 3; ++axis) {
        if (collapsed[axis]) lo[axis] = hi[axis] = (lo[axis] + hi[axis]) / 2;
        emptied = emptied || (!collapsed[axis] && hi[axis] - lo[axis] <= 0);
      }
      if (emptied) reportEmptied(FeatureId{i});
    }
  }

  void reportEmptied(FeatureId f) {
    result_.diagnostics.error("adjusted-non-positive", model_.feature(f).nameRange,
                              "the analysis view's adjustments leave '" + model_.feature(f).name +
                                  "' with no extent left along one of its dimensions");
  }

  const kernel::Model& model_;
  const kernel::Placement& placement_;
  const AbstractionResult& abstraction_;
  AnalysisResult& result_;
  std::vector<std::vector<std::uint32_t>> touching_;
  std::map<std::pair<std::uint32_t, Entity>, Movement> moved_;
  std::vector<std::pair<std::uint32_t, Entity>> order_;
  bool conflict_ = false;
};

}  // namespace

AnalysisResult deriveAnalysisView(const kernel::Model& model, const kernel::Placement& placement,
                                  const AbstractionResult& abstraction) {
  AnalysisResult result;
  result.view.settings = abstraction.settings;
  AdjustmentSolver(model, placement, abstraction, result).solve();
  return result;
}

std::vector<std::pair<std::string, double>> analysisDims(const kernel::Feature& feature,
                                                         const AnalysisFeature& analysis) {
  std::vector<std::pair<std::string, double>> dims;
  for (const auto& arg : feature.args) {
    const auto& [lo, hi] = analysis.local;
    int axis = arg.name == "width" || arg.name == "radius" ? 0 : arg.name == "length" ? 1 : 2;
    double extent = hi[axis] - lo[axis];
    dims.push_back({arg.name, arg.name == "radius" ? extent / 2 : extent});
  }
  return dims;
}

}  // namespace featc::views
