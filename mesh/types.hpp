// Plain geometry vocabulary of the mesher: points, tetrahedra, and the few
// vector operations every stage needs. CGAL and TetGen types never appear
// in mesh/ headers; the stages meet through these.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace featc::mesh {

using Vec3 = std::array<double, 3>;
using Tet = std::array<std::uint32_t, 4>;       // node indices, positively oriented
using Triangle = std::array<std::uint32_t, 3>;  // node indices

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }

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

struct Box {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  Vec3 size() const { return max - min; }
  double diagonal() const { return norm(size()); }
};

}  // namespace featc::mesh
