#include "kernel/placement.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/number.hpp"
#include "kernel/expression.hpp"

namespace featc::kernel {

Box3 localBox(const Feature& feature) {
  auto e = feature.extent();
  if (feature.shape() == Shape::Box) return {{0, 0, 0}, {e[0], e[1], e[2]}};
  double r = feature.arg("radius");
  return {{-r, -r, 0}, {r, r, e[2]}};
}

Box3 worldBox(const Feature& feature, const Frame& frame) {
  return worldBox(localBox(feature), frame);
}

namespace {

using IVec3 = std::array<int, 3>;

constexpr char kAxisNames[] = {'x', 'y', 'z'};

IVec3 rotate(const Rotation& r, const IVec3& v) {
  IVec3 w{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w[i] += r[i][j] * v[j];
  return w;
}

int dot(const IVec3& a, const IVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The 24 rotations mapping coordinate axes to coordinate axes: the signed
// permutation matrices of determinant +1.
std::vector<Rotation> axisRotations() {
  std::vector<Rotation> result;
  int perm[3] = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Rotation r{};
      for (int i = 0; i < 3; ++i) r[i][perm[i]] = (signs >> i) & 1 ? -1 : 1;
      int det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
      if (det == 1) result.push_back(r);
    }
  } while (std::next_permutation(perm, perm + 3));
  return result;
}

// Orders candidate rotations by LANGUAGE.md section 4: smallest angle first
// (a larger trace is a smaller angle); then rotations about x, y, z, +90
// before -90; then the lexicographically largest matrix.
struct RotationRank {
  int negTrace;
  int axisRank;  // 0..5 for x+ x- y+ y- z+ z-, 6 for any other axis
  Rotation negMatrix;
  auto operator<=>(const RotationRank&) const = default;
};

RotationRank rankOf(const Rotation& r) {
  RotationRank rank{-(r[0][0] + r[1][1] + r[2][2]), 6, {}};
  for (int axis = 0; axis < 3; ++axis) {
    if (r[axis][axis] != 1 || r == kIdentity) continue;
    // +90 about x maps y to z: r[z][y] == 1; likewise for y (z to x) and z (x to y).
    int from = (axis + 1) % 3, to = (axis + 2) % 3;
    rank.axisRank = 2 * axis + (r[to][from] == -1 ? 1 : 0);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rank.negMatrix[i][j] = -r[i][j];
  return rank;
}

const std::vector<Rotation>& rotationsInPreferenceOrder() {
  static const std::vector<Rotation> sorted = [] {
    auto all = axisRotations();
    std::sort(all.begin(), all.end(),
              [](const Rotation& a, const Rotation& b) { return rankOf(a) < rankOf(b); });
    return all;
  }();
  return sorted;
}

// Outward normal of a face (or direction of the axis) in the local frame.
IVec3 localDirection(Entity e) {
  switch (e) {
    case Entity::Left: return {-1, 0, 0};
    case Entity::Right: return {1, 0, 0};
    case Entity::Front: return {0, -1, 0};
    case Entity::Back: return {0, 1, 0};
    case Entity::Bottom: return {0, 0, -1};
    case Entity::Top: return {0, 0, 1};
    case Entity::Axis:
    case Entity::Side: return {0, 0, 1};  // a side is never constrained (kernel/model.cpp)
  }
  return {0, 0, 1};
}

// A point of the face's plane (of the axis line) in the local frame.
Vec3 localPoint(const Feature& f, Entity e) {
  auto ext = f.extent();
  switch (e) {
    case Entity::Right: return {ext[0], 0, 0};
    case Entity::Back: return {0, ext[1], 0};
    case Entity::Top: return {0, 0, ext[2]};
    default: return {0, 0, 0};
  }
}

// Whether the normal condition of constraint c holds when its placed feature
// has world rotation `ra` and its reference `rb`.
bool normalConditionHolds(const Constraint& c, const Rotation& ra, const Rotation& rb) {
  IVec3 na = rotate(ra, localDirection(c.entityA));
  IVec3 nb = rotate(rb, localDirection(c.entityB));
  if (c.entityA == Entity::Axis) return dot(na, nb) == 0;
  if (c.kind == ConstraintKind::Position) return std::abs(dot(na, nb)) == 1;
  return dot(na, nb) == (c.aligned ? 1 : -1);
}

class PlacementSolver {
 public:
  PlacementSolver(const Model& model, PlacementResult& result)
      : model_(model), frames_(result.placement.frames), diagnostics_(result.diagnostics) {
    frames_.assign(model.features.size(), Frame{});
    state_.assign(model.features.size(), State::Unplaced);
    constraintsOf_.resize(model.features.size());
    for (std::uint32_t c = 0; c < model.constraints.size(); ++c)
      constraintsOf_[model.constraints[c].a.v].push_back(c);
    tooFar_.assign(model.features.size(), false);
    findSmallestSize();
  }

  void solve() {
    if (model_.features.empty()) return;
    const Feature& root = model_.features[0];
    if (root.at) frames_[0].origin = *root.at;
    state_[0] = State::Placed;
    const SourceRange& rootSource = root.at ? root.atRange : root.nameRange;
    checkPrecision(FeatureId{0}, {rootSource, rootSource, rootSource}, {});
    for (std::uint32_t f = 1; f < model_.features.size(); ++f) place(FeatureId{f});
  }

 private:
  enum class State { Unplaced, Placing, Placed, Failed };

  // Places `f` after every feature it is constrained to (dependency order).
  bool place(FeatureId f) {
    switch (state_[f.v]) {
      case State::Placed: return true;
      case State::Failed: return false;
      case State::Placing: reportCycle(f); return false;
      case State::Unplaced: break;
    }
    state_[f.v] = State::Placing;
    chain_.push_back(f);
    bool referencesPlaced = true;
    for (auto c : constraintsOf_[f.v])
      referencesPlaced = place(model_.constraints[c].b) && referencesPlaced;
    chain_.pop_back();
    if (state_[f.v] == State::Failed) return false;  // marked by a cycle report
    bool ok = referencesPlaced && placeFeature(f);
    state_[f.v] = ok ? State::Placed : State::Failed;
    return ok;
  }

  void reportCycle(FeatureId closing) {
    auto start = std::find(chain_.begin(), chain_.end(), closing);
    std::string names;
    for (auto it = start; it != chain_.end(); ++it) names += model_.feature(*it).name + " -> ";
    names += model_.feature(closing).name;
    const Constraint& first = model_.constraint(ConstraintId{constraintsOf_[closing.v].front()});
    auto& d = diagnostics_.error("placement-cycle", first.range,
                                 "features are placed relative to each other in a cycle: " + names);
    for (auto it = start; it != chain_.end(); ++it) {
      for (auto c : constraintsOf_[it->v]) {
        const Constraint& constraint = model_.constraints[c];
        if (std::find(start, chain_.end(), constraint.b) != chain_.end())
          d.notes.push_back({constraint.range, "'" + model_.feature(*it).name + "' is placed by '" +
                                                   model_.feature(constraint.b).name + "' here"});
      }
      state_[it->v] = State::Failed;
    }
  }

  bool placeFeature(FeatureId f) {
    const auto& constraints = constraintsOf_[f.v];
    const Feature& feature = model_.feature(f);
    if (constraints.empty()) {
      diagnostics_.warning("unconstrained", feature.nameRange,
                           "'" + feature.name +
                               "' has no constraints; it is placed like the root, at the origin");
      return true;
    }
    FeatureId parent = parentOf(f);
    auto rotation = chooseRotation(f, parent);
    if (!rotation) return false;
    frames_[f.v].rotation = *rotation;
    return solveTranslation(f, parent);
  }

  // The feature the first attach names, else the first constraint's.
  FeatureId parentOf(FeatureId f) const {
    for (auto c : constraintsOf_[f.v])
      if (model_.constraints[c].kind == ConstraintKind::Attach) return model_.constraints[c].b;
    return model_.constraints[constraintsOf_[f.v].front()].b;
  }

  bool holdsAll(const Rotation& world, const std::vector<std::uint32_t>& constraints) const {
    return std::all_of(constraints.begin(), constraints.end(), [&](std::uint32_t c) {
      const Constraint& constraint = model_.constraints[c];
      return normalConditionHolds(constraint, world, frames_[constraint.b.v].rotation);
    });
  }

  std::optional<Rotation> chooseRotation(FeatureId f, FeatureId parent) {
    const auto& constraints = constraintsOf_[f.v];
    const Rotation& parentRotation = frames_[parent.v].rotation;
    for (const Rotation& relative : rotationsInPreferenceOrder()) {
      Rotation world = multiply(parentRotation, relative);
      if (holdsAll(world, constraints)) return world;
    }
    reportRotationConflict(f);
    return std::nullopt;
  }

  // Names the first constraint that no rotation can satisfy together with
  // those before it, and an earlier one it conflicts with.
  void reportRotationConflict(FeatureId f) {
    const auto& constraints = constraintsOf_[f.v];
    auto satisfiable = [&](const std::vector<std::uint32_t>& subset) {
      const Rotation& parentRotation = frames_[parentOf(f).v].rotation;
      return std::any_of(rotationsInPreferenceOrder().begin(), rotationsInPreferenceOrder().end(),
                         [&](const Rotation& r) {
                           return holdsAll(multiply(parentRotation, r), subset);
                         });
    };
    std::size_t later = 1;
    while (later < constraints.size() &&
           satisfiable({constraints.begin(), constraints.begin() + later + 1}))
      ++later;
    std::size_t earlier = 0;
    while (earlier + 1 < later && satisfiable({constraints[earlier], constraints[later]})) ++earlier;
    const Constraint& a = model_.constraints[constraints[earlier]];
    const Constraint& b = model_.constraints[constraints[later]];
    diagnostics_.error("inconsistent-constraints", b.range,
                       "no orientation of '" + model_.feature(f).name +
                           "' satisfies this constraint together with the one at " +
                           formatLocation(a.range))
        .notes.push_back({a.range, "conflicting constraint"});
  }

  // Every constraint fixes the origin along the world axis of its reference
  // face's normal; agreeing values are redundant, different ones conflict.
  bool solveTranslation(FeatureId f, FeatureId parent) {
    Frame& frame = frames_[f.v];
    const Feature& feature = model_.feature(f);
    std::array<std::optional<std::uint32_t>, 3> fixedBy{};
    std::array<SourceRange, 3> sourceOf{};
    std::array<FeatureId, 3> referenceOf{};
    bool ok = true;
    for (auto c : constraintsOf_[f.v]) {
      const Constraint& constraint = model_.constraints[c];
      const Frame& ref = frames_[constraint.b.v];
      IVec3 m = rotate(ref.rotation, localDirection(constraint.entityB));
      int axis = m[0] ? 0 : m[1] ? 1 : 2;
      int sign = m[axis];
      double planeB = sign * ref.toWorld(localPoint(model_.feature(constraint.b), constraint.entityB))[axis];
      Vec3 offsetA = frame.directionToWorld(localPoint(feature, constraint.entityA));
      double origin = sign * (planeB - constraint.offset) - offsetA[axis];
      if (!fixedBy[axis]) {
        frame.origin[axis] = origin;
        fixedBy[axis] = c;
        sourceOf[axis] = constraint.range;
        referenceOf[axis] = constraint.b;
        continue;
      }
      double fixed = frame.origin[axis];
      if (std::abs(fixed - origin) <= 1e-9 * std::max({1.0, std::abs(fixed), std::abs(origin)}))
        continue;
      const Constraint& first = model_.constraints[*fixedBy[axis]];
      diagnostics_.error("inconsistent-constraints", constraint.range,
                         "this constraint contradicts the one at " + formatLocation(first.range) +
                             ": they put the origin of '" + feature.name + "' at " +
                             kAxisNames[axis] + " = " + formatNumber(origin) + " and " +
                             kAxisNames[axis] + " = " + formatNumber(fixed))
          .notes.push_back({first.range, "conflicting constraint"});
      ok = false;
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (fixedBy[axis]) continue;
      frame.origin[axis] = frames_[parent.v].origin[axis];
      sourceOf[axis] = feature.nameRange;
      referenceOf[axis] = parent;
      diagnostics_.warning("free-direction", feature.nameRange,
                           "the position of '" + feature.name + "' along world " +
                               kAxisNames[axis] + " is not constrained; it takes the " +
                               kAxisNames[axis] + " of its parent '" +
                               model_.feature(parent).name + "' (" +
                               formatNumber(frame.origin[axis]) + ")");
    }
    if (ok) checkPrecision(f, sourceOf, referenceOf);
    return ok;
  }

  void findSmallestSize() {
    for (const Feature& feature : model_.features)
      for (const FeatureArg& arg : feature.args)
        if (!smallestSize_ || arg.value < smallestSize_->value) {
          smallestSize_ = &arg;
          smallestSizeOwner_ = &feature;
        }
  }

  // A coordinate far from the origin for the model's sizes leaves too few of
  // a double's digits for its smallest feature (docs/language.md, *Limits*).
  // Reported once, where the distance comes in: at the `at`, or at the
  // constraint whose reference was still within range.
  void checkPrecision(FeatureId f, const std::array<SourceRange, 3>& sourceOf,
                      const std::array<FeatureId, 3>& referenceOf) {
    if (!smallestSize_) return;
    double limit = std::min(kLargestSize, kLargestCoordinateRatio * smallestSize_->value);
    const Feature& feature = model_.feature(f);
    Box3 box = worldBox(feature, frames_[f.v]);
    for (int axis = 0; axis < 3; ++axis) {
      double far = std::max(std::abs(box.min[axis]), std::abs(box.max[axis]));
      if (!(far > limit)) continue;
      tooFar_[f.v] = true;
      if (f.v != 0 && tooFar_[referenceOf[axis].v]) return;
      diagnostics_.error("coordinate-precision", sourceOf[axis],
                         "this puts '" + feature.name + "' " + withUnits(far) +
                             " from the origin along " + kAxisNames[axis] +
                             ", farther than featc holds its sizes to precision: " +
                             precisionLimitText(limit));
      return;
    }
  }

  std::string precisionLimitText(double limit) const {
    if (limit == kLargestSize) return "at most " + withUnits(kLargestSize);
    return "at most " + withUnits(limit) + ", " + formatNumber(kLargestCoordinateRatio) +
           " times the smallest size ('" + smallestSizeOwner_->name + "." + smallestSize_->name +
           "' = " + withUnits(smallestSize_->value) + ")";
  }

  std::string withUnits(double value) const { return formatLength(value, model_.units); }

  const Model& model_;
  std::vector<Frame>& frames_;
  Diagnostics& diagnostics_;
  std::vector<State> state_;
  std::vector<std::vector<std::uint32_t>> constraintsOf_;
  std::vector<FeatureId> chain_;
  const FeatureArg* smallestSize_ = nullptr;
  const Feature* smallestSizeOwner_ = nullptr;
  std::vector<bool> tooFar_;  // by FeatureId: beyond the precision limit
};

}  // namespace

PlacementResult solvePlacement(const Model& model) {
  PlacementResult result;
  PlacementSolver(model, result).solve();
  return result;
}

}  // namespace featc::kernel
