// The small geometry vocabulary every module shares: points and vectors,
// axis-aligned boxes, the axis-permuting rotations of the placement solver
// and the frames they make with an origin. Plain values, no third party.
#pragma once

#include <array>
#include <cmath>

namespace featc {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }

struct Box3 {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  Vec3 size() const { return max - min; }
  double diagonal() const { return norm(size()); }
};

// Entries -1, 0 or 1: every rotation the language allows maps axes to axes.
using Rotation = std::array<std::array<int, 3>, 3>;

inline constexpr Rotation kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

// The rotation `a` applied after `b`: the matrix product a * b.
Rotation multiply(const Rotation& a, const Rotation& b);
// The inverse of a rotation.
Rotation transposed(const Rotation& r);
// r * p.
Vec3 rotate(const Rotation& r, const Vec3& p);

// world = rotation * local + origin
struct Frame {
  Rotation rotation = kIdentity;
  Vec3 origin{0, 0, 0};

  Vec3 toWorld(const Vec3& local) const;
  Vec3 directionToWorld(const Vec3& local) const;
  // The inverse of toWorld (rotations are orthogonal).
  Vec3 toLocal(const Vec3& world) const;
};

// The world axis-aligned box of the local box `local` placed by `frame`.
Box3 worldBox(const Box3& local, const Frame& frame);

}  // namespace featc
