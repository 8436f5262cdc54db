// The script's names in every mesh: each boundary triangle of a design-view
// mesh lies in the named groups of the faces it meshes, consistently with
// the material it bounds, and the MSH file's physical groups, read back by
// Gmsh's own reader, hold exactly those elements.
#include <catch2/catch.hpp>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "mesh/writers.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"
#include "tests/session/helpers.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace featc;

namespace {

// The feature a name `feature.entity#k` belongs to.
std::string featureOf(const std::string& name) { return name.substr(0, name.find('.')); }

// Per boundary triangle the feature of the tet it bounds.
std::vector<std::uint32_t> boundedFeatures(const mesh::TetMesh& m) {
  std::map<std::set<std::uint32_t>, std::uint32_t> featureOfFace;
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    for (int skip = 0; skip < 4; ++skip) {
      std::set<std::uint32_t> face;
      for (int k = 0; k < 4; ++k)
        if (k != skip) face.insert(m.tets[i][k]);
      featureOfFace[face] = m.tetFeature[i];
    }
  std::vector<std::uint32_t> features;
  for (const auto& t : m.boundaryTriangles) features.push_back(featureOfFace.at({t[0], t[1], t[2]}));
  return features;
}

// Whether a triangle touches a model edge, where a tet's feature (that of
// its centroid) may be its neighbour's across the junction.
bool atModelEdge(const mesh::TetMesh& m, const mesh::Triangle& t) {
  for (std::uint32_t v : t)
    if (m.nodeKind[v] == mesh::NodeKind::Edge || m.nodeKind[v] == mesh::NodeKind::Corner) return true;
  return false;
}

// Every boundary triangle is named, and among its names is one of the
// feature whose material it bounds, unless a subtractive feature (a hole's
// side) or a coincident face names it, or it lies at a junction of features. Returns the element count per
// physical group the MSH file must have.
std::map<std::string, std::size_t> checkNamedBoundary(const test::Design& d, const mesh::TetMesh& m) {
  std::set<std::string> subtractive;
  for (const auto& f : d.built.model.features)
    if (f.nature() == kernel::Nature::Subtractive) subtractive.insert(f.name);
  std::map<std::string, std::size_t> expected;
  for (std::uint32_t f : m.tetFeature) ++expected[m.featureNames.at(f)];
  std::vector<std::uint32_t> bounded = boundedFeatures(m);
  std::size_t unnamed = 0, foreign = 0;
  for (std::size_t i = 0; i < m.boundaryTriangles.size(); ++i) {
    const auto& names = m.faceNames.at(m.triangleFace[i]);
    if (names.empty()) ++unnamed;
    bool own = false;
    for (const auto& name : names) {
      ++expected[name];
      own = own || featureOf(name) == m.featureNames[bounded[i]] || subtractive.count(featureOf(name));
    }
    if (!names.empty() && !own && !atModelEdge(m, m.boundaryTriangles[i])) ++foreign;
  }
  CHECK(unnamed == 0);
  CHECK(foreign == 0);
  return expected;
}

// Each physical group's element count in `path`, by Gmsh's reader.
std::map<std::string, std::size_t> groupsRead(const std::string& path) {
  auto read = test::runCommand("/usr/bin/python3 '" FEATC_SOURCE_DIR "/tests/support/msh_groups.py' '" + path + "'");
  REQUIRE(read.code == 0);
  std::map<std::string, std::size_t> groups;
  auto json = nlohmann::json::parse(read.text);
  for (const auto& group : json.items()) groups[group.key()] = group.value()[1].get<std::size_t>();
  return groups;
}

}  // namespace

TEST_CASE("every example's design mesh has its boundary in the script's named groups as Gmsh reads them",
          "[mesh][names][slow]") {
  // The node counts at which the design views mesh (bed and table need more
  // than their scripts' sizes give).
  const std::map<std::string, std::size_t> nodes = {{"bed", 13000}, {"table", 46000}};
  const test::TempDir dir("featc_names");
  for (const char* name : {"bed", "bracket", "pins", "rib", "table", "remesh/simple_a", "remesh/simple_b",
                           "remesh/tool1_a", "remesh/tool1_b", "remesh/tool1_c", "remesh/tool2_a", "remesh/tool2_b",
                           "remesh/tool2_c", "remesh/tool3_a", "remesh/tool3_b"}) {
    INFO(name);
    auto d = test::designOf(test::example(name));
    auto entry = nodes.find(name);
    auto r = test::meshOf(d, entry == nodes.end() ? 15000 : entry->second);
    REQUIRE(r.mesh);
    auto expected = checkNamedBoundary(d, *r.mesh);
    std::string path = dir.file("m.msh");
    REQUIRE_FALSE(mesh::writeMesh(*r.mesh, path, mesh::MeshFormat::Msh));
    CHECK(groupsRead(path) == expected);
  }
}

TEST_CASE("the solids of an analysis view with plates keep the script's face names in the mesh and its MSH file",
          "[mesh][names]") {
  // examples/rib.feat: the body stays 3D, the rib becomes a plate whose
  // junction edge splits body.top in two.
  auto e = session::evaluateScript(test::source(test::example("rib")), {.overrides = {}, .buildGeometry = true});
  mesh::MixedMeshOptions options;
  options.nodes = 3000;
  auto r = session::meshAnalysis(e, options);
  REQUIRE(r.mesh);
  const mesh::MixedMesh& m = *r.mesh;
  REQUIRE_FALSE(m.boundaryTriangles.empty());
  std::map<std::string, std::size_t> expected;
  for (std::uint32_t f : m.tetFeature) ++expected[m.featureNames.at(f)];
  for (std::uint32_t f : m.triangleFeature) ++expected[m.featureNames.at(f)];
  std::size_t unnamed = 0;
  for (std::uint32_t face : m.boundaryFace) {
    unnamed += m.faceNames.at(face).empty();
    for (const auto& name : m.faceNames[face]) {
      CHECK(featureOf(name) == "body");
      ++expected[name];
    }
  }
  for (std::uint32_t edge : m.edgeSegmentEdge)
    for (const auto& name : m.edgeNames.at(edge)) ++expected[name];
  CHECK(unnamed == 0);
  CHECK(expected.count("body.top#1"));
  CHECK(expected.count("body.top#2"));
  CHECK(expected.count("body.bottom"));
  const test::TempDir dir("featc_names");
  std::string path = dir.file("rib.msh");
  REQUIRE_FALSE(mesh::writeMesh(m, path, mesh::MeshFormat::Msh));
  CHECK(groupsRead(path) == expected);
}


namespace {

// The plate triangles' edges that bound a plate (used by one of its
// triangles, or by triangles of several plates or faces: a junction), as
// sorted node pairs.
std::set<std::pair<std::uint32_t, std::uint32_t>> plateBoundaryEdges(const mesh::MixedMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> users;
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = m.triangles[i][k], b = m.triangles[i][(k + 1) % 3];
      users[{std::min(a, b), std::max(a, b)}].push_back(m.triangleFeature[i]);
    }
  std::set<std::pair<std::uint32_t, std::uint32_t>> boundary;
  for (const auto& [edge, features] : users)
    if (features.size() == 1 || features[0] != features[1] || features.size() > 2) boundary.insert(edge);
  return boundary;
}

}  // namespace

TEST_CASE("every plate-boundary edge and beam end of an analysis-view mesh is in a named group",
          "[mesh][names]") {
  // The examples with plates and beams, and a plate with a hole through it,
  // whose wall becomes the plate's inner edge.
  const std::string holed =
      "plate p(width = 100, length = 60, thickness = 2);\nhole bore(radius = 8, height = 2);\n"
      "position bore.bottom to p.bottom = 0; position bore.axis to p.left = 30; position bore.axis to p.front = 20;\n";
  for (const std::string& text : {test::example("bed"), test::example("table"), test::example("rib"), holed}) {
    auto e = session::evaluateScript(test::source(text), {.overrides = {}, .buildGeometry = true});
    mesh::MixedMeshOptions options;
    options.nodes = 3000;
    auto r = session::meshAnalysis(e, options);
    REQUIRE(r.mesh);
    const mesh::MixedMesh& m = *r.mesh;
    std::set<std::pair<std::uint32_t, std::uint32_t>> named;
    std::set<std::string> names;
    for (std::size_t i = 0; i < m.edgeSegments.size(); ++i) {
      auto [a, b] = m.edgeSegments[i];
      if (!m.edgeNames.at(m.edgeSegmentEdge[i]).empty()) named.insert({std::min(a, b), std::max(a, b)});
      for (const auto& n : m.edgeNames[m.edgeSegmentEdge[i]]) names.insert(n);
    }
    std::size_t unnamed = 0;
    for (const auto& edge : plateBoundaryEdges(m)) unnamed += !named.count(edge);
    CHECK(unnamed == 0);
    // Every beam's segments are its feature's group; each end point a node.
    std::set<std::uint32_t> beams(m.segmentFeature.begin(), m.segmentFeature.end());
    std::size_t ends = 0;
    for (std::uint32_t v : m.vertexNodeVertex) ends += m.vertexNames.at(v).size();
    CHECK(ends >= 2 * beams.size());
    if (text == holed) CHECK(names == std::set<std::string>{"bore.side", "p.back", "p.front", "p.left", "p.right"});
  }
}

namespace {

// Per face name, the area of the boundary triangles in its group.
std::map<std::string, double> groupAreas(const mesh::TetMesh& m) {
  std::map<std::string, double> area;
  for (std::size_t i = 0; i < m.boundaryTriangles.size(); ++i) {
    const auto& t = m.boundaryTriangles[i];
    double a = 0.5 * norm(cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]));
    for (const auto& name : m.faceNames.at(m.triangleFace[i])) area[name] += a;
  }
  return area;
}

}  // namespace

TEST_CASE("a remeshed design keeps every named group on its face, as a mesh from scratch has it",
          "[mesh][names][remesh]") {
  // tool1's pins moved (a to b) and a pin enlarged (b to c): the remesh
  // copies boundary nodes onto the new faces by geometry; each face's group
  // covers the area it covers in a mesh from scratch at the same spacing
  // (both inscribed in curved faces alike), a triangle's worth at most.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"remesh/tool1_a", "remesh/tool1_b"}, {"remesh/tool1_b", "remesh/tool1_c"}}) {
    INFO(from << " -> " << to);
    auto before = test::designOf(test::example(from)), after = test::designOf(test::example(to));
    auto previous = test::meshOf(before, 15000);
    REQUIRE(previous.mesh);
    mesh::MeshOptions options;
    options.size = previous.mesh->spacing;
    auto remeshed = mesh::remeshSolid(*previous.mesh, after.domain(), test::changeOf(before, after), options);
    auto scratch = mesh::meshSolid(after.domain(), options);
    REQUIRE(remeshed.mesh);
    REQUIRE(scratch.mesh);
    CHECK(remeshed.remesh.reused > 0);
    auto areas = groupAreas(*remeshed.mesh), expected = groupAreas(*scratch.mesh);
    double h = previous.mesh->spacing;
    REQUIRE(areas.size() == expected.size());
    for (const auto& [name, area] : expected) {
      INFO(name);
      CHECK(std::abs(areas[name] - area) < 0.5 * h * h);
    }
  }
}
