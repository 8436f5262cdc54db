// The placement solver (LANGUAGE.md section 4): a rotation among the 24
// axis-permuting ones and a translation per feature.
#pragma once

#include <array>
#include <vector>

#include "grammar/source.hpp"
#include "kernel/model.hpp"

namespace featc::kernel {

using Vec3 = std::array<double, 3>;
// Entries -1, 0 or 1: every rotation the language allows maps axes to axes.
using Rotation = std::array<std::array<int, 3>, 3>;

inline constexpr Rotation kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

// The rotation `a` applied after `b`: the matrix product a * b.
Rotation multiply(const Rotation& a, const Rotation& b);

// world = rotation * local + origin
struct Frame {
  Rotation rotation = kIdentity;
  Vec3 origin{0, 0, 0};

  Vec3 toWorld(const Vec3& local) const;
  Vec3 directionToWorld(const Vec3& local) const;
};

struct Box3 {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
};

// A feature's extent in its local frame: [0, extent] for a box, [-r, r] x
// [-r, r] x [0, height] for a cylinder.
Box3 localBox(const Feature& feature);

// The world axis-aligned box of the local box `local` placed by `frame`.
Box3 worldBox(const Box3& local, const Frame& frame);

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
