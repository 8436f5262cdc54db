// The correspondence between the features of an original and a modified
// model that remeshing rests on (thesis 6.3): features correspond by name,
// and each maps its points from the original to the modified model through
// its old inverse and new transformation. Shared by the tet remesher
// (mesh/remesh.cpp) and the mixed remesher (mesh/mixed_mesher.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// A feature present in both models, and the map of its points from the
// original to the modified model: M(p) = R_new R_oldᵀ (p − o_old) + o_new.
struct FeatureMap {
  kernel::FeatureId before, after;
  Rotation rotation = kIdentity;
  Vec3 shift{0, 0, 0};
  std::size_t origin = 0;  // features with the same map share it
  std::size_t volume = 0;  // the tet remesher's: its persistent-identical additive volume, in original nodes

  Vec3 forward(const Vec3& p) const;
  Vec3 backward(const Vec3& p) const;
};

// Every feature of `after` whose name `before` has, in `after`'s order.
std::vector<FeatureMap> featureMaps(const kernel::Model& before, const kernel::Placement& beforeAt,
                                    const kernel::Model& after, const kernel::Placement& afterAt);

// The same features (names, kinds, arguments, frames) in the same order.
bool sameFeatures(const kernel::Model& a, const kernel::Placement& aAt, const kernel::Model& b,
                  const kernel::Placement& bAt);

}  // namespace featc::mesh
