// Local mesh sizes of the script (`mesh size S near F;`, `on F.E;`): the
// sizing field takes them, and a remesh after changing one refills only
// where the density changed.
#include <catch2/catch.hpp>

#include <cmath>

#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"
#include "tests/session/checks.hpp"
#include "tests/session/helpers.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

// A 60 × 40 × 10 block with a hole of radius 4 through it, its axis at
// (30, 20), meshed at a spacing of 4 with a local size near the hole.
std::string holeWithLocalSize(const std::string& local) {
  return "units mm;\nblock base(width = 60, length = 40, height = 10);\n"
         "hole hole1(radius = 4, height = 10);\nattach hole1.top to base.top aligned;\n"
         "position hole1.axis to base.left = 30;\nposition hole1.axis to base.front = 20;\n"
         "analysis { mesh size 4; " + local + " }\n";
}

MeshOptions optionsOf(const std::string& text) {
  auto e = session::evaluateScript(std::make_shared<const SourceFile>(SourceFile{"local.feat", text}), {});
  REQUIRE_FALSE(session::diagnosticsOf(e, session::View::Analysis).hasErrors());
  return session::meshOptions({}, e.abstraction.settings);
}

double axisDistance(const Vec3& p) { return std::hypot(p[0] - 30, p[1] - 20); }

// Mean length of the mesh edges whose ends both lie within [lo, hi] of the hole's axis.
double meanEdgeLength(const TetMesh& m, double lo, double hi) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& [a, b] : test::meshEdges(m)) {
    double da = axisDistance(m.points[a]), db = axisDistance(m.points[b]);
    if (da < lo || da > hi || db < lo || db > hi) continue;
    sum += distance(m.points[a], m.points[b]);
    ++count;
  }
  REQUIRE(count > 50);
  return sum / static_cast<double>(count);
}

}  // namespace

TEST_CASE("mesh size 2 near hole1 gives edges near the hole of about 2 and the global size elsewhere", "[mesh]") {
  std::string text = holeWithLocalSize("mesh size 2 near hole1;");
  auto options = optionsOf(text);
  REQUIRE(options.localSizes.size() == 1);
  CHECK(options.localSizes[0].name == "hole1");
  auto d = test::designOf(text);
  auto local = meshSolid(d.domain(), options);
  checkMesh(d, local);
  auto global = meshSolid(d.domain(), optionsOf(holeWithLocalSize("")));
  REQUIRE(global.mesh);
  double nearHole = meanEdgeLength(*local.mesh, 0, 5), far = meanEdgeLength(*local.mesh, 18, 100);
  double globalFar = meanEdgeLength(*global.mesh, 18, 100);
  INFO("near the hole " << nearHole << ", far " << far << ", far without the local size " << globalFar);
  // Edges are as long as the spacing they were meshed at, about: the far
  // ones measure what a spacing of 4 gives.
  CHECK(std::abs(nearHole / (2 * globalFar / 4) - 1) < 0.25);
  CHECK(std::abs(far / globalFar - 1) < 0.05);
  CHECK(local.stats.refinements.front().reason == Refinement::Reason::Asked);
  CHECK(local.mesh->localSizes == options.localSizes);
}

TEST_CASE("a remesh after a change of a local size refills near the hole and reuses the rest", "[mesh][remesh]") {
  std::string before = holeWithLocalSize("mesh size 2 near hole1;");
  std::string after = holeWithLocalSize("mesh size 1.5 near hole1;");
  auto a = test::designOf(before);
  auto b = test::designOf(after);
  auto full = meshSolid(a.domain(), optionsOf(before));
  REQUIRE(full.mesh);
  auto r = remeshSolid(*full.mesh, b.domain(), test::changeOf(a, b), optionsOf(after));
  checkMesh(b, r);
  INFO(r.remesh.whyFromScratch);
  REQUIRE_FALSE(r.remesh.fromScratch);
  CHECK_FALSE(r.remesh.unchanged);
  CHECK(r.remesh.resized > 0);
  CHECK(r.mesh->localSizes == optionsOf(after).localSizes);
  // Away from the hole (beyond the field's reach there) the nodes are the
  // previous mesh's.
  std::set<Vec3> previous(full.mesh->points.begin(), full.mesh->points.end());
  std::size_t away = 0, kept = 0;
  for (const Vec3& p : r.mesh->points) {
    if (axisDistance(p) < 14) continue;
    ++away;
    kept += previous.count(p);
  }
  INFO(kept << " of " << away << " nodes away from the hole kept");
  CHECK(static_cast<double>(kept) >= 0.7 * static_cast<double>(away));
  auto fresh = meshSolid(b.domain(), optionsOf(after));
  REQUIRE(fresh.mesh);
  CHECK(std::abs(meanEdgeLength(*r.mesh, 0, 5) / meanEdgeLength(*fresh.mesh, 0, 5) - 1) < 0.1);
}

TEST_CASE("mesh size S on F.E refines the faces that entity leaves, and a size above the spacing changes nothing",
          "[mesh]") {
  auto options = optionsOf(holeWithLocalSize("mesh size 2 on base.top;"));
  REQUIRE(options.localSizes.size() == 1);
  CHECK(options.localSizes[0] == LocalSize{"base.top", false, 2});
  auto d = test::designOf(holeWithLocalSize("mesh size 2 on base.top;"));
  auto r = meshSolid(d.domain(), options);
  checkMesh(d, r);
  REQUIRE_FALSE(r.stats.refinements.empty());
  CHECK(r.mesh->faceNames[r.stats.refinements.front().face].front() == "base.top");
  // Coarser than the spacing: the field stays the geometry's.
  auto coarse = meshSolid(d.domain(), optionsOf(holeWithLocalSize("mesh size 8 on base.top;")));
  auto plain = meshSolid(d.domain(), optionsOf(holeWithLocalSize("")));
  REQUIRE(coarse.mesh);
  REQUIRE(plain.mesh);
  CHECK(coarse.mesh->fingerprint() == plain.mesh->fingerprint());
}
