// A solid's boundary as plain data, as the kernel triangulates it and the
// mesher samples it: the mesher never sees OCCT.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/geometry.hpp"

namespace featc {

// A closed, outward-oriented triangulation whose vertices are shared between
// faces, each triangle tagged by its design face; the model edges as
// polylines over those vertices; and the model corners.
struct BoundaryTriangulation {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::uint32_t> triangleFace;              // design face id, 0 .. faceCount-1
  // A model edge where two faces meet (seams and degenerate edges excluded),
  // as point indices in order along it; a closed edge repeats its first point.
  struct Curve {
    std::uint32_t edge = 0;  // design edge id (index among the solid's edges)
    std::vector<std::uint32_t> points;
    bool closed() const { return points.size() > 2 && points.front() == points.back(); }
  };
  std::vector<Curve> curves;
  std::vector<std::uint32_t> corners;  // points at the ends of open curves, each once
  std::uint32_t faceCount = 0;
  // Per design face, the names of the feature entities it comes from
  // (kernel::NamedFace, `rail_r.right`); empty where the source names none.
  std::vector<std::vector<std::string>> faceNames;
};

// Whether the source named design face `face`.
inline bool isNamed(const BoundaryTriangulation& b, std::uint32_t face) {
  return face < b.faceNames.size() && !b.faceNames[face].empty();
}

// A face name as a message says it: `base.top#2` as "base.top (part 2 of
// 3)", counting the parts among the faces' names.
inline std::string spokenName(const BoundaryTriangulation& b, const std::string& name) {
  auto hash = name.find('#');
  if (hash == std::string::npos) return name;
  std::string entity = name.substr(0, hash + 1);
  std::size_t parts = 0;
  for (const auto& names : b.faceNames)
    for (const auto& n : names) parts += n.compare(0, entity.size(), entity) == 0;
  return name.substr(0, hash) + " (part " + name.substr(hash + 1) + " of " + std::to_string(parts) + ")";
}

// How messages name design face `face`: by its names ("face rail_r.right",
// "face head.left (shared with rail_l.left)", "face base.top (part 2 of
// 3)"), else by its number.
inline std::string faceLabel(const BoundaryTriangulation& b, std::uint32_t face) {
  if (!isNamed(b, face)) return "design face " + std::to_string(face);
  const auto& names = b.faceNames[face];
  std::string label = "face " + spokenName(b, names[0]);
  for (std::size_t i = 1; i < names.size(); ++i) label += (i == 1 ? " (shared with " : ", ") + spokenName(b, names[i]);
  return names.size() > 1 ? label + ")" : label;
}

// A boundary triangulation, or why there is none.
struct BoundaryResult {
  std::optional<BoundaryTriangulation> boundary;
  std::string error;
};

}  // namespace featc
