#include "base/geometry.hpp"

#include <algorithm>

namespace featc {

Rotation multiply(const Rotation& a, const Rotation& b) {
  Rotation r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Rotation transposed(const Rotation& r) {
  Rotation t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = r[j][i];
  return t;
}

Vec3 rotate(const Rotation& r, const Vec3& p) {
  return {r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2], r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2],
          r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2]};
}

Vec3 Frame::directionToWorld(const Vec3& local) const {
  Vec3 w{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w[i] += rotation[i][j] * local[j];
  return w;
}

Vec3 Frame::toWorld(const Vec3& local) const {
  Vec3 w = directionToWorld(local);
  for (int i = 0; i < 3; ++i) w[i] += origin[i];
  return w;
}

Vec3 Frame::toLocal(const Vec3& world) const {
  Vec3 local{0, 0, 0};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) local[j] += rotation[i][j] * (world[i] - origin[i]);
  return local;
}

Box3 worldBox(const Box3& local, const Frame& frame) {
  Box3 box{frame.toWorld(local.min), frame.toWorld(local.min)};
  for (int corner = 1; corner < 8; ++corner) {
    Vec3 p{corner & 1 ? local.max[0] : local.min[0], corner & 2 ? local.max[1] : local.min[1],
           corner & 4 ? local.max[2] : local.min[2]};
    Vec3 w = frame.toWorld(p);
    for (int i = 0; i < 3; ++i) {
      box.min[i] = std::min(box.min[i], w[i]);
      box.max[i] = std::max(box.max[i], w[i]);
    }
  }
  return box;
}

}  // namespace featc
