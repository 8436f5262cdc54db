// Which feature owns a point of the design (per-element attribute
// `feature`): the last-declared feature whose solid contains it, the rule by
// which the design's booleans decide overlaps (LANGUAGE.md section 3).
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

class FeatureLocator {
 public:
  FeatureLocator(const kernel::Model& model, const kernel::Placement& placement);
  // The feature index (kernel FeatureId value) owning p; the closest
  // additive feature when none contains it (points on a boundary).
  std::uint32_t featureAt(const Vec3& p) const;

 private:
  struct Placed {
    kernel::Shape shape;
    kernel::Nature nature;
    kernel::Frame frame;
    std::array<double, 3> extent;  // box: width, length, height; cylinder: radius, radius, height
    // The world box, widened beyond `tolerance_` (the rotations map axes
    // to axes): outside it the feature does not contain a point.
    kernel::Box3 box;
  };
  // How far p lies outside the feature (0 or less: inside), model units.
  static double outside(const Placed& f, const Vec3& p);
  static bool inBox(const Placed& f, const Vec3& p);
  std::vector<Placed> features_;
  double tolerance_ = 0;
};

}  // namespace featc::mesh
