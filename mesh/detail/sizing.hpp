// The sizing field μ (thesis 4.1): the node spacing the geometry needs at
// each point, never more than the uniform spacing h that the node count or
// the size asked for gives. Internal to mesh/.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/boundary.hpp"
#include "mesh/domain.hpp"
#include "mesh/stats.hpp"

namespace featc::mesh {

// Nodes per turn of a hole and of a rod (docs/decisions/0026).
constexpr double kHoleSegments = 6;
constexpr double kRodSegments = 12;

// A closed model edge and the curved design face it bounds: a rod (the
// material inside the loop, as a pin or a table leg) or a hole.
struct Loop {
  std::uint32_t curve = 0;  // index into BoundaryTriangulation::curves
  double length = 0;
  bool rod = false;
  std::uint32_t face = 0;  // the design face whose normal is most radial along the loop
  Vec3 inside{0, 0, 0};    // a point just inside the rod (or just outside the hole)
  // The largest spacing that gives the loop its nodes per turn.
  double allowed() const { return length / (rod ? kRodSegments : kHoleSegments); }
};
std::vector<Loop> closedLoops(const BoundaryTriangulation& b);

// Sources, each a point with the spacing it needs:
//   - a wall or gap: at a face sample, the distance d to the nearest sample
//     of a design face that does not touch its face, or of one across it
//     (along its normal, facing the other way: a curved wall's far side),
//     needs kAcross·d;
//   - a closed edge (Loop) needs its allowed spacing along it and over its
//     curved face;
//   - a local size, its size on its faces;
// then μ(x) = min(h, min_s(size_s + K·|x − s|)), K = kGradient: a Lipschitz
// field, kept on a grid (a chamfer distance transform of the sources) and
// interpolated. A field with no source below h is uniform: μ = h.
class SizingField {
 public:
  static constexpr double kAcross = 0.7;   // spacing over wall thickness or gap width
  static constexpr double kGradient = 0.35;
  // Smallest spacing the field gives, over h: finer geometry fails the
  // too-fine check rather than asking for ever more nodes.
  static constexpr double kFloor = 1.0 / 16;

  // The uniform field of spacing h.
  explicit SizingField(double h) : h_(h) {}
  // The field of the domain's geometry (its samples at spacing h) and of
  // the local sizes asked for: each a source at every sample of its faces.
  SizingField(const Domain& domain, double h, const std::vector<LocalSize>& localSizes = {});

  double operator()(const Vec3& x) const;
  double spacing() const { return h_; }  // the largest, h
  bool uniform() const { return values_.empty(); }
  double smallest() const { return smallest_; }
  // Per refined design face, the finest size and why, finest first.
  const std::vector<Refinement>& refinements() const { return refinements_; }

 private:
  double h_;
  double smallest_ = h_;
  std::vector<Refinement> refinements_;
  Vec3 origin_{0, 0, 0};
  double cell_ = 0;
  std::array<std::size_t, 3> n_{};
  std::vector<float> values_;  // per grid node; empty: uniform
};

}  // namespace featc::mesh
