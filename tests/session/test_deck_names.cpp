// The deck finds the nodes and element faces of a solid's face entity by the
// mesh's face names: on every example they are the nodes the proximity test
// (the fallback for meshes without names) finds, and where a face of the
// feature is covered by another feature the proximity test was wrong.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "session/evaluation.hpp"
#include "session/meshing.hpp"
#include "session/solve_problem.hpp"
#include "solve/deck.hpp"
#include "tests/session/helpers.hpp"
#include "tests/support/deck.hpp"

namespace featc::test {
namespace {

session::Evaluation evaluated(const std::string& text) {
  auto e = session::evaluateScript(source(text), {.overrides = {}, .buildGeometry = true});
  INFO(formatDiagnostics(session::diagnosticsOf(e, session::View::Analysis)));
  REQUIRE(e.analysed);
  return e;
}

solve::QuadraticMesh analysisMesh(session::Evaluation& e, std::size_t nodes) {
  mesh::MixedMeshOptions options;
  options.nodes = nodes;
  auto meshed = session::meshAnalysis(e, options);
  REQUIRE(meshed.mesh);
  return solve::quadraticMesh(*meshed.mesh);
}

// Each entity set's nodes, by set name.
std::map<std::string, std::vector<std::uint32_t>> setsOf(const solve::DeckResult& deck) {
  INFO(formatDiagnostics(deck.diagnostics));
  REQUIRE(deck.deck);
  std::map<std::string, std::vector<std::uint32_t>> sets;
  for (const auto& entity : deck.deck->entities) sets[entity.set] = entity.nodes;
  return sets;
}

// The same mesh without its face names, as a mesh of unnamed geometry: its
// deck finds every entity by proximity.
solve::QuadraticMesh withoutNames(solve::QuadraticMesh q) {
  q.faceNames.clear();
  return q;
}

}  // namespace

TEST_CASE("on every solid example the deck's sets by face names are those the proximity test finds",
          "[solve][names][slow]") {
  for (const char* name : {"bracket", "pins"}) {
    INFO(name);
    auto e = evaluated(example(name));
    auto q = analysisMesh(e, 15000);
    auto problem = session::problemOf(e);
    auto byName = solve::calculixDeck(problem, q);
    REQUIRE(byName.deck);
    for (const auto& entity : byName.deck->entities) CHECK(entity.byName);
    auto sets = setsOf(byName);
    CHECK(sets.size() == 2);
    CHECK(sets == setsOf(solve::calculixDeck(problem, withoutNames(q))));
  }
}

TEST_CASE("a support on a face partly covered by another feature holds only the face the names give",
          "[solve][names]") {
  // `top` stands on `base.top`: under it base.top is inside the solid. The
  // proximity test holds the nodes of that interface too, stiffening the
  // joint; the names hold only the uncovered part of base.top.
  auto e = evaluated(simpleScript() +
                     "analysis { material m(E = 1000, nu = 0.3); use m; fix base.top; load top.top force (0, 0, -1); }\n");
  auto q = analysisMesh(e, 3000);
  auto problem = session::problemOf(e);
  auto named = setsOf(solve::calculixDeck(problem, q)).at("E0_base_top");
  auto near = setsOf(solve::calculixDeck(problem, withoutNames(q))).at("E0_base_top");
  // The footprint of `top` on base.top: x in [20, 50], y in [15, 35], z = 20.
  auto underTop = [&](std::uint32_t n) {
    const Vec3& p = q.points[n];
    return p[0] > 20 + 1e-9 && p[0] < 50 - 1e-9 && p[1] > 15 + 1e-9 && p[1] < 35 - 1e-9;
  };
  std::size_t namedUnder = 0, nearUnder = 0;
  for (std::uint32_t n : named) {
    CHECK(q.points[n][2] == Approx(20));
    namedUnder += underTop(n);
  }
  for (std::uint32_t n : near) nearUnder += underTop(n);
  CHECK(namedUnder == 0);
  CHECK(nearUnder > 0);
  // Elsewhere the two agree.
  std::set<std::uint32_t> outside;
  for (std::uint32_t n : near)
    if (!underTop(n)) outside.insert(n);
  CHECK(std::set<std::uint32_t>(named.begin(), named.end()) == outside);
}

}  // namespace featc::test
