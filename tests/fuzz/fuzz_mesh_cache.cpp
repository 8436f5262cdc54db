// libFuzzer target: any bytes given to readMeshCache must come back as a
// cache or a reason, never as a crash, a hang, a leak or an exception. A
// cache it accepts must keep what the remesher relies on (the arrays agree,
// every element names existing nodes); a broken one traps, so that libFuzzer
// keeps the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <variant>

#include "mesh/cache.hpp"

namespace {

using namespace featc::mesh;

// Every element (or edge) names a node below `points`.
template <class Elements>
void checkNodes(const Elements& elements, std::size_t points) {
  for (const auto& element : elements)
    for (std::uint32_t node : element)
      if (node >= points) __builtin_trap();
}

// The elements name existing nodes and have a tag each.
template <class Elements>
void checkElements(const Elements& elements, std::size_t tags, std::size_t points) {
  if (elements.size() != tags) __builtin_trap();
  checkNodes(elements, points);
}

void checkTetMesh(const TetMesh& m) {
  std::size_t n = m.points.size();
  if (m.nodeKind.size() != n || m.nodeFixed.size() != n || m.nodeEntity.size() != n) __builtin_trap();
  checkElements(m.tets, m.tetFeature.size(), n);
  checkElements(m.boundaryTriangles, m.triangleFace.size(), n);
  if (!(m.spacing > 0) || !std::isfinite(m.spacing)) __builtin_trap();
}

void checkMixed(const MixedMeshResult& r) {
  if (!r.mesh || r.failure) __builtin_trap();
  const MixedMesh& m = *r.mesh;
  std::size_t n = m.points.size();
  checkElements(m.tets, m.tetFeature.size(), n);
  checkElements(m.triangles, m.triangleFeature.size(), n);
  checkElements(m.segments, m.segmentFeature.size(), n);
  checkNodes(r.edgeNodes, n);
  if (!(r.stats.spacing > 0) || !std::isfinite(r.stats.spacing)) __builtin_trap();
  if (r.solids) {
    checkTetMesh(*r.solids);
    if (r.solids->points.size() > n) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  auto read = readMeshCache(in);
  if (const auto* problem = std::get_if<std::string>(&read)) {
    if (problem->empty()) __builtin_trap();
    return 0;
  }
  const CachedMesh& mesh = std::get<MeshCache>(read).mesh;
  if (const auto* tets = std::get_if<TetMesh>(&mesh)) checkTetMesh(*tets);
  else checkMixed(std::get<MixedMeshResult>(mesh));
  return 0;
}
