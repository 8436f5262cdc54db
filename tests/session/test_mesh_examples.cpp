// The examples' design meshes against the checks every mesh must pass
// (tests/session/checks.hpp): volume, corners, model edges, positive
// volumes, worst element; determinism, graded sizing, and the errors.
#include <catch2/catch.hpp>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "mesh/writers.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"
#include "tests/session/checks.hpp"
#include "tests/session/helpers.hpp"

using namespace featc;
using namespace featc::mesh;

TEST_CASE("simple: the VTM mesh passes every check", "[mesh]") {
  auto d = test::designOf(test::simpleScript());
  auto r = test::meshOf(d, 3000);
  test::checkMesh(d, r);
  std::set<std::uint32_t> features(r.mesh->tetFeature.begin(), r.mesh->tetFeature.end());
  CHECK(features == std::set<std::uint32_t>{0, 1});
}

TEST_CASE("rib: the VTM mesh passes every check", "[mesh]") {
  auto d = test::designOf(test::example("rib"));
  test::checkMesh(d, test::meshOf(d, 3000));
}

TEST_CASE("bracket: the VTM mesh passes every check", "[mesh]") {
  auto d = test::designOf(test::example("bracket"));
  test::checkMesh(d, test::meshOf(d, 3000));
}

TEST_CASE("pins (tool1): the VTM mesh passes every check", "[mesh][slow]") {
  auto d = test::designOf(test::example("pins"));
  test::checkMesh(d, test::meshOf(d, 8000));
}

namespace {

// A 40 × 40 × 8 base with one thin part on it, for a spacing of 4: a board
// `t` thick, a rod of radius `r`, or a hole of radius `r` through the base.
std::string thinModel(const std::string& part) {
  return "units mm;\nblock base(width = 40, length = 40, height = 8);\n" + part;
}
std::string board(double t) {
  return thinModel("block board(width = 40, length = " + std::to_string(t) +
                   ", height = 16);\nattach board.bottom to base.top;\nposition board.front to base.front = 18;\n");
}
std::string rod(double r) {
  return thinModel("cylinder rod(radius = " + std::to_string(r) +
                   ", height = 16);\nattach rod.bottom to base.top;\nposition rod.axis to base.left = 20;\n"
                   "position rod.axis to base.front = 20;\n");
}
std::string hole(double r) {
  return thinModel("hole bore(radius = " + std::to_string(r) +
                   ", height = 8);\nattach bore.top to base.top aligned;\nposition bore.axis to base.left = 20;\n"
                   "position bore.axis to base.front = 20;\n");
}

mesh::MeshResult meshAtSize(const test::Design& d, double size, bool graded) {
  mesh::MeshOptions o;
  o.size = size;
  o.vtm.graded = graded;
  return mesh::meshSolid(d.domain(), o);
}

}  // namespace

TEST_CASE("the sizing field meshes boards thinner than the spacing, small holes and thin rods at their defaults",
          "[mesh]") {
  // Boards 0.3, 0.5 and 1.0 spacings thick, a hole of radius 0.2 spacings,
  // a rod of radius 0.3 spacings.
  for (const std::string& script : {board(1.2), board(2), board(4), hole(0.8), rod(1.2)}) {
    INFO(script);
    auto d = test::designOf(script);
    auto r = meshAtSize(d, 4, true);
    checkMesh(d, r);
    CHECK(r.quality.qMin >= 0.2);
    CHECK(r.stats.spacing == 4);
  }
}

TEST_CASE("the sizing field refines only where the geometry needs it, and says where and why", "[mesh]") {
  auto thin = test::designOf(board(1.2));
  auto graded = meshAtSize(thin, 4, true);
  REQUIRE(graded.mesh);
  CHECK(graded.stats.requestedNodes > graded.stats.uniformNodes);
  REQUIRE_FALSE(graded.stats.refinements.empty());
  const mesh::Refinement& finest = graded.stats.refinements.front();
  CHECK(finest.reason == mesh::Refinement::Reason::Thin);
  CHECK(finest.size == Approx(0.7 * 1.2).epsilon(0.15));  // 1.4 spacings across the board
  CHECK_THAT(graded.mesh->faceNames[finest.face].front(), Catch::StartsWith("board."));
  // A board at the uniform spacing fails.
  CHECK_FALSE(meshAtSize(thin, 4, false).mesh);

  // A model with nothing finer than the spacing: the uniform mesh itself.
  auto plain = test::designOf(test::simpleScript());
  auto a = test::meshOf(plain, 1500, 7, true);
  auto u = test::meshOf(plain, 1500, 7, false);
  REQUIRE(a.mesh);
  REQUIRE(u.mesh);
  CHECK(a.stats.refinements.empty());
  CHECK(a.mesh->fingerprint() == u.mesh->fingerprint());
  // The same seed, the same graded mesh.
  CHECK(graded.mesh->fingerprint() == meshAtSize(thin, 4, true).mesh->fingerprint());
}

TEST_CASE("the same seed gives the same mesh, another seed another", "[mesh]") {
  auto d = test::designOf(test::simpleScript());
  auto a = test::meshOf(d, 1500, 7);
  auto b = test::meshOf(d, 1500, 7);
  auto c = test::meshOf(d, 1500, 8);
  REQUIRE(a.mesh);
  REQUIRE(b.mesh);
  REQUIRE(c.mesh);
  CHECK(a.mesh->fingerprint() == b.mesh->fingerprint());
  CHECK(a.mesh->fingerprint() != c.mesh->fingerprint());
}

TEST_CASE("a beam as wide as the rod it ends in is refused before meshing", "[mesh]") {
  // The arm (4 × 4) ends at the post's axis, flush with the post (diameter
  // 4): its sides touch the post tangentially, and its top and bottom faces
  // narrow to cusps no node count can mesh.
  auto d = test::designOf("units cm;\n"
                          "block base(width = 20, length = 10, height = 2);\n"
                          "rod post(radius = 2, height = 10);\n"
                          "attach post.bottom to base.top;\n"
                          "position post.axis to base.left = 5;\nposition post.axis to base.front = 5;\n"
                          "beam arm(width = 4, length = 4, height = 10);\n"
                          "position arm.bottom to base.left = 5;\nposition arm.front to base.front = 3;\n"
                          "position arm.left to base.top = -8;\n");
  auto r = test::meshOf(d, 3000);
  CHECK_FALSE(r.mesh);
  CHECK_THAT(test::messageOf(r), Catch::Contains("cannot be meshed") && Catch::Contains("cusp") &&
                          Catch::Contains("(feature arm)") &&
                          // the arm touches the post on both of its sides; faces in name
                          // order, the first cusp found is at y = 7
                          Catch::Contains("at the corner (5, 7, 10)"));
  CHECK(r.failure->code == mesh::MeshError::CuspCorner);
  CHECK_THAT(r.failure->advice, Catch::Contains("change the geometry"));
  CHECK(r.stats.iterations.empty());  // before the optimisation
}

TEST_CASE("table: thin legs mesh at the default count, and at a uniform spacing ask for the count that passes",
          "[mesh][slow]") {
  // The legs' closed edges (2π·2 long) need h ≤ L/12; the stretcher, narrower
  // than the legs, meets them at an angle.
  auto d = test::designOf(test::example("table"));
  auto graded = test::meshOf(d, 15000);
  checkMesh(d, graded);
  CHECK(graded.quality.qMin >= 0.2);
  CHECK(graded.stats.refinements.front().reason == mesh::Refinement::Reason::Rod);
  auto coarse = test::meshOf(d, 15000, 1, false);
  CHECK_FALSE(coarse.mesh);
  CHECK_THAT(test::messageOf(coarse), Catch::Contains("too fine for 15000 nodes") && Catch::Contains("the rod-like face leg1.side is bounded by a closed edge near"));
  CHECK(coarse.stats.iterations.empty());
  REQUIRE(coarse.failure->nodes);
  std::size_t nodes = *coarse.failure->nodes;
  CHECK(nodes > 30000);
  checkMesh(d, test::meshOf(d, nodes, 1, false));
}

TEST_CASE("table: above the hinted count, tets spanning the air where the stretcher meets a leg are peeled",
          "[mesh][slow]") {
  // At 50,000 nodes rule 3 keeps tets of four boundary nodes in the concave
  // corners of the stretcher and leg1 (their centroids lie just inside the
  // leg); their exposed faces face the material and fail the check until
  // they are peeled (docs/decisions/0027).
  auto d = test::designOf(test::example("table"));
  auto r = test::meshOf(d, 50000, 1, false);
  REQUIRE(r.mesh);
  CHECK(r.stats.extraction.faultPeeled > 0);
  checkMesh(d, r);
}

TEST_CASE("bed: its 20 mm boards mesh at every node count asked", "[mesh][slow]") {
  // At one to 1.33 spacings across a board, the mesh sometimes missed a
  // board's face or edge at counts that looked random (5,000, 7,000, 8,000,
  // 11,000); the field asks for 1.4 across (docs/decisions/0037).
  auto d = test::designOf(test::example("bed"));
  for (std::size_t nodes : {5000u, 7000u, 8000u, 11000u, 13000u}) {
    INFO(nodes);
    auto r = test::meshOf(d, nodes);
    checkMesh(d, r);
    CHECK(r.quality.qMin >= 0.2);
  }
}

TEST_CASE("a mesh that does not follow the model's boundary fails naming the face as the script does, with a hint",
          "[mesh]") {
  // The bed's 20 mm boards at a uniform spacing of about 25: too few nodes
  // across a board for its faces (the sizing field refines them).
  auto d = test::designOf(test::example("bed"));
  checkMesh(d, test::meshOf(d, 6476));
  auto r = test::meshOf(d, 6476, 1, false);
  CHECK_FALSE(r.mesh);
  CHECK_THAT(test::messageOf(r), Catch::Contains("the mesh does not follow face head.front near (864.628, 0,"));
  CHECK(r.failure->code == mesh::MeshError::BoundaryNotRecovered);
  CHECK(r.failure->nodes == 12952u);
  // The hint works.
  checkMesh(d, test::meshOf(d, *r.failure->nodes, 1, false));
}

TEST_CASE("a model too fine for the node count fails with a clear error and a hint", "[mesh]") {
  auto d = test::designOf(test::example("pins"));
  auto r = test::meshOf(d, 1000, 1, false);
  CHECK_FALSE(r.mesh);
  CHECK_THAT(test::messageOf(r), Catch::Contains("too fine for 1000 nodes"));
  CHECK(r.failure->code == mesh::MeshError::TooFine);
  REQUIRE(r.failure->nodes.has_value());
  // The hint works.
  checkMesh(d, test::meshOf(d, *r.failure->nodes, 1, false));
}

TEST_CASE("the writers write MSH 4.1, VTU and Medit through a temporary file", "[mesh]") {
  auto d = test::designOf(test::simpleScript());
  auto r = test::meshOf(d, 1000);
  REQUIRE(r.mesh);
  auto dir = std::filesystem::temp_directory_path() / ("featc_mesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"m.msh", "m.vtu", "m.mesh"}) {
    std::string path = (dir / name).string();
    REQUIRE_FALSE(writeMesh(*r.mesh, path, *meshFormatFor(path)));
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    CHECK_FALSE(first.empty());
  }
  std::ifstream msh(dir / "m.msh");
  std::string text((std::istreambuf_iterator<char>(msh)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::StartsWith("$MeshFormat\n4.1 0 8\n"));
  CHECK_THAT(text, Catch::Contains("3 1 \"base\"") && Catch::Contains("3 2 \"top\"") &&
                       Catch::Contains("2 6 \"base.left\"") && Catch::Contains("\"top.top\""));  // faces in name order
  CHECK(text.find("face_") == std::string::npos);
  // The VTU holds the boundary triangles too, with their design faces, and
  // tables of what the numbers stand for; the Medit file a sidecar of names.
  std::ifstream vtu(dir / "m.vtu");
  text.assign(std::istreambuf_iterator<char>(vtu), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Contains("<DataArray type=\"Int32\" Name=\"face\" format=\"ascii\">\n-1\n") &&
                       Catch::Contains("Name=\"feature_names\" NumberOfTuples=\"2\" format=\"ascii\">\n"
                                       "98 97 115 101 0\n116 111 112 0\n") &&
                       Catch::Contains("Name=\"face_names\""));
  CHECK_THAT(text, Catch::Contains("NumberOfCells=\"" +
                                   std::to_string(r.mesh->tets.size() + r.mesh->boundaryTriangles.size()) + "\""));
  std::ifstream names(dir / "m.names");
  text.assign(std::istreambuf_iterator<char>(names), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Contains("\nTetrahedra 1 base\nTetrahedra 2 top\nTriangles 1 ") &&
                       Catch::Contains(" top.top\n"));
  REQUIRE_FALSE(writeQualitySvg(r.quality, "simple", (dir / "q.svg").string()));
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    CHECK(entry.path().string().find(".tmp-") == std::string::npos);
    ++files;
  }
  CHECK(files == 5);  // m.msh, m.vtu, m.mesh, m.names, q.svg
  CHECK(writeMesh(*r.mesh, (dir / "missing" / "m.msh").string(), MeshFormat::Msh).has_value());
  std::filesystem::remove_all(dir);
}

namespace {

// The n coordinate triples that follow the line `after` (and, in MSH, the
// block header and the n node tags), read as doubles.
std::vector<Vec3> coordinatesAfter(const std::string& path, const std::string& after, std::size_t skipLines,
                                   std::size_t n) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.find(after) == std::string::npos) {
  }
  for (std::size_t i = 0; i < skipLines; ++i) std::getline(in, line);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) {
    std::getline(in, line);
    std::istringstream fields(line);
    for (double& x : p) {
      std::string text;
      fields >> text;
      std::from_chars(text.data(), text.data() + text.size(), x);
    }
  }
  return points;
}

}  // namespace

TEST_CASE("the writers' coordinates read back to the same doubles", "[mesh]") {
  TetMesh m;
  m.points = {{0.1, 1.0 / 3.0, 60.000000000000007},
              {-1.1102230246251565e-16, 2.0 / 3.0, 1e-300},
              {123456789.125, -0.0, 5e-324},
              {100, 1.7976931348623157e308, -2.5}};
  m.tets = {{0, 1, 2, 3}};
  m.tetFeature = {0};
  m.boundaryTriangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  m.triangleFace = {0, 1, 2, 3};
  m.featureNames = {"block"};
  auto dir = std::filesystem::temp_directory_path() / ("featc_exact_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string msh = (dir / "m.msh").string(), vtu = (dir / "m.vtu").string(), medit = (dir / "m.mesh").string();
  for (const auto& path : {msh, vtu, medit}) REQUIRE_FALSE(writeMesh(m, path, *meshFormatFor(path)));
  CHECK(coordinatesAfter(msh, "$Nodes", 2 + m.points.size(), m.points.size()) == m.points);
  CHECK(coordinatesAfter(vtu, "NumberOfComponents=\"3\"", 0, m.points.size()) == m.points);
  CHECK(coordinatesAfter(medit, "Vertices", 1, m.points.size()) == m.points);
  std::ifstream in(msh);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Contains("$Elements\n5 5 1 5\n3 1 4 1\n1 1 2 3 4\n2 1 2 1\n2 1 3 2\n"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("every example meshes at 5000 and 15000 nodes in both views and passes every check", "[mesh][slow]") {
  for (const char* name : {"bed", "bracket", "pins", "rib", "table", "remesh/simple_a", "remesh/simple_b",
                           "remesh/tool1_a", "remesh/tool1_b", "remesh/tool1_c", "remesh/tool2_a", "remesh/tool2_b",
                           "remesh/tool2_c", "remesh/tool3_a", "remesh/tool3_b"}) {
    std::string text = test::example(name);
    auto d = test::designOf(text);
    auto e = session::evaluateScript(std::make_shared<const SourceFile>(SourceFile{name, text}), {});
    bool mixed = session::hasPlatesOrBeams(e);
    for (std::size_t nodes : {5000, 15000}) {
      INFO(name << " at " << nodes << " nodes");
      // The design view; an analysis view of solids only is meshed as it.
      auto r = test::meshOf(d, nodes);
      checkMesh(d, r);
      CHECK(r.quality.qMin >= 0.2);
      if (!mixed) continue;
      session::MeshRequest request;
      request.nodes = nodes;
      auto analysis = session::meshAnalysis(e, session::mixedMeshOptions(request, e.abstraction.settings));
      INFO(test::messageOf(analysis));
      REQUIRE(analysis.mesh);
      CHECK(analysis.stats.triangleQMin >= 0.5);
    }
  }
}
