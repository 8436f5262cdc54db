#include "solve/problem.hpp"

#include <cmath>

namespace featc::solve {

std::string_view toString(PartKind kind) {
  switch (kind) {
    case PartKind::Solid: return "solid";
    case PartKind::Plate: return "plate";
    case PartKind::Beam: return "beam";
    case PartKind::Omitted: return "omitted";
  }
  return "solid";
}

std::string_view toString(EntityRole role) {
  switch (role) {
    case EntityRole::Face: return "face";
    case EntityRole::MidSurface: return "mid-surface";
    case EntityRole::Edge: return "edge";
    case EntityRole::EndPoint: return "end point";
    case EntityRole::Axis: return "axis";
  }
  return "face";
}

bool EntityRegion::contains(const Vec3& world, double tolerance) const {
  Vec3 d = world - frame.origin, local{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) local[i] += frame.rotation[j][i] * d[j];  // rotation transposed
  for (int i = 0; i < 3; ++i)
    if (local[i] < box.min[i] - tolerance || local[i] > box.max[i] + tolerance) return false;
  return !radius || std::hypot(local[0], local[1]) <= *radius + tolerance;
}

}  // namespace featc::solve
