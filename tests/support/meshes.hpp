// Hand-made meshes for the tests of what consumes meshes.
#pragma once

#include <cstdint>
#include <utility>

#include "mesh/types.hpp"

namespace featc::test {

// The cube [x0, x0 + a]^3 as the six tets around its diagonal, positively
// oriented, appended to `m` for feature `feature`.
inline void addCube(mesh::MixedMesh& m, double x0, double a, std::uint32_t feature) {
  auto base = static_cast<std::uint32_t>(m.points.size());
  for (int k = 0; k < 8; ++k) m.points.push_back({x0 + a * (k & 1), a * ((k >> 1) & 1), a * ((k >> 2) & 1)});
  // Kuhn's paths from corner 0 to corner 7 through one x, one y, one z step.
  const int steps[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (const auto& s : steps) {
    mesh::Tet t{base, base + static_cast<std::uint32_t>(s[0]), base + static_cast<std::uint32_t>(s[0] + s[1]), base + 7};
    if (mesh::signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0) std::swap(t[1], t[2]);
    m.tets.push_back(t);
    m.tetFeature.push_back(feature);
  }
}


inline mesh::MixedMesh cubeMesh(double a) {
  mesh::MixedMesh m;
  m.featureNames = {"cube"};
  addCube(m, 0, a, 0);
  return m;
}


}  // namespace featc::test
