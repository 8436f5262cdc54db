// featc run --view analysis --mesh [--solve]: the deck's errors as the
// command line reports them, the bed's deck, a failing solver, and the
// usage errors.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/support/cli.hpp"
#include "tests/support/deck.hpp"
#include "tests/support/temp_dir.hpp"

namespace featc::test {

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

TEST_CASE("a plate meeting a solid is refused: CalculiX would join them by a hinge", "[solve]") {
  std::string rib = std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat";
  TempDir dir("featc_deck");
  auto r = runCli({"run", rib, "--view", "analysis", "--mesh", "-o", dir.file("rib.inp")});
  CHECK(r.code == 1);
  CHECK(r.err.find(rib + ":11:7: error: 'rib' is a plate meeting a solid: CalculiX joins plates "
                   "to solids by their displacements only, a hinge that passes no moment; keep 'rib' 3D "
                   "(`keep rib;`) to solve this model") == 0);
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
  // fix head.bottom, foot.bottom: the plates' edges at z = 0 (y = 10 and
  // 1990), in their node sets, clamped: displacements by set, rotations
  // node by node.
  auto head = setMembers(deck, "*NSET, NSET=E0_head_bottom"), foot = setMembers(deck, "*NSET, NSET=E3_foot_bottom");
  CHECK(head.size() > 2 * 880 / 25);
  CHECK(foot.size() == head.size());
  for (const auto* set : {&head, &foot})
    for (std::size_t n : *set) {
      const Vec3& p = nodes[n - 1];
      CHECK(p[2] == 0);
      CHECK((p[1] == Approx(10) || p[1] == Approx(1990)));
    }
  auto fixed = section(deck, "*BOUNDARY");
  REQUIRE(fixed.size() == 2 + head.size() + foot.size());
  CHECK(fixed[0] == "E0_head_bottom, 1, 3");
  CHECK(fixed[1] == "E3_foot_bottom, 1, 3");
  for (std::size_t i = 2; i < fixed.size(); ++i) CHECK(fixed[i].substr(fixed[i].find(',')) == ", 4, 6");
  // load base.top pressure 0.002: every shell of the base (feature 4), pushed down.
  auto base = section(deck, "*ELEMENT, TYPE=S6, ELSET=E4_base");
  CHECK(setMembers(deck, "*ELSET, ELSET=E4_base_top").size() == base.size());
  CHECK(section(deck, "*DLOAD") == std::vector<std::string>{"E4_base_top, P, -0.002"});
  CHECK(deck.find("*SHELL SECTION, ELSET=E4_base, MATERIAL=M0_steel\n20\n") != std::string::npos);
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

TEST_CASE("run --mesh refuses an analysis view of solids that omits a feature, at the feature", "[solve]") {
  TempDir dir("featc_solve_omit");
  std::string script = dir.file("omit.feat");
  std::ofstream(script) << "block a(width = 10, length = 10, height = 10);\n"
                           "block b(width = 2, length = 2, height = 2);\nattach b.bottom to a.top;\n"
                           "analysis { omit b; }\n";
  auto r = runCli({"run", script, "--view", "analysis", "--mesh"});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains(script + ":2:7: error: the analysis view") &&
                        Catch::Contains("omitted feature 'b' and has no plates or beams"));
  CHECK_FALSE(std::filesystem::exists(dir.file("omit.ccx")));
}

TEST_CASE("a failed --solve leaves no earlier solve's results beside its deck", "[solve]") {
  TempDir dir("featc_ccx_stale");
  std::ofstream(dir.file("cube.feat")) << "block cube(width = 10, length = 10, height = 10);\n"
                                          "analysis { material m(E = 1000, nu = 0.3); use m; fix cube.left;\n"
                                          "  load cube.right force (1, 0, 0); mesh size 5; }\n";
  std::filesystem::create_directories(dir.file("cube.ccx"));
  for (const char* old : {"cube.ccx/cube.frd", "cube.ccx/cube.dat", "cube.ccx/cube.vtu"})
    std::ofstream(dir.file(old)) << "from an earlier solve\n";
  ::setenv("FEATC_CCX", "false", 1);
  auto r = runCli({"run", dir.file("cube.feat"), "--view", "analysis", "--mesh", "--solve"});
  ::unsetenv("FEATC_CCX");
  CHECK(r.code == 1);
  CHECK(std::filesystem::exists(dir.file("cube.ccx/cube.inp")));
  for (const char* old : {"cube.ccx/cube.frd", "cube.ccx/cube.dat", "cube.ccx/cube.vtu"})
    CHECK_FALSE(std::filesystem::exists(dir.file(old)));
}

TEST_CASE("every example but the rib writes its deck from its own analysis block", "[solve][slow]") {
  TempDir dir("featc_examples_decks");
  for (const std::string name : {"bed", "bracket", "pins", "table"}) {
    std::string deck = dir.file(name + ".inp");
    auto r = runCli({"run", std::string(FEATC_SOURCE_DIR) + "/examples/" + name + ".feat", "--view", "analysis",
                     "--mesh", "-o", deck});
    INFO(name << ": " << r.err);
    CHECK(r.code == 0);
    CHECK(std::filesystem::file_size(deck) > 0);
  }
}

TEST_CASE("a missing material, support or load warns in check and stops --solve before meshing", "[solve]") {
  TempDir dir("featc_missing");
  std::string script = dir.file("cube.feat");
  std::ofstream(script) << "block cube(width = 10, length = 10, height = 10);\n"
                           "analysis { material m(E = 1, nu = 0); use m; fix cube.bottom; }\n";
  auto check = runCli({"check", script});
  CHECK(check.code == 0);
  CHECK(check.err.find(script + ":2:1: warning: for --solve: the analysis view has no load") == 0);
  auto solve = runCli({"run", script, "--view", "analysis", "--mesh", "--solve", "-o", dir.file("cube.inp")});
  CHECK(solve.code == 1);
  CHECK(solve.err.find(script + ":2:1: error: the analysis view has no load") != std::string::npos);
  CHECK(solve.out.find("mesh:") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("cube.inp")));
}

}  // namespace featc::test
