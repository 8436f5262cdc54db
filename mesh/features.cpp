#include "mesh/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace featc::mesh {

FeatureLocator::FeatureLocator(const kernel::Model& model, const kernel::Placement& placement) {
  double largest = 0;
  for (std::size_t i = 0; i < model.features.size(); ++i) {
    const kernel::Feature& f = model.features[i];
    Placed placed{f.shape(), f.nature(), placement.frames.at(i), f.extent()};
    if (f.shape() == kernel::Shape::Cylinder) placed.extent = {f.arg("radius"), f.arg("radius"), f.arg("height")};
    for (double e : placed.extent) largest = std::max(largest, e);
    features_.push_back(placed);
  }
  tolerance_ = 1e-6 * largest;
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

std::uint32_t FeatureLocator::featureAt(const Vec3& p) const {
  std::uint32_t closest = 0;
  double closestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = features_.size(); i-- > 0;) {
    double d = outside(features_[i], p);
    if (d <= tolerance_) {
      if (features_[i].nature == kernel::Nature::Additive) return static_cast<std::uint32_t>(i);
      continue;  // cut away there: an earlier feature holds the material around it
    }
    if (features_[i].nature == kernel::Nature::Additive && d < closestDistance) {
      closestDistance = d;
      closest = static_cast<std::uint32_t>(i);
    }
  }
  return closest;
}

}  // namespace featc::mesh
