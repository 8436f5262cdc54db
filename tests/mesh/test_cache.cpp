// The mesh cache: what is written is read back unchanged, and a cache that
// is missing, of another version or damaged is refused with a reason.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "mesh/cache.hpp"
#include "tests/support/temp_dir.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

// Two tets sharing a face, with every per-node and per-element attribute set.
TetMesh twoTetMesh() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.nodeKind = {NodeKind::Corner, NodeKind::Edge, NodeKind::Face, NodeKind::Interior, NodeKind::Face};
  m.nodeFixed = {true, false, false, false, true};
  m.nodeEntity = {UINT32_MAX, 3, 1, UINT32_MAX, 2};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.tetFeature = {0, 1};
  m.boundaryTriangles = {{0, 2, 1}};
  m.triangleFace = {4};
  m.featureNames = {"a", "b"};
  m.faceCount = 6;
  m.spacing = 0.75;
  return m;
}

MeshCache twoTets() {
  return {"part.feat", "units mm;\nblock a(10, 10, 10);\n", "design nodes=8 seed=1", twoTetMesh()};
}

// The two tets as an analysis view's solid, a plate's triangle on their
// face and a beam's segment, with the remesh's edge nodes and stats.
MeshCache mixed() {
  MixedMeshResult r;
  TetMesh solids = twoTetMesh();
  MixedMesh m;
  m.points = solids.points;
  m.points.push_back({2, 2, 2});
  m.tets = solids.tets;
  m.tetFeature = solids.tetFeature;
  m.triangles = {{0, 2, 5}};
  m.triangleFeature = {2};
  m.segments = {{4, 5}};
  m.segmentFeature = {3};
  m.featureNames = {"a", "b", "top", "leg"};
  r.mesh = m;
  r.stats.spacing = 0.5;
  r.stats.triangleQMin = 0.7;
  r.stats.junctionEdges = 1;
  r.edgeNodes = {{0, 2}, {4, 5, 4}};
  r.solids = solids;
  return {"bed.feat", "units mm;\n", "view=analysis", r};
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// `cache` written to `path` and read back.
MeshCache roundTrip(const MeshCache& cache, const std::string& path) {
  REQUIRE_FALSE(writeMeshCache(cache, path));
  auto read = readMeshCache(path);
  REQUIRE(std::holds_alternative<MeshCache>(read));
  return std::get<MeshCache>(std::move(read));
}

std::string errorOf(const std::variant<MeshCache, std::string>& read) {
  REQUIRE(std::holds_alternative<std::string>(read));
  return std::get<std::string>(read);
}

}  // namespace

TEST_CASE("a mesh cache reads back what was written", "[cache]") {
  test::TempDir dir("featc_cache");
  std::string path = dir.file("out.msh.featc-cache");
  MeshCache written = twoTets();
  MeshCache c = roundTrip(written, path);
  CHECK(c.sourcePath == written.sourcePath);
  CHECK(c.sourceText == written.sourceText);
  CHECK(c.settings == written.settings);
  REQUIRE(std::holds_alternative<TetMesh>(c.mesh));
  const TetMesh &m = std::get<TetMesh>(c.mesh), &w = std::get<TetMesh>(written.mesh);
  CHECK(m.fingerprint() == w.fingerprint());
  CHECK(m.nodeKind == w.nodeKind);
  CHECK(m.nodeFixed == w.nodeFixed);
  CHECK(m.nodeEntity == w.nodeEntity);
  CHECK(m.tetFeature == w.tetFeature);
  CHECK(m.boundaryTriangles == w.boundaryTriangles);
  CHECK(m.triangleFace == w.triangleFace);
  CHECK(m.featureNames == w.featureNames);
  CHECK(m.faceCount == 6);
  CHECK(m.spacing == 0.75);
  CHECK_FALSE(std::filesystem::exists(path + ".tmp-" + std::to_string(::getpid())));
}

TEST_CASE("a mixed mesh cache reads back the mesh and what its remesh needs", "[cache][mixed]") {
  test::TempDir dir("featc_cache");
  std::string path = dir.file("bed.vtu.featc-cache");
  MeshCache written = mixed();
  MeshCache c = roundTrip(written, path);
  REQUIRE(std::holds_alternative<MixedMeshResult>(c.mesh));
  const MixedMeshResult &r = std::get<MixedMeshResult>(c.mesh), &w = std::get<MixedMeshResult>(written.mesh);
  REQUIRE(r.mesh);
  CHECK(r.mesh->points == w.mesh->points);
  CHECK(r.mesh->tets == w.mesh->tets);
  CHECK(r.mesh->tetFeature == w.mesh->tetFeature);
  CHECK(r.mesh->triangles == w.mesh->triangles);
  CHECK(r.mesh->triangleFeature == w.mesh->triangleFeature);
  CHECK(r.mesh->segments == w.mesh->segments);
  CHECK(r.mesh->segmentFeature == w.mesh->segmentFeature);
  CHECK(r.mesh->featureNames == w.mesh->featureNames);
  CHECK(r.stats.spacing == 0.5);
  CHECK(r.stats.triangleQMin == 0.7);
  CHECK(r.stats.junctionEdges == 1);
  CHECK(r.edgeNodes == w.edgeNodes);
  REQUIRE(r.solids);
  CHECK(r.solids->fingerprint() == w.solids->fingerprint());
  CHECK(r.solids->nodeKind == w.solids->nodeKind);
  CHECK_FALSE(r.failure);

  MixedMeshResult withoutSolids = w;
  withoutSolids.solids.reset();
  CHECK_FALSE(std::get<MixedMeshResult>(roundTrip({"bed.feat", "", "", withoutSolids}, path).mesh).solids);
}

TEST_CASE("the cache path sits beside the output", "[cache]") {
  CHECK(meshCachePath("build/bed.msh") == "build/bed.msh.featc-cache");
}

TEST_CASE("a missing, foreign or damaged mesh cache is refused with a reason", "[cache]") {
  test::TempDir dir("featc_cache");
  std::string path = dir.file("c.featc-cache");
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("there is no mesh cache"));

  writeBytes(path, "featc-mesh-cache 0\nold layout");
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("not a featc mesh cache of this version"));

  REQUIRE_FALSE(writeMeshCache(twoTets(), path));
  std::string good = readBytes(path);

  writeBytes(path, good.substr(0, good.size() - 3));
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("ends early"));

  writeBytes(path, good + "x");
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("bytes past its end"));

  MeshCache badIndex = twoTets();
  std::get<TetMesh>(badIndex.mesh).tets[1][3] = 99;
  REQUIRE_FALSE(writeMeshCache(badIndex, path));
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("names a node that does not exist"));

  MeshCache badLength = twoTets();
  std::get<TetMesh>(badLength.mesh).tetFeature.pop_back();
  REQUIRE_FALSE(writeMeshCache(badLength, path));
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("disagree in length"));

  // A remesh keeps the previous mesh's spacing: it must be one.
  MeshCache noSpacing = twoTets();
  std::get<TetMesh>(noSpacing.mesh).spacing = 0;
  REQUIRE_FALSE(writeMeshCache(noSpacing, path));
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("node spacing is not a positive number"));

  // A count that claims more elements than the file holds.
  std::string huge = good;
  std::size_t countAt = sizeof("featc-mesh-cache 3\n") - 1;
  huge.replace(countAt, 8, std::string(8, '\x7f'));
  writeBytes(path, huge);
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("exceeds the file"));

  // What the cache holds: a byte after the settings.
  std::string unknown = good;
  MeshCache header = twoTets();
  std::size_t kindAt = countAt + 3 * 8 + header.sourcePath.size() + header.sourceText.size() + header.settings.size();
  unknown[kindAt] = '\x07';
  writeBytes(path, unknown);
  CHECK_THAT(errorOf(readMeshCache(path)), Catch::Contains("unknown kind of mesh"));
}

TEST_CASE("a damaged mixed mesh cache is refused with a reason", "[cache][mixed]") {
  test::TempDir dir("featc_cache");
  std::string path = dir.file("c.featc-cache");
  auto refused = [&](MeshCache cache) {
    REQUIRE_FALSE(writeMeshCache(cache, path));
    return errorOf(readMeshCache(path));
  };
  auto result = [](MeshCache& cache) -> MixedMeshResult& { return std::get<MixedMeshResult>(cache.mesh); };

  MeshCache segment = mixed();
  result(segment).mesh->segments[0][1] = 6;
  CHECK_THAT(refused(segment), Catch::Contains("names a node that does not exist"));

  MeshCache tag = mixed();
  result(tag).mesh->triangleFeature.clear();
  CHECK_THAT(refused(tag), Catch::Contains("disagree in length"));

  MeshCache edge = mixed();
  result(edge).edgeNodes[1].push_back(6);
  CHECK_THAT(refused(edge), Catch::Contains("an edge names a node that does not exist"));

  MeshCache size = mixed();
  result(size).stats.spacing = 0;
  CHECK_THAT(refused(size), Catch::Contains("element size is not a positive number"));

  MeshCache solids = mixed();
  result(solids).solids->points.resize(7, {0, 0, 0});
  result(solids).solids->nodeKind.resize(7, NodeKind::Interior);
  result(solids).solids->nodeFixed.resize(7, false);
  result(solids).solids->nodeEntity.resize(7, 0);
  CHECK_THAT(refused(solids), Catch::Contains("its solids have more nodes than the mesh"));
}
