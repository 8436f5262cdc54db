// The CalculiX deck on hand-made meshes, the run's failures, the .frd reader
// and the results VTU (cli/calculix_*.cpp).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cli/calculix_deck.hpp"
#include "cli/calculix_results.hpp"
#include "cli/calculix_run.hpp"
#include "cli/report.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/script.hpp"
#include "tests/support/temp_dir.hpp"

namespace featc::test {
namespace {


session::Evaluation evaluation(const std::string& text) {
  auto e = session::evaluateScript(source(text), {.overrides = {}, .buildGeometry = false});
  INFO(cli::formatDiagnostics(e.diagnostics));
  REQUIRE(e.analysed);
  return e;
}

// The cube [x0, x0 + a]^3 as the six tets around its diagonal, positively
// oriented, appended to `m` for feature `feature`.
void addCube(mesh::MixedMesh& m, double x0, double a, std::uint32_t feature) {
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

mesh::MixedMesh cubeMesh(double a) {
  mesh::MixedMesh m;
  m.featureNames = {"cube"};
  addCube(m, 0, a, 0);
  return m;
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

// The data lines after `keyword` up to the next keyword line.
std::vector<std::string> section(const std::string& deck, const std::string& keyword) {
  std::istringstream in(deck.substr(deck.find(keyword + "\n") + keyword.size() + 1));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line) && line[0] != '*';) lines.push_back(line);
  return lines;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) values.push_back(std::stod(field));
  return values;
}

TEST_CASE("the quadratic mesh adds one node in the middle of every edge", "[solve]") {
  auto m = cubeMesh(10);
  auto q = cli::quadraticMesh(m);
  // The six tets have the cube's 12 edges, 6 face diagonals and the long diagonal.
  CHECK(q.points.size() == 8 + 19);
  CHECK(q.cornerCount == 8);
  for (const auto& t : q.tets) {
    const int ends[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < 3; ++i)
        CHECK(q.points[t[4 + k]][i] == Approx(0.5 * (q.points[t[ends[k][0]]][i] + q.points[t[ends[k][1]]][i])));
  }
}

TEST_CASE("the deck holds the nodes, C3D10 elements, material, support and loads on their entities", "[solve]") {
  auto e = evaluation(kCube);
  auto q = cli::quadraticMesh(cubeMesh(10));
  auto result = cli::calculixDeck(e, q);
  INFO(cli::formatDiagnostics(result.diagnostics));
  REQUIRE(result.deck);
  const std::string& deck = result.deck->text;
  CHECK(section(deck, "*NODE, NSET=NALL").size() == q.points.size());
  CHECK(section(deck, "*ELEMENT, TYPE=C3D10, ELSET=E0_cube").size() == 6);
  CHECK(section(deck, "*ELASTIC") == std::vector<std::string>{"210000, 0.3"});
  CHECK(section(deck, "*DENSITY") == std::vector<std::string>{"7.85e-09"});
  CHECK(deck.find("*SOLID SECTION, ELSET=E0_cube, MATERIAL=M0_steel\n") != std::string::npos);

  // fix cube.left: the 4 corners and 5 edge middles of the face x = 0, three DOFs each.
  auto fixed = section(deck, "*BOUNDARY");
  CHECK(fixed.size() == 9);
  for (const auto& line : fixed) {
    auto v = numbers(line);
    CHECK(q.points[static_cast<std::size_t>(v[0]) - 1][0] == 0);
    CHECK((v[1] == 1 && v[2] == 3));
  }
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
  // The pressure on the two tet faces at z = 10, pushing into their tets.
  auto pressures = section(deck, "*DLOAD");
  REQUIRE(pressures.size() == 2);
  const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  for (const auto& line : pressures) {
    std::smatch match;
    REQUIRE(std::regex_match(line, match, std::regex(R"((\d+), P([1-4]), 2)")));
    const auto& tet = q.tets[std::stoul(match[1]) - 1];
    for (int k : faces[std::stoi(match[2]) - 1]) CHECK(q.points[tet[k]][2] == 10);
  }
  CHECK(deck.find("*STATIC\n") != std::string::npos);
  CHECK(deck.find("*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n") != std::string::npos);
  CHECK(result.deck->elementFeature == std::vector<std::uint32_t>(6, 0));
}

TEST_CASE("an entity on which no node of the mesh lies is an error at its directive", "[solve]") {
  // The block is 20 wide, the mesh covers only x <= 10: nothing on cube.right.
  auto e = evaluation(std::regex_replace(kCube, std::regex("width = 10"), "width = 20"));
  auto result = cli::calculixDeck(e, cli::quadraticMesh(cubeMesh(10)));
  REQUIRE(!result.deck);
  REQUIRE(result.diagnostics.all().size() == 1);
  const auto& d = result.diagnostics.all()[0];
  CHECK(d.code == "entity-without-nodes");
  CHECK(d.message == "no node of the mesh lies on 'cube.right' (the face in the analysis view); is it "
                     "covered by another feature?");
  CHECK(at(d) == "6:3");
}

TEST_CASE("a pressure on a face covered by another feature is an error at its directive", "[solve]") {
  TempDir dir("featc_deck");
  std::ofstream(dir.file("two.feat")) << "block a(width = 10, length = 10, height = 10);\n"
                                         "block b(width = 10, length = 10, height = 10);\n"
                                         "attach b.left to a.right; position b.front to a.front;\n"
                                         "position b.bottom to a.bottom;\n"
                                         "analysis { material m(E = 1000, nu = 0.3); use m; fix a.left;\n"
                                         "  load a.right pressure 1; mesh size 5; }\n";
  auto r = runCli({"run", dir.file("two.feat"), "--view", "analysis", "--mesh"});
  CHECK(r.code == 1);
  // Whether some node happens to lie on the covered face, inside the solid,
  // depends on the node placement ("no node" or "no element face or edge").
  CHECK(r.err.find(dir.file("two.feat") + ":6:3: error: no ") == 0);
  CHECK(r.err.find(" of the mesh lies on 'a.right' (the face in the analysis view); is it covered by another "
                   "feature?") != std::string::npos);
}

TEST_CASE("a feature the mesh does not join to any support is an error at its name", "[solve]") {
  auto e = evaluation("block a(width = 10, length = 10, height = 10);\n"
                      "block b(width = 10, length = 10, height = 10);\n"
                      "position b.left to a.right = -10; position b.front to a.front;\n"
                      "position b.bottom to a.bottom;\n"
                      "analysis { material m(E = 1, nu = 0); use m; fix a.left; }\n");
  mesh::MixedMesh m;
  m.featureNames = {"a", "b"};
  addCube(m, 0, 10, 0);
  addCube(m, 20, 10, 1);
  auto result = cli::calculixDeck(e, cli::quadraticMesh(m));
  REQUIRE(!result.deck);
  const auto& d = only(result.diagnostics, Severity::Error);
  CHECK(d.code == "unsupported-part");
  CHECK(at(d) == "2:7");
  CHECK(d.message == "'b' is not joined to any support in the analysis view's mesh: nothing holds it (does a "
                     "gap separate it from the rest? add a `fix` on it)");
}

TEST_CASE("a plate meeting a solid is refused: CalculiX would join them by a hinge", "[solve]") {
  TempDir dir("featc_deck");
  std::ifstream in(std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat");
  std::string rib((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir.file("rib.feat")) << rib << "analysis { material m(E = 210000, nu = 0.3); use m;\n"
                                          "  fix body.bottom; load rib.top force (0, 100, 0); mesh size 6; }\n";
  auto r = runCli({"run", dir.file("rib.feat"), "--view", "analysis", "--mesh"});
  CHECK(r.code == 1);
  CHECK(r.err.find(dir.file("rib.feat") + ":11:7: error: 'rib' is a plate meeting a solid: CalculiX joins plates "
                   "to solids by their displacements only, a hinge that passes no moment; keep 'rib' 3D "
                   "(`keep rib;`) to solve this model") == 0);
}

TEST_CASE("elements that do not fit a feature's abstraction are refused", "[solve]") {
  auto e = evaluation(kCube);
  mesh::MixedMesh m;
  m.featureNames = {"cube"};
  m.points = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  m.triangles = {{0, 1, 2}};
  m.triangleFeature = {0};
  auto result = cli::calculixDeck(e, cli::quadraticMesh(m));
  REQUIRE(!result.deck);
  const auto& d = only(result.diagnostics, Severity::Error);
  CHECK(d.code == "unsupported-element");
  CHECK(d.message ==
        "'cube' is a solid in the analysis view but its mesh has triangles: CalculiX has no section for "
        "that (solids take tetrahedra, plates triangles, beams segments)");
}

TEST_CASE("a meshed feature without a material, and a model without a support, are errors", "[solve]") {
  auto noMaterial = evaluation("block cube(width = 10, length = 10, height = 10);\n"
                               "analysis { fix cube.left; }\n");
  auto a = cli::calculixDeck(noMaterial, cli::quadraticMesh(cubeMesh(10)));
  CHECK(only(a.diagnostics, Severity::Error).code == "no-material");
  auto noSupport = evaluation("block cube(width = 10, length = 10, height = 10);\n"
                              "analysis { material m(E = 1, nu = 0); use m; }\n");
  auto b = cli::calculixDeck(noSupport, cli::quadraticMesh(cubeMesh(10)));
  const auto& d = only(b.diagnostics, Severity::Error);
  CHECK(d.code == "no-support");
  CHECK(at(d) == "2:1");
}

TEST_CASE("the bed's deck clamps the boards' bottom edges and loads every shell of the base", "[solve]") {
  TempDir dir("featc_bed");
  auto r = runCli({"run", std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat", "--view", "analysis", "--mesh",
                   "-o", dir.file("bed.inp")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::ifstream in(dir.file("bed.inp"));
  std::string deck((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Vec3> nodes;
  for (const auto& line : section(deck, "*NODE, NSET=NALL")) {
    auto v = numbers(line);
    nodes.push_back({v[1], v[2], v[3]});
  }
  // fix head.bottom, foot.bottom: the plates' edges at z = 0 (y = 10 and 1990), clamped.
  auto fixed = section(deck, "*BOUNDARY");
  CHECK(fixed.size() > 2 * 2 * 880 / 25);
  for (const auto& line : fixed) {
    auto v = numbers(line);
    const Vec3& p = nodes[static_cast<std::size_t>(v[0]) - 1];
    CHECK(p[2] == 0);
    CHECK((p[1] == Approx(10) || p[1] == Approx(1990)));
    CHECK(v[2] == 6);
  }
  // load base.top pressure 0.002: every shell of the base (feature 4), pushed down.
  auto base = section(deck, "*ELEMENT, TYPE=S6, ELSET=E4_base");
  auto pressures = section(deck, "*DLOAD");
  CHECK(pressures.size() == base.size());
  for (const auto& line : pressures) CHECK(line.substr(line.find(',')) == ", P, -0.002");
  CHECK(deck.find("*SHELL SECTION, ELSET=E4_base, MATERIAL=M0_steel\n20\n") != std::string::npos);
}

TEST_CASE("a failed ccx run is reported in the solver's words and its files are kept", "[solve]") {
  TempDir dir("featc_ccx");
  auto e = evaluation(kCube);
  auto deck = cli::calculixDeck(e, cli::quadraticMesh(cubeMesh(10))).deck;
  REQUIRE(deck);
  std::string broken = std::regex_replace(deck->text, std::regex("MATERIAL=M0_steel"), "MATERIAL=nothing");
  std::ofstream(dir.file("broken.inp")) << broken;
  auto run = cli::runCalculix(dir.file("broken.inp"));
  CHECK(!run.ok);
  CHECK_THAT(run.message, Catch::StartsWith("ccx failed (exit status 201):\n*ERROR reading *SOLID SECTION: "
                                            "nonexistent material\n*ERROR reading *SOLID SECTION. Card image:\n"
                                            "*SOLIDSECTION,ELSET=E0_CUBE,MATERIAL=NOTHING\n"));
  CHECK_THAT(run.message, Catch::EndsWith("(and 3 more *ERROR lines in " + run.log.string() + ")"));
  CHECK(std::filesystem::exists(dir.file("broken.inp")));
  CHECK(std::filesystem::exists(run.log));
  CHECK(!std::filesystem::exists(dir.file("broken.frd")));

  auto missing = cli::runCalculix(dir.file("broken.inp"), "no-such-ccx");
  CHECK(!missing.ok);
  CHECK(missing.message == "cannot run 'no-such-ccx': No such file or directory");
  auto silent = cli::runCalculix(dir.file("broken.inp"), "true");
  CHECK(!silent.ok);
  CHECK_THAT(silent.message, Catch::StartsWith("true wrote no results (" + dir.file("broken.frd") + ")"));
}

TEST_CASE("featc run --solve reports a failing solver, keeps the deck and exits 1", "[solve]") {
  TempDir dir("featc_ccx");
  std::ofstream(dir.file("cube.feat")) << "block cube(width = 10, length = 10, height = 10);\n"
                                          "analysis { material m(E = 1000, nu = 0.3); use m; fix cube.left;\n"
                                          "  load cube.right force (1, 0, 0); mesh size 5; }\n";
  ::setenv("FEATC_CCX", "false", 1);
  auto r = runCli({"run", dir.file("cube.feat"), "--view", "analysis", "--mesh", "--solve"});
  ::unsetenv("FEATC_CCX");
  CHECK(r.code == 1);
  CHECK(r.err.find("featc: error: the solver failed: false failed (exit status 1)") == 0);
  std::string deck = dir.file("cube.ccx/cube.inp");
  CHECK(r.err.find("the deck (with the mesh) is kept: " + deck) != std::string::npos);
  CHECK(std::filesystem::exists(deck));
  CHECK(r.out.find("wrote " + deck + "\n") != std::string::npos);
}

TEST_CASE("run --mesh and --solve are usage errors outside the analysis view or without --mesh", "[solve]") {
  std::string bed = std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat";
  auto design = runCli({"run", bed, "--mesh"});
  CHECK(design.code == 2);
  CHECK(design.err.find("featc: --mesh meshes the analysis view: add --view analysis") == 0);
  auto solveAlone = runCli({"run", bed, "--view", "analysis", "--solve"});
  CHECK(solveAlone.code == 2);
  CHECK(solveAlone.err.find("featc: --solve, -o OUT.inp and -o OUT.vtu go with --mesh") == 0);
  auto vtuAlone = runCli({"run", bed, "--view", "analysis", "--mesh", "-o", "x.vtu"});
  CHECK(vtuAlone.code == 2);
  CHECK(vtuAlone.err.find("featc: -o OUT.vtu holds results: it needs --solve") == 0);
}

// An .frd of one 15-node wedge (a shell expanded by CalculiX) written by hand
// as ccx writes it: fixed-width fields, negative values touching.
std::string wedgeFrd() {
  std::ostringstream f;
  const Vec3 corners[6] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {2, 0, 1}, {0, 2, 1}};
  // The .frd's order: corners, bottom edge middles, vertical edge middles, top edge middles.
  const int mids[9][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 4}, {2, 5}, {3, 4}, {4, 5}, {5, 3}};
  std::vector<Vec3> p(corners, corners + 6);
  for (const auto& m : mids) p.push_back(0.5 * (p[m[0]] + p[m[1]]));
  char line[128];
  f << "    1C\n    2C                            15                                     1\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, " -1%10zu%12.5E%12.5E%12.5E\n", i + 1, p[i][0], p[i][1], p[i][2]);
    f << line;
  }
  f << " -3\n    3C                             1                                     1\n"
    << " -1         1    5    0    1\n -2";
  for (int i = 1; i <= 10; ++i) f << std::string(9 - (i >= 10), ' ') << i;
  f << "\n -2";
  for (int i = 11; i <= 15; ++i) f << "        " << i;
  f << "\n -3\n    1PSTEP                         1           1           1\n"
    << "  100CL  101 1.000000000            15                     0    1           1\n"
    << " -4  DISP        4    1\n -5  D1          1    2    1    0\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, " -1%10zu%12.5E%12.5E%12.5E\n", i + 1, -0.5 * static_cast<double>(i), -1e-3, -2.0);
    f << line;
  }
  f << " -3\n    1PSTEP                         2           1           1\n"
    << " -4  STRESS      6    1\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, " -1%10zu%12.5E%12.5E%12.5E%12.5E%12.5E%12.5E\n", i + 1, -100.0, 0.0, 0.0,
                  0.0, 0.0, i == 3 ? -50.0 : 0.0);
    f << line;
  }
  f << " -3\n 9999\n";
  return f.str();
}

TEST_CASE("the .frd reader cuts fields by column and finds each feature's largest values", "[solve]") {
  TempDir dir("featc_frd");
  std::ofstream(dir.file("w.frd")) << wedgeFrd();
  std::string error;
  auto frd = cli::readFrd(dir.file("w.frd"), error);
  INFO(error);
  REQUIRE(frd);
  REQUIRE(frd->points.size() == 15);
  CHECK(frd->displacement[14][0] == Approx(-7));
  CHECK(frd->displacement[14][1] == Approx(-1e-3));
  REQUIRE(frd->elements.size() == 1);
  CHECK(frd->elements[0].type == 5);
  CHECK(frd->elements[0].nodes.size() == 15);
  auto results = cli::featureResults(*frd, {0}, {"sheet"});
  REQUIRE(results.size() == 1);
  CHECK(results[0].feature == "sheet");
  CHECK(results[0].maxDisplacement == Approx(std::sqrt(49 + 1e-6 + 4)));
  CHECK(results[0].maxVonMises == Approx(std::sqrt(100.0 * 100 + 3 * 50 * 50)));
  CHECK(cli::vonMises({100, 0, 0, 0, 0, 0}) == Approx(100));

  std::ofstream(dir.file("bad.frd")) << "    2C\n -1 garbage\n";
  CHECK(!cli::readFrd(dir.file("bad.frd"), error));
  CHECK(error == "'" + dir.file("bad.frd") + "' is not a CalculiX result file as expected: a node record is "
                 "malformed at line 2");
  CHECK(!cli::readFrd(dir.file("none.frd"), error));
  CHECK(error == "cannot read '" + dir.file("none.frd") + "'");
}

TEST_CASE("the results VTU orders a quadratic wedge's nodes as VTK does", "[solve]") {
  TempDir dir("featc_frd");
  std::ofstream(dir.file("w.frd")) << wedgeFrd();
  std::string error;
  auto frd = cli::readFrd(dir.file("w.frd"), error);
  REQUIRE(frd);
  REQUIRE(!cli::writeResultsVtu(*frd, {0}, dir.file("w.vtu")));
  std::ifstream in(dir.file("w.vtu"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto connectivity = text.substr(text.find("Name=\"connectivity\""));
  std::istringstream values(connectivity.substr(connectivity.find('>') + 1));
  std::vector<std::size_t> cell(15);
  for (auto& n : cell) values >> n;
  CHECK(text.find("Name=\"types\" format=\"ascii\">\n26\n") != std::string::npos);
  // VTK: corners, then the middles of the bottom edges, the top edges, the vertical edges.
  const int ends[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  for (int k = 0; k < 9; ++k)
    for (int i = 0; i < 3; ++i)
      CHECK(frd->points[cell[6 + k]][i] ==
            Approx(0.5 * (frd->points[cell[ends[k][0]]][i] + frd->points[cell[ends[k][1]]][i])));
  // VTK's first triangle of a wedge faces away from the second.
  const auto& p = frd->points;
  Vec3 normal = cross(p[cell[1]] - p[cell[0]], p[cell[2]] - p[cell[0]]);
  CHECK(dot(normal, p[cell[3]] - p[cell[0]]) < 0);
  CHECK(text.find("Name=\"von_mises\"") != std::string::npos);
  CHECK(text.find("Name=\"feature\" format=\"ascii\">\n0\n") != std::string::npos);
}

}  // namespace
}  // namespace featc::test
