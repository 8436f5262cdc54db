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

namespace {

bool carries(const Part& part) { return part.additive && part.kind != PartKind::Omitted; }

}  // namespace

Diagnostics missingForSolve(const Problem& p) {
  Diagnostics missing;
  if (p.parts.empty()) {
    missing.error("no-features", p.anchor, "the script defines no features: there is nothing to solve");
    return missing;
  }
  bool anyMaterial = false;
  for (const Part& part : p.parts) anyMaterial = anyMaterial || (carries(part) && part.material);
  if (!anyMaterial) {
    missing.error("no-material", p.anchor,
                  "the analysis view has no material: add `material NAME(E = .., nu = ..);` and `use NAME;` "
                  "to the analysis block");
  } else {
    for (const Part& part : p.parts)
      if (carries(part) && !part.material)
        missing.error("no-material", part.nameRange,
                      "'" + part.name + "' has no material: add `use MATERIAL;` (for every feature) or "
                      "`use MATERIAL for " + part.name + ";` to the analysis block");
  }
  if (p.supports.empty())
    missing.error("no-support", p.anchor,
                  "the analysis view has no support: add `fix FEATURE.ENTITY;` so that the structure "
                  "cannot move freely");
  if (p.loads.empty())
    missing.error("no-load", p.anchor,
                  "the analysis view has no load: add `load FEATURE.ENTITY pressure P;` or `load "
                  "FEATURE.ENTITY force (X, Y, Z);`, else every displacement is zero");
  return missing;
}

bool EntityRegion::contains(const Vec3& world, double tolerance) const {
  Vec3 local = frame.toLocal(world);
  for (int i = 0; i < 3; ++i)
    if (local[i] < box.min[i] - tolerance || local[i] > box.max[i] + tolerance) return false;
  if (!radius) return true;
  double r = std::hypot(local[0], local[1]);
  return r <= *radius + tolerance && (!onRadius || r >= *radius - tolerance);
}

}  // namespace featc::solve
