// Each feature's inverse frame and local bounds, with a uniform grid over the
// world boxes so that a point tests only the features near it.
#include "mesh/detail/subdomain_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace featc::mesh {

namespace {

// About this many features per bin when they are spread evenly.
constexpr double kFeaturesPerBin = 0.5;
constexpr int kMaxBinsPerAxis = 64;

}  // namespace

SubdomainQuery::SubdomainQuery(const Subdomains& subdomains, double tolerance) : tolerance_(tolerance) {
  // Every feature has an extent, so that SubdomainId indexes them; only the
  // owning ones enter the grid.
  std::vector<Box3> boxes;
  for (std::uint32_t i = 0; i < subdomains.size(); ++i) {
    const SubdomainExtent& s = subdomains[i];
    extents_.push_back({transposed(s.frame.rotation), s.frame.origin, s.shape, s.local, s.nature, {{1, 1, 1}, {0, 0, 0}}});
    if (!s.ownsPoints) continue;
    LocalExtent& extent = extents_.back();
    owning_.push_back(i);
    boxes.push_back(worldBox(s.local, s.frame));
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
          grid_[(static_cast<std::size_t>(z) * bins_[1] + y) * bins_[0] + x].push_back(owning_[k]);
  }
}

const std::vector<std::uint32_t>& SubdomainQuery::candidates(const Vec3& p) const {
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

Vec3 SubdomainQuery::localPoint(const LocalExtent& e, const Vec3& p) {
  Vec3 d{p[0] - e.origin[0], p[1] - e.origin[1], p[2] - e.origin[2]};
  Vec3 local;
  for (int i = 0; i < 3; ++i)
    local[i] = e.toLocal[i][0] * d[0] + e.toLocal[i][1] * d[1] + e.toLocal[i][2] * d[2];
  return local;
}

bool SubdomainQuery::holds(const LocalExtent& e, const Vec3& p) const {
  for (int a = 0; a < 3; ++a)
    if (p[a] < e.world.min[a] || p[a] > e.world.max[a]) return false;
  Vec3 local = localPoint(e, p);
  double t = tolerance_;
  const Box3& box = e.local;
  if (local[2] < box.min[2] - t || local[2] > box.max[2] + t) return false;
  if (e.shape == ExtentShape::Box)
    return local[0] >= box.min[0] - t && local[0] <= box.max[0] + t && local[1] >= box.min[1] - t &&
           local[1] <= box.max[1] + t;
  double r = box.max[0] + t;
  return local[0] * local[0] + local[1] * local[1] <= r * r;
}

double SubdomainQuery::outside(const LocalExtent& e, const Vec3& p) {
  Vec3 local = localPoint(e, p);
  const Box3& box = e.local;
  double height = std::max(box.min[2] - local[2], local[2] - box.max[2]);
  if (e.shape == ExtentShape::Cylinder) return std::max(std::hypot(local[0], local[1]) - box.max[0], height);
  return std::max({box.min[0] - local[0], local[0] - box.max[0], box.min[1] - local[1], local[1] - box.max[1], height});
}

void SubdomainQuery::owners(const Vec3& p, std::vector<SubdomainId>& out) const {
  out.clear();
  for (std::uint32_t f : candidates(p))
    if (holds(extents_[f], p)) out.push_back(SubdomainId{f});
}

std::optional<Nature> SubdomainQuery::natureOf(const std::vector<SubdomainId>& owners) const {
  if (owners.empty()) return std::nullopt;
  return extents_[owners.back().v].nature;
}

// Without the grid: a mesh asks this of every element, and a model's few
// features are each rejected by their world box faster than a bin is found.
SubdomainId SubdomainQuery::materialAt(const Vec3& p) const {
  for (auto f = owning_.rbegin(); f != owning_.rend(); ++f)
    if (extents_[*f].nature == Nature::Additive && holds(extents_[*f], p)) return SubdomainId{*f};
  SubdomainId closest{0};
  double closestDistance = std::numeric_limits<double>::infinity();
  for (auto f = owning_.rbegin(); f != owning_.rend(); ++f) {
    double d = outside(extents_[*f], p);
    if (extents_[*f].nature == Nature::Additive && d < closestDistance) {
      closestDistance = d;
      closest = SubdomainId{*f};
    }
  }
  return closest;
}

std::optional<Nature> SubdomainQuery::natureAt(const Vec3& p) const {
  const auto& near = candidates(p);
  for (auto f = near.rbegin(); f != near.rend(); ++f)
    if (holds(extents_[*f], p)) return extents_[*f].nature;
  return std::nullopt;
}

}  // namespace featc::mesh
