// The quadratic mesh, the .frd reader and the results VTU, on hand-made
// meshes and results.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "solve/quadratic.hpp"
#include "solve/results.hpp"
#include "tests/support/meshes.hpp"
#include "tests/support/temp_dir.hpp"

namespace featc::test {
namespace {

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

}  // namespace

TEST_CASE("the quadratic mesh adds one node in the middle of every edge", "[solve]") {
  auto m = cubeMesh(10);
  auto q = solve::quadraticMesh(m);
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

TEST_CASE("the .frd reader cuts fields by column and finds each feature's largest values", "[solve]") {
  TempDir dir("featc_frd");
  std::ofstream(dir.file("w.frd")) << wedgeFrd();
  std::string error;
  auto frd = solve::readFrd(dir.file("w.frd"), error);
  INFO(error);
  REQUIRE(frd);
  REQUIRE(frd->points.size() == 15);
  CHECK(frd->displacement[14][0] == Approx(-7));
  CHECK(frd->displacement[14][1] == Approx(-1e-3));
  REQUIRE(frd->elements.size() == 1);
  CHECK(frd->elements[0].type == 5);
  CHECK(frd->elements[0].nodes.size() == 15);
  auto results = solve::featureResults(*frd, {0}, {"sheet"});
  REQUIRE(results.size() == 1);
  CHECK(results[0].feature == "sheet");
  CHECK(results[0].maxDisplacement == Approx(std::sqrt(49 + 1e-6 + 4)));
  CHECK(results[0].maxVonMises == Approx(std::sqrt(100.0 * 100 + 3 * 50 * 50)));
  CHECK(solve::vonMises({100, 0, 0, 0, 0, 0}) == Approx(100));

  std::ofstream(dir.file("bad.frd")) << "    2C\n -1 garbage\n";
  CHECK(!solve::readFrd(dir.file("bad.frd"), error));
  CHECK(error == "'" + dir.file("bad.frd") + "' is not a CalculiX result file as expected: a node record is "
                 "malformed at line 2");
  CHECK(!solve::readFrd(dir.file("none.frd"), error));
  CHECK(error == "cannot read '" + dir.file("none.frd") + "'");
}

// Inputs fuzz_frd found (tests/fuzz/README.md), each refused with what is
// wrong: the first escaped readFrd as std::out_of_range, the second made
// writeResultsVtu throw, the third left the later nodes without a
// displacement, which featureResults would read past the end of.
TEST_CASE("an .frd that CalculiX would not write is refused with a reason", "[solve]") {
  auto errorOf = [](const std::string& name) {
    std::string error;
    auto frd = solve::readFrd(std::string(FEATC_SOURCE_DIR) + "/tests/data/frd/" + name, error);
    CHECK_FALSE(frd);
    return error;
  };
  CHECK_THAT(errorOf("short_line.frd"), Catch::EndsWith("an element record is malformed at line 2"));
  CHECK_THAT(errorOf("unknown_node.frd"), Catch::EndsWith("element 4 names node 3, which it does not list"));
  CHECK_THAT(errorOf("nodes_after_results.frd"), Catch::EndsWith("nodes follow results at line 6"));
}

TEST_CASE("the results VTU orders a quadratic wedge's nodes as VTK does", "[solve]") {
  TempDir dir("featc_frd");
  std::ofstream(dir.file("w.frd")) << wedgeFrd();
  std::string error;
  auto frd = solve::readFrd(dir.file("w.frd"), error);
  REQUIRE(frd);
  REQUIRE(!solve::writeResultsVtu(*frd, {0}, dir.file("w.vtu")));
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

}  // namespace featc::test
