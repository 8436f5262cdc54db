#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/temp_dir.hpp"

using namespace featc;

namespace {

using test::Run;
using test::runCli;

std::string example(const std::string& name) {
  return std::string(FEATC_SOURCE_DIR) + "/examples/" + name;
}

std::string writeScript(const std::string& name, const std::string& text) {
  auto path = test::processScratch().file(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("bad command lines exit with 2 and say why", "[cli]") {
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  for (const auto& c : std::vector<Case>{
           {{}, "usage:"},
           {{"frobnicate"}, "unknown command 'frobnicate'"},
           {{"run"}, "needs a FILE"},
           {{"run", example("bed.feat"), "--view", "side"}, "--view takes"},
           {{"run", example("bed.feat"), "--view"}, "--view needs a value"},
           {{"run", example("bed.feat"), "--fast"}, "unknown option '--fast'"},
           {{"check", example("bed.feat"), "--json"}, "unknown option '--json'"},
           {{"run", example("bed.feat"), "extra.feat"}, "unexpected argument"},
           {{"run", "/nonexistent/x.feat"}, "cannot read '/nonexistent/x.feat'"},
           {{"check", std::string(FEATC_SOURCE_DIR) + "/examples"}, "it is a directory"},
           {{"repl", example("bed.feat"), "extra"}, "'featc repl' takes one FILE"},
           {{"run", example("bed.feat"), "--set", "nope=3"}, "no parameter or feature argument 'nope'"},
           {{"run", example("bed.feat"), "--set", "t"}, "NAME=VALUE"},
           {{"run", example("bed.feat"), "--set", "t=3 +"}, "not an expression"},
           {{"run", example("bed.feat"), "-o", "bed.obj"}, "unknown format"},
       }) {
    auto r = runCli(c.args);
    INFO(r.err);
    CHECK(r.code == cli::kExitUsage);
    CHECK(r.err.find(c.says) != std::string::npos);
  }
}

TEST_CASE("help and version exit with 0", "[cli]") {
  CHECK(runCli({"--help"}).code == 0);
  CHECK(runCli({"--version"}).out.rfind("featc ", 0) == 0);
}

TEST_CASE("check reports diagnostics and exits 1 on errors, 0 on warnings", "[cli]") {
  auto ok = runCli({"check", example("bed.feat")});
  CHECK(ok.code == 0);
  CHECK(ok.out.find("ok, 5 features, 17 constraints") != std::string::npos);

  auto warn = writeScript("warn.feat",
                          "block a(width = 1, length = 1, height = 1);\n"
                          "block b(width = 1, length = 1, height = 1);\n");
  auto w = runCli({"check", warn});
  CHECK(w.code == 0);
  CHECK(w.err.find(":2:7: warning: 'b' has no constraints") != std::string::npos);

  auto bad = writeScript("bad.feat", "block a(width = -1, length = 1, height = 1);\n");
  auto e = runCli({"check", bad});
  CHECK(e.code == cli::kExitScriptError);
  CHECK(e.err.find("/bad.feat:1:9: error: 'a.width' must be positive, got -1\n"
                   "  block a(width = -1, length = 1, height = 1);\n"
                   "          ^~~~~\n") != std::string::npos);
}

TEST_CASE("option --set changes a parameter before anything is derived", "[cli]") {
  auto r = runCli({"run", example("bed.feat"), "--json", "--set", "t=25", "--set", "W=2*500"});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("\"t\": 25") != std::string::npos);
  CHECK(r.out.find("\"W\": 1000") != std::string::npos);
}

TEST_CASE("option -o writes STEP, STL and BREP through a temporary file", "[cli]") {
  std::filesystem::path dir = test::processScratch().path;
  for (const std::string ext : {".step", ".stl", ".brep"}) {
    auto path = (dir / ("rib" + ext)).string();
    std::filesystem::remove(path);
    auto r = runCli({"run", example("rib.feat"), "-o", path});
    INFO(r.err);
    REQUIRE(r.code == 0);
    CHECK(std::filesystem::file_size(path) > 100);
  }
  std::ifstream step(dir / "rib.step");
  std::string first;
  std::getline(step, first);
  CHECK(first.rfind("ISO-10303-21", 0) == 0);
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
}

TEST_CASE("a STEP export declares the script's units", "[cli]") {
  auto path = test::processScratch().file("table.step");
  auto r = runCli({"run", example("table.feat"), "-o", path});
  REQUIRE(r.code == 0);
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(text.str().find("SI_UNIT(.CENTI.,.METRE.)") != std::string::npos);
  // ... with the coordinates as they are, not scaled to millimetres: the
  // top's far upper corner lies at (120, 80, 78) cm.
  CHECK(text.str().find("CARTESIAN_POINT('',(120.,80.,78.))") != std::string::npos);
}

TEST_CASE("option -o into a missing directory fails with 1 and leaves nothing", "[cli]") {
  auto r = runCli({"run", example("rib.feat"), "-o", "/nonexistent/dir/rib.step"});
  CHECK(r.code == cli::kExitScriptError);
  CHECK(r.err.find("cannot write '/nonexistent/dir/rib.step'") != std::string::npos);
}

TEST_CASE("every command prints its own usage with --help or -h and exits 0", "[cli]") {
  for (std::string command : {"check", "run", "mesh", "diff", "repl"})
    for (std::string flag : {"--help", "-h"}) {
      auto r = runCli({command, flag});
      INFO(command << " " << flag << ": " << r.err);
      CHECK(r.code == 0);
      CHECK(r.out.rfind("usage: featc " + command + " ", 0) == 0);
      CHECK(r.err.empty());
    }
  // With a file too, and the REPL opens nothing called --help.
  CHECK(runCli({"run", example("bed.feat"), "--help"}).out.rfind("usage: featc run ", 0) == 0);
  CHECK(runCli({"--help"}).out.find("featc mesh FILE") != std::string::npos);
}

TEST_CASE("a usage error is one line and a pointer to the command's --help", "[cli]") {
  auto r = runCli({"run", example("bed.feat"), "--fast"});
  CHECK(r.code == cli::kExitUsage);
  CHECK(r.err == "featc: unknown option '--fast' for 'featc run'\nTry 'featc run --help'.\n");
  auto unknown = runCli({"frobnicate"});
  CHECK(unknown.err == "featc: unknown command 'frobnicate'\nTry 'featc --help'.\n");
}

TEST_CASE("every -o of run is written, and an STL says which beams it cannot hold", "[cli]") {
  std::string step = test::processScratch().file("table.step"), stl = test::processScratch().file("table.stl");
  auto r = runCli({"run", example("table.feat"), "--view", "analysis", "-o", step, "-o", stl});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(std::filesystem::exists(step));
  CHECK(std::filesystem::exists(stl));
  CHECK(r.out.find("wrote " + step + "\n") != std::string::npos);
  CHECK(r.out.find("wrote " + stl + "\n") != std::string::npos);
  CHECK(r.err.find("featc: warning: an STL holds surfaces only: the beams 'leg1', 'leg2', 'leg3', 'leg4', "
                   "'stretcher' are not in '" + stl + "'") != std::string::npos);
  // One deck, one mesh file: a second one is a usage error, not a silent choice.
  auto decks = runCli({"run", example("bed.feat"), "--view", "analysis", "--mesh", "-o", "a.inp", "-o", "b.inp"});
  CHECK(decks.code == cli::kExitUsage);
  CHECK(decks.err.find("a second deck (the first is 'a.inp')") != std::string::npos);
  auto meshes = runCli({"mesh", example("rib.feat"), "-o", "a.msh", "-o", "b.msh"});
  CHECK(meshes.code == cli::kExitUsage);
  CHECK(meshes.err.find("-o given twice") != std::string::npos);
}

TEST_CASE("every command given --json prints a document on failure too, with the same exit code", "[cli]") {
  std::string broken = writeScript("broken.feat", "block a(width = 1, length = 1, height = 0);\n");
  std::string metres = writeScript("metres.feat", "units m;\nblock a(width = 1, length = 1, height = 1);\n");
  std::string millimetres = writeScript("mm.feat", "units mm;\nblock a(width = 1, length = 1, height = 1);\n");
  std::string cube = writeScript("cube.feat", "block cube(width = 10, length = 10, height = 10);\n"
                                              "analysis { material m(E = 1000, nu = 0.3); use m; fix cube.left;\n"
                                              "  load cube.right force (1, 0, 0); mesh size 5; }\n");
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string error;  // the document's error code; empty: the errors are in its diagnostics
  };
  ::setenv("FEATC_CCX", "false", 1);
  for (const auto& c : std::vector<Case>{
           {{"mesh", example("bed.feat"), "--uniform", "-o", test::processScratch().file("bed.msh"), "--json"}, 1,
            "boundary-not-recovered"},
           {{"mesh", broken, "-o", test::processScratch().file("broken.msh"), "--json"}, 1, ""},
           {{"diff", metres, millimetres, "--json"}, 1, "different-units"},
           {{"diff", broken, metres, "--json"}, 1, ""},
           {{"run", broken, "--json"}, 1, ""},
           {{"run", cube, "--view", "analysis", "--mesh", "--solve", "--json", "-o",
             test::processScratch().file("cube.inp")},
            1, "solver-failed"},
           {{"mesh", example("rib.feat"), "-o", "x.stl", "--json"}, 2, "usage"},
       }) {
    auto r = runCli(c.args);
    INFO(c.args[0] << " " << c.args[1] << ": " << r.err);
    CHECK(r.code == c.code);
    auto doc = nlohmann::json::parse(r.out);
    if (c.error.empty()) {
      CHECK_FALSE(doc.at("diagnostics").empty());
      CHECK(doc.at("diagnostics")[0].at("severity") == "error");
    } else {
      CHECK(doc.at("error").at("code") == c.error);
      CHECK_FALSE(doc.at("error").at("message").get<std::string>().empty());
    }
  }
  ::unsetenv("FEATC_CCX");
}

TEST_CASE("the design view is shown and exported when only the analysis view has conflicting adjustments", "[cli]") {
  // Two plates of different thicknesses on one block pull its top two ways.
  std::string script = writeScript(
      "conflict.feat",
      "block a(width = 100, length = 40, height = 20);\n"
      "block b(width = 30, length = 40, height = 10);\n"
      "attach b.bottom to a.top; position b.left to a.left = 0; position b.front to a.front = 0;\n"
      "block c(width = 30, length = 40, height = 20);\n"
      "attach c.bottom to a.top; position c.right to a.right = 0; position c.front to a.front = 0;\n"
      "analysis { plate b; plate c; }\n");
  std::string step = test::processScratch().file("conflict.step");
  auto design = runCli({"run", script, "--view", "design", "-o", step});
  INFO(design.err);
  CHECK(design.code == 0);
  CHECK(design.err.find("warning: the analysis view cannot be derived: conflicting adjustments of 'a.top'") !=
        std::string::npos);
  CHECK(design.out.find("volume 116000 mm^3") != std::string::npos);
  CHECK(std::filesystem::exists(step));
  auto json = runCli({"run", script, "--json"});
  CHECK(json.code == 0);
  CHECK(nlohmann::json::parse(json.out)["diagnostics"][0]["severity"] == "warning");

  auto analysis = runCli({"run", script, "--view", "analysis"});
  CHECK(analysis.code == 1);
  CHECK(analysis.err.find("error: conflicting adjustments of 'a.top'") != std::string::npos);
  auto check = runCli({"check", script});
  CHECK(check.code == 1);
  CHECK(check.err.find("error: conflicting adjustments of 'a.top'") != std::string::npos);
}

TEST_CASE("featc run --faces lists the design view's faces by the script's names", "[cli]") {
  auto r = runCli({"run", std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat", "--faces"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("faces of the design view") &&
                        Catch::Contains("head.left = rail_l.left, foot.left          410000       (0, 1000, 248.902439)") &&
                        Catch::Contains("head.back#2                                 135000") &&
                        Catch::Contains("rail_r.left                                 352800       (880, 1000, 260)          (-1, 0, 0)"));
}
