// The CalculiX deck of evaluated scripts over hand-made meshes: nodes,
// elements, sections, materials, supports and loads on their entities, the
// errors at the directives concerned, and a failed ccx run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "session/evaluation.hpp"
#include "session/solve_problem.hpp"
#include "solve/deck.hpp"
#include "solve/run.hpp"
#include "tests/support/deck.hpp"
#include "tests/support/meshes.hpp"
#include "tests/support/script.hpp"
#include "tests/support/temp_dir.hpp"

namespace featc::test {
namespace {

session::Evaluation evaluation(const std::string& text) {
  auto e = session::evaluateScript(source(text), {.overrides = {}, .buildGeometry = false});
  INFO(formatDiagnostics(session::diagnosticsOf(e, session::View::Analysis)));
  REQUIRE(e.analysed);
  return e;
}


const std::string kCube =
    "block cube(width = 10, length = 10, height = 10);\n"
    "analysis {\n"
    "  material steel(E = 210000, nu = 0.3, density = 7.85e-9);\n"
    "  use steel;\n"
    "  fix cube.left;\n"
    "  load cube.right force (0, 0, -60);\n"
    "  load cube.top pressure 2;\n"
    "}\n";


}  // namespace

TEST_CASE("the deck holds the nodes, C3D10 elements, material, support and loads on their entities", "[solve]") {
  auto e = evaluation(kCube);
  auto q = solve::quadraticMesh(cubeMesh(10));
  auto result = solve::calculixDeck(session::problemOf(e), q);
  INFO(formatDiagnostics(result.diagnostics));
  REQUIRE(result.deck);
  const std::string& deck = result.deck->text;
  CHECK(section(deck, "*NODE, NSET=NALL").size() == q.points.size());
  CHECK(section(deck, "*ELEMENT, TYPE=C3D10, ELSET=E0_cube").size() == 6);
  CHECK(section(deck, "*ELASTIC") == std::vector<std::string>{"210000, 0.3"});
  CHECK(section(deck, "*DENSITY") == std::vector<std::string>{"7.85e-09"});
  CHECK(deck.find("*SOLID SECTION, ELSET=E0_cube, MATERIAL=M0_steel\n") != std::string::npos);

  // fix cube.left: the 4 corners and 5 edge middles of the face x = 0, in
  // the entity's node set, three DOFs each.
  auto left = setMembers(deck, "*NSET, NSET=E0_cube_left");
  CHECK(left.size() == 9);
  for (std::size_t n : left) CHECK(q.points[n - 1][0] == 0);
  CHECK(section(deck, "*BOUNDARY") == std::vector<std::string>{"E0_cube_left, 1, 3"});
  // The force spread evenly over x = 10: a quadratic triangle's share sits
  // on its edge middles, summing to the total.
  double total = 0;
  for (const auto& line : section(deck, "*CLOAD")) {
    auto v = numbers(line);
    CHECK(q.points[static_cast<std::size_t>(v[0]) - 1][0] == 10);
    CHECK(v[1] == 3);
    total += v[2];
  }
  CHECK(total == Approx(-60));
  // The pressure on the entity's surface, the two tet faces at z = 10,
  // pushing into their tets.
  auto faces = section(deck, "*SURFACE, NAME=E0_cube_top, TYPE=ELEMENT");
  REQUIRE(faces.size() == 2);
  const int corners[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  for (const auto& line : faces) {
    std::smatch match;
    REQUIRE(std::regex_match(line, match, std::regex(R"((\d+), S([1-4]))")));
    const auto& tet = q.tets[std::stoul(match[1]) - 1];
    for (int k : corners[std::stoi(match[2]) - 1]) CHECK(q.points[tet[k]][2] == 10);
  }
  CHECK(section(deck, "*DSLOAD") == std::vector<std::string>{"E0_cube_top, P, 2"});
  CHECK(deck.find("*STATIC\n") != std::string::npos);
  CHECK(deck.find("*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n") != std::string::npos);
  CHECK(result.deck->elementFeature == std::vector<std::uint32_t>(6, 0));
}

TEST_CASE("an entity on which no node of the mesh lies is an error at its directive", "[solve]") {
  // The block is 20 wide, the mesh covers only x <= 10: nothing on cube.right.
  auto e = evaluation(std::regex_replace(kCube, std::regex("width = 10"), "width = 20"));
  auto result = solve::calculixDeck(session::problemOf(e), solve::quadraticMesh(cubeMesh(10)));
  REQUIRE(!result.deck);
  REQUIRE(result.diagnostics.all().size() == 1);
  const auto& d = result.diagnostics.all()[0];
  CHECK(d.code == "entity-without-nodes");
  CHECK(d.message == "no node of the mesh lies on 'cube.right' (the face in the analysis view); is it "
                     "covered by another feature?");
  CHECK(at(d) == "6:3");
}

TEST_CASE("a feature the mesh does not join to any support is an error at its name", "[solve]") {
  auto e = evaluation("block a(width = 10, length = 10, height = 10);\n"
                      "block b(width = 10, length = 10, height = 10);\n"
                      "position b.left to a.right = -10; position b.front to a.front;\n"
                      "position b.bottom to a.bottom;\n"
                      "analysis { material m(E = 1, nu = 0); use m; fix a.left; load a.top pressure 1; }\n");
  mesh::MixedMesh m;
  m.featureNames = {"a", "b"};
  addCube(m, 0, 10, 0);
  addCube(m, 20, 10, 1);
  auto result = solve::calculixDeck(session::problemOf(e), solve::quadraticMesh(m));
  REQUIRE(!result.deck);
  const auto& d = only(result.diagnostics, Severity::Error);
  CHECK(d.code == "unsupported-part");
  CHECK(at(d) == "2:7");
  CHECK(d.message == "'b' is not joined to any support in the analysis view's mesh: nothing holds it (does a "
                     "gap separate it from the rest? add a `fix` on it)");
}

TEST_CASE("elements that do not fit a feature's abstraction are refused", "[solve]") {
  auto e = evaluation(kCube);
  mesh::MixedMesh m;
  m.featureNames = {"cube"};
  m.points = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  m.triangles = {{0, 1, 2}};
  m.triangleFeature = {0};
  auto result = solve::calculixDeck(session::problemOf(e), solve::quadraticMesh(m));
  REQUIRE(!result.deck);
  const auto& d = only(result.diagnostics, Severity::Error);
  CHECK(d.code == "unsupported-element");
  CHECK(d.message ==
        "'cube' is a solid in the analysis view but its mesh has triangles: CalculiX has no section for "
        "that (solids take tetrahedra, plates triangles, beams segments)");
}

TEST_CASE("a feature without a material, and a model without a material, a support or a load, are errors",
          "[solve]") {
  auto lacks = [](const std::string& analysis) {
    auto e = evaluation("block cube(width = 10, length = 10, height = 10);\n"
                        "block top(width = 10, length = 10, height = 1);\nattach top.bottom to cube.top;\n"
                        "analysis {\n" + analysis + "}\n");
    auto deck = solve::calculixDeck(session::problemOf(e), solve::quadraticMesh(cubeMesh(10)));
    CHECK_FALSE(deck.deck);
    Diagnostics missing = solve::missingForSolve(session::problemOf(e));
    std::vector<std::string> found;
    for (const Diagnostic& d : missing.all()) found.push_back(d.code + " " + at(d));
    return found;
  };
  using Found = std::vector<std::string>;
  const std::string material = "material m(E = 1, nu = 0);\n", fix = "fix cube.left;\n", load = "load cube.top pressure 1;\n";
  CHECK(lacks(fix + load) == Found{"no-material 4:1"});  // one error for the view, not one per feature
  CHECK(lacks(material + "use m for cube;\n" + fix + load) == Found{"no-material 2:7"});
  CHECK(lacks(material + "use m;\n" + load) == Found{"no-support 4:1"});
  CHECK(lacks(material + "use m;\n" + fix) == Found{"no-load 4:1"});
  CHECK(lacks("") == Found{"no-material 4:1", "no-support 4:1", "no-load 4:1"});
}

TEST_CASE("a failed ccx run is reported in the solver's words and its files are kept", "[solve]") {
  TempDir dir("featc_ccx");
  auto e = evaluation(kCube);
  auto deck = solve::calculixDeck(session::problemOf(e), solve::quadraticMesh(cubeMesh(10))).deck;
  REQUIRE(deck);
  std::string broken = std::regex_replace(deck->text, std::regex("MATERIAL=M0_steel"), "MATERIAL=nothing");
  std::ofstream(dir.file("broken.inp")) << broken;
  auto run = solve::runCalculix(dir.file("broken.inp"));
  CHECK(!run.ok);
  CHECK_THAT(run.message, Catch::StartsWith("ccx failed (exit status 201):\n*ERROR reading *SOLID SECTION: "
                                            "nonexistent material\n*ERROR reading *SOLID SECTION. Card image:\n"
                                            "*SOLIDSECTION,ELSET=E0_CUBE,MATERIAL=NOTHING\n"));
  CHECK_THAT(run.message, Catch::EndsWith("(and 3 more *ERROR lines in " + run.log.string() + ")"));
  CHECK(std::filesystem::exists(dir.file("broken.inp")));
  CHECK(std::filesystem::exists(run.log));
  CHECK(!std::filesystem::exists(dir.file("broken.frd")));

  auto missing = solve::runCalculix(dir.file("broken.inp"), "no-such-ccx");
  CHECK(!missing.ok);
  CHECK(missing.message == "cannot run 'no-such-ccx': No such file or directory");
  auto silent = solve::runCalculix(dir.file("broken.inp"), "true");
  CHECK(!silent.ok);
  CHECK_THAT(silent.message, Catch::StartsWith("true wrote no results (" + dir.file("broken.frd") + ")"));
}

}  // namespace featc::test
