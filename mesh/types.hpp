// Plain geometry vocabulary of the mesher: tetrahedra and triangles over
// node indices, and the tet geometry every stage needs (points, vectors and
// boxes are base/geometry.hpp's). CGAL and TetGen types never appear in
// mesh/ headers; the stages meet through these.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "base/geometry.hpp"

namespace featc::mesh {

using Tet = std::array<std::uint32_t, 4>;       // node indices, positively oriented
using Triangle = std::array<std::uint32_t, 3>;  // node indices

// Signed volume: positive when d lies on the side of abc that abc's
// counter-clockwise normal points away from (the orientation of our Tet).
inline double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(b - a, c - a), d - a) / 6.0;
}

// The circumcentre of the tet abcd (not degenerate).
inline Vec3 circumcentre(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 u = b - a, v = c - a, w = d - a;
  double twice = 2 * dot(u, cross(v, w));
  return a + (1 / twice) * (dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u) + dot(w, w) * cross(u, v));
}

}  // namespace featc::mesh
