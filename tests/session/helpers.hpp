// Helpers of the tests that mesh models: design solids from scripts and
// examples, as the mesher sees them, meshed at a node count.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/analysis_geometry.hpp"
#include "kernel/solid.hpp"
#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"
#include "session/solid_domain.hpp"
#include "tests/support/script.hpp"
#include "tests/support/text.hpp"

namespace featc::test {

struct Design {
  Built built;
  kernel::Solid solid;

  // The design as the mesher sees it.
  session::SolidDomain domain() const {
    return {solid, session::designSubdomains(built.model, built.placement)};
  }
};

// The change from `before` to `after` for the remesher.
inline mesh::DomainChange changeOf(const Design& before, const Design& after) {
  return session::designChange(before.built.model, before.built.placement, after.built.model, after.built.placement);
}

inline Design designOf(std::string text) {
  Built b = build(std::move(text));
  if (!b.placed) throw std::runtime_error("the script does not place");
  auto solid = kernel::buildDesignSolid(b.model, b.placement);
  if (!solid.solid) throw std::runtime_error("the design does not build");
  return {std::move(b), *solid.solid};
}

inline std::string example(const std::string& name) {
  std::ifstream in(std::string(FEATC_SOURCE_DIR) + "/examples/" + name + ".feat");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The thesis's `simple`: a 100×60×20 block with a 30×20×15 block on top.
inline std::string simpleScript() {
  return "units mm;\n"
         "block base(width = 100, length = 60, height = 20);\n"
         "block top(width = 30, length = 20, height = 15);\n"
         "attach top.bottom to base.top;\n"
         "position top.left to base.left = 20;\n"
         "position top.front to base.front = 15;\n";
}

// Every boundary triangle of a design's mesh lies on a face the script names.
inline std::size_t unnamedBoundaryTriangles(const mesh::TetMesh& m) {
  std::size_t unnamed = 0;
  for (std::uint32_t face : m.triangleFace) unnamed += face >= m.faceNames.size() || m.faceNames[face].empty();
  return unnamed;
}

// The design meshed at `nodes`; every test model's mesh is checked to name
// its whole boundary.
inline mesh::MeshResult meshOf(const Design& d, std::size_t nodes, std::uint32_t seed = 1, bool graded = true) {
  mesh::MeshOptions o;
  o.vtm.nodes = nodes;
  o.vtm.seed = seed;
  o.vtm.graded = graded;
  auto result = mesh::meshSolid(d.domain(), o);
  if (result.mesh) CHECK(unnamedBoundaryTriangles(*result.mesh) == 0);
  return result;
}

// A mesh result's failure message; empty when it has a mesh.
template <class Result>
std::string messageOf(const Result& result) {
  return result.failure ? result.failure->message : std::string();
}
inline std::string messageOf(const AnalysisGeometryResult& result) { return result.error; }

inline std::set<std::pair<std::uint32_t, std::uint32_t>> meshEdges(const mesh::TetMesh& m) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& t : m.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) edges.insert(std::minmax(t[a], t[b]));
  return edges;
}

}  // namespace featc::test
