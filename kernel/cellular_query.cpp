// The exact point query: each feature's inverse frame and local bounds, with a
// uniform grid over the world boxes so a point tests only the features near it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/cellular.hpp"

namespace featc::kernel {

namespace {

// About this many features per bin when they are spread evenly.
constexpr double kFeaturesPerBin = 0.5;
constexpr int kMaxBinsPerAxis = 64;

}  // namespace

PointQuery::PointQuery(const Model& model, const Placement& placement, double tolerance)
    : tolerance_(tolerance) {
  std::vector<std::pair<FeatureId, Box3>> owning;
  for (std::uint32_t i = 0; i < model.features.size(); ++i)
    owning.emplace_back(FeatureId{i}, localBox(model.features[i]));
  index(model, placement, owning);
}

PointQuery::PointQuery(const Model& model, const Placement& placement, const std::vector<AnalysisPiece>& solids,
                       double tolerance)
    : tolerance_(tolerance) {
  std::vector<std::pair<FeatureId, Box3>> owning;
  for (const AnalysisPiece& piece : solids)
    if (piece.dimension == AnalysisPiece::Dimension::Solid) owning.emplace_back(piece.feature, piece.local);
  index(model, placement, owning);
}

void PointQuery::index(const Model& model, const Placement& placement,
                       const std::vector<std::pair<FeatureId, Box3>>& owning) {
  // Every feature has an extent, so that FeatureId indexes them; only the
  // owning ones enter the grid.
  for (std::size_t i = 0; i < model.features.size(); ++i) {
    const Frame& frame = placement.frames.at(i);
    extents_.push_back({transposed(frame.rotation), frame.origin, model.features[i].shape(),
                        localBox(model.features[i]), model.features[i].nature(), {{1, 1, 1}, {0, 0, 0}}});
  }
  std::vector<Box3> boxes;
  for (const auto& [feature, local] : owning) {
    LocalExtent& extent = extents_.at(feature.v);
    extent.local = local;
    owning_.push_back(feature.v);
    boxes.push_back(worldBox(local, placement.frames.at(feature.v)));
    extent.world = boxes.back();
    for (int a = 0; a < 3; ++a) {
      extent.world.min[a] -= 2 * tolerance_;
      extent.world.max[a] += 2 * tolerance_;
    }
  }
  if (boxes.empty()) return;

  Box3 all = boxes[0];
  for (const auto& box : boxes)
    for (int a = 0; a < 3; ++a) {
      all.min[a] = std::min(all.min[a], box.min[a] - tolerance_);
      all.max[a] = std::max(all.max[a], box.max[a] + tolerance_);
    }
  int perAxis = static_cast<int>(std::ceil(std::cbrt(boxes.size() / kFeaturesPerBin)));
  perAxis = std::clamp(perAxis, 1, kMaxBinsPerAxis);
  gridMin_ = all.min;
  for (int a = 0; a < 3; ++a) {
    double span = all.max[a] - all.min[a];
    bins_[a] = span > 0 ? perAxis : 1;
    binsPerUnit_[a] = span > 0 ? bins_[a] / span : 1;
  }
  grid_.resize(static_cast<std::size_t>(bins_[0]) * bins_[1] * bins_[2]);
  auto bin = [&](double v, int a) {
    return std::clamp(static_cast<int>(std::floor((v - gridMin_[a]) * binsPerUnit_[a])), 0,
                      bins_[a] - 1);
  };
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    std::array<int, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = bin(boxes[k].min[a] - tolerance_, a);
      hi[a] = bin(boxes[k].max[a] + tolerance_, a);
    }
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z)
          grid_[(static_cast<std::size_t>(z) * bins_[1] + y) * bins_[0] + x].push_back(owning[k].first.v);
  }
}

const std::vector<std::uint32_t>& PointQuery::candidates(const Vec3& p) const {
  if (grid_.empty()) return none_;
  std::array<int, 3> at;
  for (int a = 0; a < 3; ++a) {
    double cell = std::floor((p[a] - gridMin_[a]) * binsPerUnit_[a]);
    // A point on the far side of the grid's last bin still belongs to it.
    if (cell < 0 || cell > bins_[a]) return none_;
    at[a] = std::min(static_cast<int>(cell), bins_[a] - 1);
  }
  return grid_[(static_cast<std::size_t>(at[2]) * bins_[1] + at[1]) * bins_[0] + at[0]];
}

Vec3 PointQuery::localPoint(const LocalExtent& e, const Vec3& p) {
  Vec3 d{p[0] - e.origin[0], p[1] - e.origin[1], p[2] - e.origin[2]};
  Vec3 local;
  for (int i = 0; i < 3; ++i)
    local[i] = e.toLocal[i][0] * d[0] + e.toLocal[i][1] * d[1] + e.toLocal[i][2] * d[2];
  return local;
}

bool PointQuery::holds(const LocalExtent& e, const Vec3& p) const {
  for (int a = 0; a < 3; ++a)
    if (p[a] < e.world.min[a] || p[a] > e.world.max[a]) return false;
  Vec3 local = localPoint(e, p);
  double t = tolerance_;
  const Box3& box = e.local;
  if (local[2] < box.min[2] - t || local[2] > box.max[2] + t) return false;
  if (e.shape == Shape::Box)
    return local[0] >= box.min[0] - t && local[0] <= box.max[0] + t && local[1] >= box.min[1] - t &&
           local[1] <= box.max[1] + t;
  double r = box.max[0] + t;
  return local[0] * local[0] + local[1] * local[1] <= r * r;
}

double PointQuery::outside(const LocalExtent& e, const Vec3& p) {
  Vec3 local = localPoint(e, p);
  const Box3& box = e.local;
  double height = std::max(box.min[2] - local[2], local[2] - box.max[2]);
  if (e.shape == Shape::Cylinder) return std::max(std::hypot(local[0], local[1]) - box.max[0], height);
  return std::max({box.min[0] - local[0], local[0] - box.max[0], box.min[1] - local[1], local[1] - box.max[1], height});
}

void PointQuery::owners(const Vec3& p, std::vector<FeatureId>& out) const {
  out.clear();
  for (std::uint32_t f : candidates(p))
    if (holds(extents_[f], p)) out.push_back(FeatureId{f});
}

std::optional<Nature> PointQuery::natureOf(const std::vector<FeatureId>& owners) const {
  if (owners.empty()) return std::nullopt;
  return extents_[owners.back().v].nature;
}

// Without the grid: a mesh asks this of every element, and a model's few
// features are each rejected by their world box faster than a bin is found.
FeatureId PointQuery::materialFeature(const Vec3& p) const {
  for (auto f = owning_.rbegin(); f != owning_.rend(); ++f)
    if (extents_[*f].nature == Nature::Additive && holds(extents_[*f], p)) return FeatureId{*f};
  FeatureId closest{0};
  double closestDistance = std::numeric_limits<double>::infinity();
  for (auto f = owning_.rbegin(); f != owning_.rend(); ++f) {
    double d = outside(extents_[*f], p);
    if (extents_[*f].nature == Nature::Additive && d < closestDistance) {
      closestDistance = d;
      closest = FeatureId{*f};
    }
  }
  return closest;
}

std::optional<Nature> PointQuery::natureAt(const Vec3& p) const {
  const auto& near = candidates(p);
  for (auto f = near.rbegin(); f != near.rend(); ++f)
    if (holds(extents_[*f], p)) return extents_[*f].nature;
  return std::nullopt;
}

}  // namespace featc::kernel
