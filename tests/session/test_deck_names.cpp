// The deck finds the nodes and element faces of a solid's face entity by the
// mesh's face names: on every example they are the nodes the proximity test
// (the fallback for meshes without names) finds, and where a face of the
// feature is covered by another feature the proximity test was wrong.
#include <catch2/catch.hpp>

#include <cmath>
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
  q.edgeNames.assign(q.edgeNames.size(), {});
  q.vertexNames.assign(q.vertexNames.size(), {});
  return q;
}

}  // namespace

TEST_CASE("on every example the deck's sets by the mesh's names are those the proximity test finds",
          "[solve][names][slow]") {
  // bracket and pins: solids' faces; bed: plates' edges and a mid-surface;
  // table: beams' end points and a mid-surface. (rib has no deck: its plate
  // meets a solid, docs/solve.md.)
  const std::map<std::string, std::size_t> entities = {{"bracket", 2}, {"pins", 2}, {"bed", 3}, {"table", 5}};
  for (const auto& [name, count] : entities) {
    INFO(name);
    auto e = evaluated(example(name));
    auto q = analysisMesh(e, 15000);
    auto problem = session::problemOf(e);
    auto byNames = solve::calculixDeck(problem, q);
    REQUIRE(byNames.deck);
    for (const auto& entity : byNames.deck->entities) CHECK_FALSE(entity.byProximity);
    auto sets = setsOf(byNames);
    CHECK(sets.size() == count);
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

TEST_CASE("a pressure in a bore and a force on a pin's side act on the faces named after them", "[solve][names]") {
  auto e = evaluated(
      "block base(width = 60, length = 40, height = 10);\n"
      "cylinder pin(radius = 5, height = 20);\n"
      "attach pin.bottom to base.top; position pin.axis to base.left = 15; position pin.axis to base.front = 20;\n"
      "hole bore(radius = 4, height = 10);\n"
      "attach bore.top to base.top aligned; position bore.axis to base.left = 40; position bore.axis to base.front = 20;\n"
      "analysis { material m(E = 1000, nu = 0.3); use m; fix base.bottom;\n"
      "  load bore.side pressure 1; load pin.side force (10, 0, 0); }\n");
  auto q = analysisMesh(e, 4000);
  auto result = solve::calculixDeck(session::problemOf(e), q);
  INFO(formatDiagnostics(result.diagnostics));
  REQUIRE(result.deck);
  auto radius = [&](std::size_t n, double x) { return std::hypot(q.points[n][0] - x, q.points[n][1] - 20); };
  // The bore's surface: tet faces on the cylinder x² + y² = 4² about (40, 20)
  // (corners on it, edge middles on its chords), over its whole area.
  auto faces = section(result.deck->text, "*SURFACE, NAME=E2_bore_side, TYPE=ELEMENT");
  const int corners[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  double area = 0;
  for (const auto& line : faces) {
    auto v = numbers(line.substr(0, line.find(',')));
    const auto& tet = q.tets[static_cast<std::size_t>(v[0]) - 1];
    int face = std::stoi(line.substr(line.find('S') + 1)) - 1;
    for (int k : corners[face]) CHECK(radius(tet[k], 40) == Approx(4).epsilon(0.01));  // on the boundary triangulation
    const Vec3 &a = q.points[tet[corners[face][0]]], &b = q.points[tet[corners[face][1]]],
               &c = q.points[tet[corners[face][2]]];
    area += 0.5 * norm(cross(b - a, c - a));
  }
  CHECK(area == Approx(2 * M_PI * 4 * 10).epsilon(0.02));  // facets inscribed in the cylinder
  CHECK(section(result.deck->text, "*DSLOAD") == std::vector<std::string>{"E2_bore_side, P, 1"});
  // The pin's side: its nodes about (15, 20) (corners on the cylinder, edge
  // middles on its chords), between its foot and its top.
  auto pin = setMembers(result.deck->text, "*NSET, NSET=E1_pin_side");
  CHECK(pin.size() > 50);
  for (std::size_t n : pin) {
    if (n - 1 < q.cornerCount) CHECK(radius(n - 1, 15) == Approx(5).epsilon(0.01));
    else CHECK_THAT(radius(n - 1, 15), Catch::WithinAbs(4.75, 0.3));  // on a chord
    CHECK(q.points[n - 1][2] >= 10 - 1e-9);
    CHECK(q.points[n - 1][2] <= 30 + 1e-9);
  }
}

TEST_CASE("a hole through a plate takes a force on its rim, and a pressure there is an error at the load",
          "[solve][names]") {
  const std::string plate =
      "plate p(width = 100, length = 60, thickness = 2);\nhole bore(radius = 8, height = 2);\n"
      "position bore.bottom to p.bottom = 0; position bore.axis to p.left = 30; position bore.axis to p.front = 30;\n"
      "analysis { material m(E = 1000, nu = 0.3); use m; fix p.left; ";
  auto e = evaluated(plate + "load bore.side force (0, 0, -10); }\n");
  auto q = analysisMesh(e, 2000);
  auto deck = solve::calculixDeck(session::problemOf(e), q);
  INFO(formatDiagnostics(deck.diagnostics));
  REQUIRE(deck.deck);
  // The rim's nodes: on the circle of radius 8 about (30, 30), corners
  // exactly, edge middles on its chords; the force on them sums to 10.
  auto rim = setMembers(deck.deck->text, "*NSET, NSET=E1_bore_side");
  REQUIRE(rim.size() > 10);
  for (std::size_t n : rim) {
    double r = std::hypot(q.points[n - 1][0] - 30, q.points[n - 1][1] - 30);
    if (n - 1 < q.cornerCount) CHECK(r == Approx(8).epsilon(1e-9));
    else CHECK_THAT(r, Catch::WithinAbs(7.8, 0.2));
  }
  double total = 0;
  for (const auto& line : section(deck.deck->text, "*CLOAD")) total += numbers(line)[2];
  CHECK(total == Approx(-10));

  auto pressed = evaluated(plate + "load bore.side pressure 1; }\n");
  auto refused = solve::calculixDeck(session::problemOf(pressed), analysisMesh(pressed, 2000));
  CHECK_FALSE(refused.deck);
  const auto& d = only(refused.diagnostics, Severity::Error);
  CHECK(d.code == "load-on-entity");
  CHECK(at(d) == "4:63");  // the load directive
  CHECK(d.message == "a pressure needs a face or a mid-surface; 'bore.side' is the rim of a hole through a plate "
                     "in the analysis view (a force takes it)");
}

TEST_CASE("a hole's side that names nothing in the mesh is an error at its directive", "[solve][names]") {
  // The hole stands beside the block: it cuts nothing.
  auto e = evaluated(
      "block b(width = 20, length = 20, height = 10);\nhole bore(radius = 2, height = 10);\n"
      "position bore.bottom to b.bottom = 0; position bore.axis to b.left = -30; position bore.axis to b.front = 10;\n"
      "analysis { material m(E = 1000, nu = 0.3); use m; fix b.bottom; load bore.side pressure 1; }\n");
  auto deck = solve::calculixDeck(session::problemOf(e), analysisMesh(e, 1000));
  CHECK_FALSE(deck.deck);
  const auto& d = only(deck.diagnostics, Severity::Error);
  CHECK(d.code == "entity-without-nodes");
  CHECK(at(d) == "4:65");
  CHECK(d.message == "'bore.side' is found by the mesh's names, and nothing in this mesh has that name (a hole "
                     "that cuts no material, or only a beam, leaves no face or edge)");
}

}  // namespace featc::test
