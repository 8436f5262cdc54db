// The placement solver (LANGUAGE.md section 4): a rotation among the 24
// axis-permuting ones and a translation per feature.
#pragma once

#include <array>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/geometry.hpp"
#include "kernel/model.hpp"

namespace featc::kernel {

// A feature's extent in its local frame: [0, extent] for a box, [-r, r] x
// [-r, r] x [0, height] for a cylinder.
Box3 localBox(const Feature& feature);

// The world axis-aligned box of a feature placed by `frame`.
Box3 worldBox(const Feature& feature, const Frame& frame);

struct Placement {
  std::vector<Frame> frames;  // indexed by FeatureId
  const Frame& frame(FeatureId id) const { return frames[id.v]; }
};

struct PlacementResult {
  Placement placement;  // complete only when diagnostics has no errors
  Diagnostics diagnostics;
};

PlacementResult solvePlacement(const Model& model);

}  // namespace featc::kernel
