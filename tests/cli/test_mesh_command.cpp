// `featc mesh` through the command line, in process.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "cli/commands.hpp"

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run mesh(std::vector<std::string> args) {
  std::ostringstream out, err;
  args.insert(args.begin(), "mesh");
  int code = featc::cli::runFeatc(args, out, err);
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

TEST_CASE("featc mesh --view analysis meshes the bed's plates, --json counts each kind", "[mesh][cli][mixed]") {
  std::string out = temporary("_bed.msh");
  Run r = mesh({example("bed"), "--view", "analysis", "-o", out, "--json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["nodes"].get<int>() > 4000);
  CHECK(j["elements"]["triangle"].get<int>() > 8000);
  CHECK(j["elements"]["segment"].get<int>() == 0);
  CHECK(j["elements"]["tetra"].get<int>() == 0);
  CHECK(j["spacing"].get<double>() == 25);
  CHECK(j["area"].get<double>() == Approx(j["model_area"].get<double>()).epsilon(1e-9));
  CHECK(j["quality"]["triangle_q_min"].get<double>() > 0.3);
  std::ifstream file(out);
  std::stringstream text;
  text << file.rdbuf();
  // One physical surface per plate, tagged by its feature index + 1, then
  // the plates' named edges.
  CHECK_THAT(text.str(), Catch::Contains("$PhysicalNames\n33\n2 1 \"head\"\n2 2 \"rail_l\"\n2 3 \"rail_r\"\n"
                                         "2 4 \"foot\"\n2 5 \"base\"\n1 6 \"") &&
                             Catch::Contains(" \"head.bottom\"\n"));
  std::filesystem::remove(out);
}

TEST_CASE("featc mesh --view analysis meshes the rib's body into tets and its plate into triangles", "[mesh][cli][mixed]") {
  std::string out = temporary("_rib.vtu");
  Run r = mesh({example("rib"), "--view", "analysis", "--nodes", "2000", "-o", out, "--json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["elements"]["tetra"].get<int>() > 5000);
  CHECK(j["elements"]["triangle"].get<int>() > 100);
  CHECK(j["area"].get<double>() == Approx(2500).epsilon(1e-9));
  std::filesystem::remove(out);
}

TEST_CASE("featc mesh --view analysis refuses what the mixed mesher cannot do", "[mesh][cli][mixed]") {
  SECTION("a view of solids with an omitted feature") {
    std::string script = temporary("_omit.feat");
    std::ofstream(script) << "block a(width = 10, length = 10, height = 10);\n"
                             "block b(width = 2, length = 2, height = 2);\nattach b.bottom to a.top;\n"
                             "analysis { omit b; }\n";
    Run r = mesh({script, "--view", "analysis", "-o", temporary(".msh")});
    // A limitation of the model, not a bad command line: located at the feature.
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("omitted feature 'b' and has no plates or beams"));
    CHECK_THAT(r.err, Catch::Contains(script + ":2:7: error: the analysis view"));
    std::filesystem::remove(script);
  }
  SECTION("a beam meeting a solid") {
    std::string script = temporary("_post.feat");
    std::ofstream(script) << "block base(width = 50, length = 50, height = 10);\n"
                             "rod post(radius = 2, height = 40);\nattach post.bottom to base.top;\n"
                             "position post.axis to base.left = 25;\nposition post.axis to base.front = 25;\n";
    Run r = mesh({script, "--view", "analysis", "--size", "5", "-o", temporary(".msh")});
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("beams meeting solids are not meshed yet") && Catch::Contains("hint: make 'post'"));
    std::filesystem::remove(script);
  }
  SECTION("--report") {
    CHECK(mesh({example("bed"), "--view", "analysis", "--report", "a.svg", "-o", temporary(".msh")}).code == 2);
  }
}

TEST_CASE("featc mesh usage errors exit with 2", "[mesh][cli]") {
  CHECK(mesh({example("rib")}).code == 2);                                         // no -o
  CHECK(mesh({example("rib"), "-o", "out.stl"}).code == 2);                         // unknown format
  CHECK(mesh({example("rib"), "--nodes", "10", "--size", "2", "-o", "a.msh"}).code == 2);
  CHECK(mesh({example("rib"), "--nodes", "many", "-o", "a.msh"}).code == 2);
  CHECK(mesh({"missing.feat", "-o", "a.msh"}).code == 2);
}

TEST_CASE("featc mesh of a model too fine for the nodes exits with 1 and a hint", "[mesh][cli]") {
  Run r = mesh({example("pins"), "--nodes", "1000", "--uniform", "-o", temporary(".msh")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("too fine") && Catch::Contains("hint: use --nodes"));
}

TEST_CASE("featc mesh --graded (the default) exits with 0 and writes the mesh", "[mesh][cli]") {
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

TEST_CASE("a mesh size too small for any mesh is refused with the node count it implies, in every mesher",
          "[mesh][cli]") {
  // A plate alone (the mixed mesher), the bed's analysis view and its design (the tet mesher).
  std::string plate = temporary("_tiny.feat");
  std::ofstream(plate) << "units mm; plate p(width = 100, length = 100, thickness = 1); analysis { mesh size 1e-200; }\n";
  Run r = mesh({plate, "--view", "analysis", "-o", temporary("_tiny.msh")});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("element size 1e-200 gives about 10^308 or more nodes, more than 10 million"));
  Run bed = mesh({example("bed"), "--view", "analysis", "--size", "1e-130", "-o", temporary("_tiny.msh")});
  CHECK(bed.code == 1);
  CHECK_THAT(bed.err, Catch::Contains("gives about 10^266 nodes, more than 10 million"));
  Run design = mesh({example("bed"), "--size", "1e-30", "-o", temporary("_tiny.msh")});
  CHECK(design.code == 1);
  CHECK_THAT(design.err, Catch::Contains("the mesh size 1e-30 asks for about 10^") &&
                             Catch::Contains("nodes, more than 100 million") && !Catch::Contains("9223372036854775808"));
  std::filesystem::remove(plate);
}

TEST_CASE("featc mesh says where the sizing field spent more nodes than the spacing, and --uniform does not refine",
          "[mesh][cli]") {
  std::string script = temporary("_board.feat");
  std::ofstream(script) << "units mm;\nblock base(width = 40, length = 40, height = 8);\n"
                           "block board(width = 40, length = 1.2, height = 16);\nattach board.bottom to base.top;\n"
                           "position board.front to base.front = 18;\n";
  Run graded = mesh({script, "--size", "4", "--full", "-o", temporary("_board.msh"), "--json"});
  INFO(graded.err);
  REQUIRE(graded.code == 0);
  CHECK_THAT(graded.err, Catch::Contains("warning: the sizing field asks for") && Catch::Contains("face board.") &&
                             Catch::Contains("needs a spacing of 0.84") && Catch::Contains("a wall or gap"));
  auto j = nlohmann::json::parse(graded.out);
  CHECK(j["nodes"].get<std::size_t>() > j["uniform_nodes"].get<std::size_t>());
  CHECK_THAT(j["refinements"][0]["face"].get<std::string>(), Catch::StartsWith("board."));
  CHECK(j["refinements"][0]["size"].get<double>() == Approx(0.84).epsilon(0.15));
  Run uniform = mesh({script, "--size", "4", "--full", "--uniform", "-o", temporary("_board.msh")});
  CHECK(uniform.code == 1);
  CHECK_THAT(uniform.err, Catch::Contains("the mesh does not follow face"));
  std::filesystem::remove(script);
}
