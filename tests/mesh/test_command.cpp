// `featc mesh` through cli::runMesh.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "cli/mesh_command.hpp"

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run mesh(std::vector<std::string> args) {
  std::ostringstream out, err;
  int code = featc::cli::runMesh(args, out, err);
  return {code, out.str(), err.str()};
}

std::string example(const std::string& name) { return std::string(FEATC_SOURCE_DIR) + "/examples/" + name + ".feat"; }

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("featc_mesh_cmd_" + std::to_string(::getpid()) + name)).string();
}

}  // namespace

TEST_CASE("featc mesh --json reports nodes, elements, volume, time and quality", "[mesh][cli]") {
  std::string out = temporary(".vtu"), svg = temporary(".svg");
  Run r = mesh({example("rib"), "--nodes", "1500", "-o", out, "--report", svg, "--json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["nodes"].get<int>() > 1000);
  CHECK(j["elements"]["tetra"].get<int>() > 3000);
  CHECK(j["volume"].get<double>() > 0);
  CHECK(j["time_s"].get<double>() > 0);
  for (const char* key : {"q_min", "q_p1", "q_mean", "dihedral_min", "dihedral_max"})
    CHECK(j["quality"].contains(key));
  CHECK(std::filesystem::exists(out));
  CHECK(std::filesystem::exists(svg));
  std::filesystem::remove(out);
  std::filesystem::remove(svg);
}

TEST_CASE("featc mesh refuses an analysis view with plates or beams", "[mesh][cli]") {
  Run r = mesh({example("rib"), "--view", "analysis", "-o", temporary(".msh")});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("feature 'rib' as a plate"));
}

TEST_CASE("featc mesh usage errors exit with 2", "[mesh][cli]") {
  CHECK(mesh({example("rib")}).code == 2);                                         // no -o
  CHECK(mesh({example("rib"), "-o", "out.stl"}).code == 2);                         // unknown format
  CHECK(mesh({example("rib"), "--nodes", "10", "--size", "2", "-o", "a.msh"}).code == 2);
  CHECK(mesh({example("rib"), "--nodes", "many", "-o", "a.msh"}).code == 2);
  CHECK(mesh({"missing.feat", "-o", "a.msh"}).code == 2);
}

TEST_CASE("featc mesh of a model too fine for the nodes exits with 1 and a hint", "[mesh][cli]") {
  Run r = mesh({example("pins"), "--nodes", "1000", "-o", temporary(".msh")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("too fine") && Catch::Contains("hint: use --nodes"));
}

TEST_CASE("featc mesh --graded exits with 0 and writes the mesh", "[mesh][cli]") {
  std::string out = temporary("_graded.msh");
  Run r = mesh({example("rib"), "--graded", "--nodes", "3000", "-o", out, "--json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["nodes"].get<int>() > 2700);
  CHECK(std::abs(j["volume"].get<double>() - j["model_volume"].get<double>()) < 0.005 * j["model_volume"].get<double>());
  CHECK(std::filesystem::exists(out));
  std::filesystem::remove(out);
}
