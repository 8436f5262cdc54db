#include "mesh/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace featc::mesh {

FeatureLocator::FeatureLocator(const kernel::Model& model, const kernel::Placement& placement) {
  double largest = 0;
  for (std::size_t i = 0; i < model.features.size(); ++i) {
    const kernel::Feature& f = model.features[i];
    const kernel::Frame& frame = placement.frames.at(i);
    Placed placed{f.shape(), f.nature(), frame, f.extent(), kernel::worldBox(f, frame)};
    if (f.shape() == kernel::Shape::Cylinder) placed.extent = {f.arg("radius"), f.arg("radius"), f.arg("height")};
    for (double e : placed.extent) largest = std::max(largest, e);
    features_.push_back(placed);
  }
  tolerance_ = 1e-6 * largest;
  for (Placed& f : features_)
    for (int j = 0; j < 3; ++j) {
      f.box.min[j] -= 2 * tolerance_;
      f.box.max[j] += 2 * tolerance_;
    }
}

bool FeatureLocator::inBox(const Placed& f, const Vec3& p) {
  for (int j = 0; j < 3; ++j)
    if (p[j] < f.box.min[j] || p[j] > f.box.max[j]) return false;
  return true;
}

double FeatureLocator::outside(const Placed& f, const Vec3& p) {
  // local = rotationᵀ · (p − origin)
  Vec3 d = p - f.frame.origin;
  Vec3 local{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) local[i] += f.frame.rotation[j][i] * d[j];
  double height = std::max(-local[2], local[2] - f.extent[2]);
  if (f.shape == kernel::Shape::Cylinder)
    return std::max(std::hypot(local[0], local[1]) - f.extent[0], height);
  return std::max({-local[0], local[0] - f.extent[0], -local[1], local[1] - f.extent[1], height});
}

// A subtractive feature containing p does not decide: an earlier feature
// holds the material around its cut.
std::uint32_t FeatureLocator::featureAt(const Vec3& p) const {
  for (std::size_t i = features_.size(); i-- > 0;) {
    const Placed& f = features_[i];
    if (f.nature == kernel::Nature::Additive && inBox(f, p) && outside(f, p) <= tolerance_)
      return static_cast<std::uint32_t>(i);
  }
  std::uint32_t closest = 0;
  double closestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = features_.size(); i-- > 0;) {
    double d = outside(features_[i], p);
    if (features_[i].nature == kernel::Nature::Additive && d < closestDistance) {
      closestDistance = d;
      closest = static_cast<std::uint32_t>(i);
    }
  }
  return closest;
}

}  // namespace featc::mesh
