// The mixed mesher (mesh/mixed_mesher.hpp) over analysis views: plates
// conforming at their junctions, cut-outs, beams sharing nodes with plates,
// and its errors.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "session/meshing.hpp"
#include "session/evaluation.hpp"
#include "base/analysis_geometry.hpp"
#include "mesh/mixed_mesher.hpp"
#include "mesh/quality.hpp"
#include "mesh/writers.hpp"
#include "tests/session/helpers.hpp"

using namespace featc;
using Geometry = AnalysisGeometry;

namespace {

session::Evaluation evaluationOf(const std::string& text) {
  auto e = session::evaluateScript(test::source(text), {.overrides = {}, .buildGeometry = false});
  std::string messages;
  // A local: diagnosticsOf returns by value, and a range-for over the
  // temporary's all() would read a destroyed vector.
  auto diagnostics = session::diagnosticsOf(e, session::View::Analysis);
  for (const auto& d : diagnostics.all()) messages += d.message + "\n";
  INFO(messages);
  REQUIRE_FALSE(diagnostics.hasErrors());
  REQUIRE(e.analysed);
  return e;
}

Geometry geometryOf(session::Evaluation& e) {
  const kernel::Solid* shape = session::viewShape(e, session::View::Analysis);
  REQUIRE(shape);
  auto g = kernel::describeAnalysisBrep(*shape, e.model, e.placement, session::analysisPieces(e));
  INFO(test::messageOf(g));
  REQUIRE(g.geometry);
  return *g.geometry;
}

mesh::MixedMeshResult meshed(const Geometry& g, mesh::MixedMeshOptions options) {
  auto r = mesh::meshAnalysisView(g, options);
  INFO(test::messageOf(r));
  REQUIRE(r.mesh);
  return r;
}

mesh::MixedMeshOptions sized(double h, std::uint32_t seed = 1) {
  mesh::MixedMeshOptions o;
  o.size = h;
  o.seed = seed;
  return o;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 d = b - a;
  double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return distance(p, a + t * d);
}

double triangleArea(const mesh::MixedMesh& m, const mesh::Triangle& t) {
  return norm(cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]])) / 2;
}

// The nodes of `feature`'s triangles within 1e-9 of the straight edge.
std::set<std::uint32_t> nodesOnEdge(const mesh::MixedMesh& m, std::uint32_t feature, const Geometry::Edge& edge) {
  std::set<std::uint32_t> nodes;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    if (m.triangleFeature[i] != feature) continue;
    for (std::uint32_t n : m.triangles[i])
      if (distanceToSegment(m.points[n], edge.curve.start, edge.curve.end) < 1e-9) nodes.insert(n);
  }
  return nodes;
}

// The smallest distance between two distinct nodes (a bucket grid of `cell`).
double closestPair(const std::vector<Vec3>& points, double cell) {
  std::map<std::array<long long, 3>, std::vector<std::size_t>> grid;
  auto cellOf = [&](const Vec3& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p[0] / cell)),
                                    static_cast<long long>(std::floor(p[1] / cell)),
                                    static_cast<long long>(std::floor(p[2] / cell))};
  };
  for (std::size_t i = 0; i < points.size(); ++i) grid[cellOf(points[i])].push_back(i);
  double closest = INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto c = cellOf(points[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto found = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (found == grid.end()) continue;
          for (std::size_t j : found->second)
            if (j != i) closest = std::min(closest, distance(points[i], points[j]));
        }
  }
  return closest;
}

// The area of a plate's analysis rectangle (its local box without the flat axis).
double plateArea(const session::Evaluation& e, std::uint32_t feature) {
  const auto& local = e.analysis.features[feature].local;
  double area = 1;
  for (int axis = 0; axis < 3; ++axis)
    if (local.max[axis] > local.min[axis]) area *= local.max[axis] - local.min[axis];
  return area;
}

std::map<std::uint32_t, double> areaByFeature(const mesh::MixedMesh& m) {
  std::map<std::uint32_t, double> area;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) area[m.triangleFeature[i]] += triangleArea(m, m.triangles[i]);
  return area;
}

// Every triangle of a plate turns the same way: along the normal of its faces.
void requireOrientedAlongFaces(const Geometry& g, const mesh::MixedMesh& m) {
  std::map<std::uint32_t, Vec3> normal;
  for (const auto& face : g.faces) normal[face.feature] = face.normal;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& t = m.triangles[i];
    Vec3 n = cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    REQUIRE(dot(n, normal.at(m.triangleFeature[i])) > 0);
  }
}

std::string plateWithHole() {
  return "units mm;\n"
         "plate p(width = 200, length = 100, thickness = 4);\n"
         "hole h(radius = 20, height = 10);\n"
         "position h.axis to p.left = 60;\n"
         "position h.axis to p.front = 50;\n"
         "position h.bottom to p.bottom = -3;\n"
         "analysis { plate p; mesh size 10; }\n";
}

// A rib plate standing in the middle of a base plate: the rib's bottom edge
// lies inside the base's face (an internal edge), from x = 30 to 70 at y = 30.
std::string ribOnPlate() {
  return "units mm;\n"
         "plate base(width = 100, length = 60, thickness = 4);\n"
         "block rib(width = 40, length = 4, height = 30);\n"
         "attach rib.bottom to base.top;\n"
         "position rib.left to base.left = 30;\n"
         "position rib.front to base.front = 28;\n"
         "analysis { plate base; plate rib; mesh size 5; }\n";
}

// The solver's verification cases: a cantilever plate, a cantilever beam.
std::string cantileverPlate() {
  return "units mm;\n"
         "plate p(width = 200, length = 20, thickness = 2);\n"
         "analysis { plate p; mesh size 5; }\n";
}

std::string cantileverBeam() {
  return "units mm;\n"
         "beam b(width = 10, length = 10, height = 500);\n"
         "analysis { beam b; mesh size 20; }\n";
}

// A 10×10 square face of feature 'p' in the plane z = 0 with its last corner
// raised by `lift`, and with `diagonals` its two diagonals as internal edges,
// which cross at the centre without a vertex.
Geometry squareFace(double lift, bool diagonals) {
  Geometry g;
  g.featureNames = {"p"};
  g.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, lift}};
  auto line = [&](std::uint32_t a, std::uint32_t b) {
    Geometry::Edge edge;
    edge.first = a, edge.last = b;
    edge.curve.start = g.vertices[a], edge.curve.end = g.vertices[b];
    edge.curve.length = distance(edge.curve.start, edge.curve.end);
    edge.faces = {0};
    return edge;
  };
  g.edges = {line(0, 1), line(1, 2), line(2, 3), line(3, 0)};
  Geometry::Face face;
  face.feature = 0;
  face.outer = {0, 1, 2, 3};
  face.area = 100;
  if (diagonals) {
    g.edges.push_back(line(0, 2));
    g.edges.push_back(line(1, 3));
    face.internalEdges = {4, 5};
  }
  g.faces = {face};
  return g;
}

// Every junction line (an edge of faces of two or more plates) carries the
// nodes of its discretisation at h, and each of its plates has exactly those
// nodes on it; returns the number of junction lines.
std::size_t requireConformingJunctions(const Geometry& g, const mesh::MixedMeshResult& r, double h) {
  std::size_t junctions = 0;
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const auto& edge = g.edges[i];
    std::set<std::uint32_t> features;
    for (std::uint32_t f : edge.faces) features.insert(g.faces[f].feature);
    if (features.size() < 2) continue;
    ++junctions;
    REQUIRE(edge.curve.kind == AnalysisCurve::Kind::Line);
    std::set<std::uint32_t> discretised(r.edgeNodes[i].begin(), r.edgeNodes[i].end());
    CHECK(discretised.size() == std::max<std::size_t>(2, std::llround(edge.curve.length / h) + 1));
    for (std::uint32_t feature : features) {
      INFO("edge " << i << " of length " << edge.curve.length << ", plate " << g.featureNames[feature]);
      CHECK(nodesOnEdge(*r.mesh, feature, edge) == discretised);
    }
  }
  return junctions;
}

// Each plate's mesh has its analysis rectangle's area.
void requirePlateAreas(const session::Evaluation& e, const Geometry& g, const mesh::MixedMesh& m) {
  auto area = areaByFeature(m);
  std::set<std::uint32_t> plates;
  for (const auto& face : g.faces) plates.insert(face.feature);
  for (std::uint32_t feature : plates) {
    INFO(g.featureNames[feature]);
    CHECK(area[feature] == Approx(plateArea(e, feature)).epsilon(0.005));
  }
}

}  // namespace

TEST_CASE("the bed's analysis view: five plates sharing their junction nodes", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("bed"));
  Geometry g = geometryOf(e);
  std::set<std::uint32_t> plates;
  for (const auto& face : g.faces) plates.insert(face.feature);
  REQUIRE(plates.size() == 5);
  REQUIRE(g.solids.empty());

  auto r = meshed(g, session::mixedMeshOptions({}, e.abstraction.settings));
  const mesh::MixedMesh& m = *r.mesh;
  CHECK(r.stats.spacing == 25);
  REQUIRE(m.triangles.size() == m.triangleFeature.size());
  CHECK(m.segments.empty());
  CHECK(m.tets.empty());

  // Rails on head and foot (2 each), base on head, foot and rails: the rails
  // are split at the base, so their ends are two edges each.
  CHECK(requireConformingJunctions(g, r, 25) >= 8);
  CHECK(closestPair(m.points, 1.0) > 1e-9);
  requirePlateAreas(e, g, m);
  CHECK(r.stats.area == Approx(r.stats.modelArea).epsilon(1e-9));
  CHECK(r.stats.triangleQMin > 0.3);
  CHECK(r.stats.triangleQMean > 0.9);
  requireOrientedAlongFaces(g, m);
}

TEST_CASE("a hole through a plate is a cut-out of its mesh", "[mesh][mixed]") {
  auto e = evaluationOf(plateWithHole());
  Geometry g = geometryOf(e);
  REQUIRE(g.faces.size() == 1);
  REQUIRE(g.faces[0].inner.size() == 1);
  auto r = meshed(g, sized(10));
  const mesh::MixedMesh& m = *r.mesh;
  double expected = 200 * 100 - std::numbers::pi * 20 * 20;
  CHECK(g.faces[0].area == Approx(expected).epsilon(1e-9));
  CHECK(r.stats.area == Approx(expected).epsilon(0.005));
  // No triangle inside the hole: every centroid at least the hole's radius
  // minus the chord's sagitta from its axis at (60, 50).
  for (const auto& t : m.triangles) {
    Vec3 c = (1.0 / 3) * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]);
    REQUIRE(std::hypot(c[0] - 60, c[1] - 50) > 20 * std::cos(std::numbers::pi / 12) - 1e-9);
  }
  // The hole's rim: its nodes lie on the circle.
  for (const auto& nodes : r.edgeNodes)
    for (std::uint32_t n : nodes) {
      double radius = std::hypot(m.points[n][0] - 60, m.points[n][1] - 50);
      CHECK((std::abs(radius - 20) < 1e-9 || radius > 20.5));
    }
  CHECK(r.stats.triangleQMin > 0.3);
  requireOrientedAlongFaces(g, m);
}

TEST_CASE("a plate's edge ending inside another plate is a line of the other's mesh", "[mesh][mixed]") {
  auto e = evaluationOf(ribOnPlate());
  Geometry g = geometryOf(e);
  auto r = meshed(g, sized(5));
  const mesh::MixedMesh& m = *r.mesh;
  std::uint32_t base = 0, rib = 1;
  std::size_t internal = 0;
  for (const auto& face : g.faces)
    if (face.feature == base) internal += face.internalEdges.size();
  REQUIRE(internal == 1);
  // The base's mesh edges, each with the number of its triangles.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> baseEdges;
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangleFeature[i] == base)
      for (int k = 0; k < 3; ++k) ++baseEdges[std::minmax(m.triangles[i][k], m.triangles[i][(k + 1) % 3])];
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const auto& edge = g.edges[i];
    std::set<std::uint32_t> features;
    for (std::uint32_t f : edge.faces) features.insert(g.faces[f].feature);
    if (features != std::set<std::uint32_t>{base, rib}) continue;
    const auto& nodes = r.edgeNodes[i];
    CHECK(nodes.size() == 9);  // 40 / 5 segments
    std::set<std::uint32_t> discretised(nodes.begin(), nodes.end());
    CHECK(nodesOnEdge(m, base, edge) == discretised);
    CHECK(nodesOnEdge(m, rib, edge) == discretised);
    // Inside the base, each piece of the edge is an edge of two triangles.
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) CHECK(baseEdges[std::minmax(nodes[k], nodes[k + 1])] == 2);
  }
  auto area = areaByFeature(m);
  CHECK(area[base] == Approx(100.0 * 60).epsilon(1e-9));
  CHECK(area[rib] == Approx(40.0 * 32).epsilon(1e-9));
  CHECK(r.stats.triangleQMin > 0.3);
  requireOrientedAlongFaces(g, m);
}

TEST_CASE("a cantilever plate meshes to well-shaped triangles of its area", "[mesh][mixed]") {
  auto e = evaluationOf(cantileverPlate());
  Geometry g = geometryOf(e);
  auto r = meshed(g, session::mixedMeshOptions({}, e.abstraction.settings));
  CHECK(r.stats.area == Approx(200.0 * 20).epsilon(1e-9));
  CHECK(r.stats.triangleQMin > 0.5);
  // The fixed edge x = 0 carries 20 / 5 + 1 nodes.
  std::size_t onFixedEdge = 0;
  for (const auto& p : r.mesh->points)
    if (std::abs(p[0]) < 1e-12) ++onFixedEdge;
  CHECK(onFixedEdge == 5);
}

TEST_CASE("a beam meshes to segments of its length", "[mesh][mixed]") {
  auto e = evaluationOf(cantileverBeam());
  Geometry g = geometryOf(e);
  REQUIRE(g.faces.empty());
  REQUIRE(g.edges.size() == 1);
  auto r = meshed(g, session::mixedMeshOptions({}, e.abstraction.settings));
  const mesh::MixedMesh& m = *r.mesh;
  CHECK(m.segments.size() == 25);
  CHECK(m.triangles.empty());
  double length = 0;
  for (const auto& s : m.segments) length += distance(m.points[s[0]], m.points[s[1]]);
  CHECK(length == Approx(500).epsilon(1e-12));
  for (std::uint32_t f : m.segmentFeature) CHECK(m.featureNames[f] == "b");
}

TEST_CASE("the table's legs and stretcher share their end nodes with the top plate", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("table"));
  Geometry g = geometryOf(e);
  auto r = meshed(g, sized(5));
  const mesh::MixedMesh& m = *r.mesh;
  auto feature = [&](const std::string& name) {
    return static_cast<std::uint32_t>(std::find(m.featureNames.begin(), m.featureNames.end(), name) -
                                      m.featureNames.begin());
  };
  std::set<std::uint32_t> topNodes;
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    if (m.triangleFeature[i] == feature("top")) topNodes.insert(m.triangles[i].begin(), m.triangles[i].end());
  std::map<std::uint32_t, std::set<std::uint32_t>> beamNodes;
  std::map<std::uint32_t, double> beamLength;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    beamNodes[m.segmentFeature[i]].insert(m.segments[i].begin(), m.segments[i].end());
    beamLength[m.segmentFeature[i]] += distance(m.points[m.segments[i][0]], m.points[m.segments[i][1]]);
  }
  for (std::string leg : {"leg1", "leg2", "leg3", "leg4"}) {
    INFO(leg);
    std::vector<std::uint32_t> shared;
    std::set_intersection(beamNodes[feature(leg)].begin(), beamNodes[feature(leg)].end(), topNodes.begin(),
                          topNodes.end(), std::back_inserter(shared));
    CHECK(shared.size() == 1);
    // From the floor to the top's mid-surface (75 + 3/2).
    CHECK(beamLength[feature(leg)] == Approx(76.5).epsilon(1e-12));
    // The stretcher's ends lie on the legs' mid-lines.
    std::vector<std::uint32_t> withStretcher;
    std::set_intersection(beamNodes[feature(leg)].begin(), beamNodes[feature(leg)].end(),
                          beamNodes[feature("stretcher")].begin(), beamNodes[feature("stretcher")].end(),
                          std::back_inserter(withStretcher));
    CHECK(withStretcher.size() == (leg == "leg1" || leg == "leg2" ? 1u : 0u));
  }
  CHECK(closestPair(m.points, 0.1) > 1e-9);
  CHECK(r.stats.triangleQMin > 0.3);
  requireOrientedAlongFaces(g, m);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("a mixed mesh is written as MSH 4.1, VTU and Medit with a group per feature", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("table"));
  auto r = meshed(geometryOf(e), sized(10));
  const mesh::MixedMesh& m = *r.mesh;
  auto dir = std::filesystem::temp_directory_path() / ("featc_mixed_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string msh = (dir / "t.msh").string(), vtu = (dir / "t.vtu").string(), medit = (dir / "t.mesh").string();
  for (const auto& path : {msh, vtu, medit}) REQUIRE_FALSE(mesh::writeMesh(m, path, *mesh::meshFormatFor(path)));

  // Features: top 0, leg1..leg4 1..4, stretcher 5 (groups feature + 1; the
  // lamp is omitted), then the top's four edges and the ten beam ends.
  std::string text = fileText(msh);
  CHECK_THAT(text, Catch::Contains("$PhysicalNames\n20\n2 1 \"top\"\n1 2 \"leg1\"\n1 3 \"leg2\"\n"
                                   "1 4 \"leg3\"\n1 5 \"leg4\"\n1 6 \"stretcher\"\n1 7 \"top.front\"\n"));
  CHECK_THAT(text, Catch::Contains("\n0 20 \"leg4.bottom\"\n$EndPhysicalNames"));
  CHECK_THAT(text, Catch::Contains("$Entities\n10 9 1 0\n"));
  REQUIRE(m.vertexNodes.size() == 10);
  std::size_t elements = m.triangles.size() + m.segments.size();
  std::size_t withNamed = elements + m.edgeSegments.size() + m.vertexNodes.size();
  CHECK_THAT(text, Catch::Contains("$Elements\n20 " + std::to_string(withNamed) + " 1 " + std::to_string(withNamed)));
  CHECK_THAT(text, Catch::Contains("$Nodes\n1 " + std::to_string(m.points.size()) + " 1 "));

  text = fileText(vtu);
  CHECK_THAT(text, Catch::Contains("NumberOfCells=\"" + std::to_string(elements) + "\""));
  std::string types = text.substr(text.find("Name=\"types\""));
  types = types.substr(0, types.find("</DataArray>"));
  std::size_t triangles = 0, lines = 0;
  std::istringstream cells(types.substr(types.find('\n') + 1));
  for (int type; cells >> type;) (type == 5 ? triangles : lines) += 1;
  CHECK(triangles == m.triangles.size());
  CHECK(lines == m.segments.size());

  text = fileText(medit);
  CHECK_THAT(text, Catch::Contains("Edges\n" + std::to_string(m.segments.size() + m.edgeSegments.size()) + "\n"));
  CHECK_THAT(text, Catch::Contains("Triangles\n" + std::to_string(m.triangles.size()) + "\n"));
  CHECK_THAT(text, Catch::Contains("Tetrahedra\n0\n"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("ODT sweeps raise the worst and the mean triangle quality, and move no edge node", "[mesh][mixed]") {
  auto e = evaluationOf(plateWithHole());
  Geometry g = geometryOf(e);
  mesh::MixedMeshOptions lattice = sized(10), swept = sized(10);
  lattice.iterations = 0;
  auto a = meshed(g, lattice), b = meshed(g, swept);
  CHECK(b.stats.triangleQMin > a.stats.triangleQMin);
  CHECK(b.stats.triangleQMean > a.stats.triangleQMean);
  REQUIRE(a.edgeNodes == b.edgeNodes);
  for (const auto& nodes : a.edgeNodes)
    for (std::uint32_t n : nodes) CHECK(a.mesh->points[n] == b.mesh->points[n]);
}

TEST_CASE("a small hole keeps eight segments at least", "[mesh][mixed]") {
  auto e = evaluationOf(plateWithHole());
  Geometry g = geometryOf(e);
  auto r = meshed(g, sized(40));  // 2π·20 / 40: three segments by length alone
  for (std::size_t i = 0; i < g.edges.size(); ++i)
    if (g.edges[i].curve.kind == AnalysisCurve::Kind::Arc) CHECK(r.edgeNodes[i].size() == 9);
  CHECK(r.stats.triangleQMin > 0.3);
}

TEST_CASE("an analysis view of solids only is meshed by VTM into tets with their features", "[mesh][mixed]") {
  auto e = evaluationOf("units mm;\nblock bar(width = 100, length = 10, height = 10);\n"
                        "analysis { mesh nodes 800; }\n");
  REQUIRE_FALSE(session::hasPlatesOrBeams(e));
  auto r = session::meshAnalysis(e, session::mixedMeshOptions({}, e.abstraction.settings));
  INFO(test::messageOf(r));
  REQUIRE(r.mesh);
  const mesh::MixedMesh& m = *r.mesh;
  CHECK(m.triangles.empty());
  CHECK(m.segments.empty());
  REQUIRE(m.tets.size() == m.tetFeature.size());
  double volume = 0;
  for (const auto& t : m.tets) volume += mesh::signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  CHECK(volume == Approx(100.0 * 10 * 10).epsilon(0.005));
  for (std::uint32_t f : m.tetFeature) CHECK(m.featureNames[f] == "bar");
}

TEST_CASE("session::meshAnalysis meshes plates and beams and leaves omitted features out", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("table") + "analysis { omit stretcher; }\n");  // and the lamp
  auto r = session::meshAnalysis(e, session::mixedMeshOptions({.size = 10.0}, e.abstraction.settings));
  INFO(test::messageOf(r));
  REQUIRE(r.mesh);
  std::set<std::string> meshed;
  for (std::uint32_t f : r.mesh->triangleFeature) meshed.insert(r.mesh->featureNames[f]);
  for (std::uint32_t f : r.mesh->segmentFeature) meshed.insert(r.mesh->featureNames[f]);
  CHECK(meshed == std::set<std::string>{"top", "leg1", "leg2", "leg3", "leg4"});
  CHECK(r.stats.spacing == 10);
}

TEST_CASE("beams along a plate's edge and across its face share the plate's nodes", "[mesh][mixed]") {
  // A 100×60 plate at z = 2 with a stiffener beam on its front edge (y = 0)
  // and one across it at y = 30, both along x at the plate's mid-surface.
  auto e = evaluationOf("units mm;\n"
                        "plate p(width = 100, length = 60, thickness = 4);\n"
                        "beam edge(width = 100, length = 4, height = 4);\n"
                        "position edge.left to p.left = 0;\nposition edge.front to p.front = -2;\n"
                        "position edge.bottom to p.bottom = 0;\n"
                        "beam across(width = 100, length = 4, height = 4);\n"
                        "position across.left to p.left = 0;\nposition across.front to p.front = 28;\n"
                        "position across.bottom to p.bottom = 0;\n"
                        "analysis { plate p; beam edge along width; beam across along width; mesh size 5; }\n");
  Geometry g = geometryOf(e);
  auto r = meshed(g, sized(5));
  const mesh::MixedMesh& m = *r.mesh;
  std::set<std::uint32_t> plateNodes;
  for (const auto& t : m.triangles) plateNodes.insert(t.begin(), t.end());
  std::map<std::string, double> length;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const auto& s = m.segments[i];
    length[m.featureNames[m.segmentFeature[i]]] += distance(m.points[s[0]], m.points[s[1]]);
    CHECK(plateNodes.count(s[0]) == 1);
    CHECK(plateNodes.count(s[1]) == 1);
  }
  CHECK(length["edge"] == Approx(100).epsilon(1e-12));
  CHECK(length["across"] == Approx(100).epsilon(1e-12));
  CHECK(m.segments.size() == 40);
  CHECK(r.stats.modelLength == Approx(200).epsilon(1e-12));
  CHECK(r.stats.area == Approx(100.0 * 60).epsilon(1e-9));
}

TEST_CASE("two plates crossing share the nodes of their crossing line", "[mesh][mixed]") {
  // Plate b stands through plate a (z = 1) at x = 50, from y = 0 to 60.
  auto e = evaluationOf("units mm;\n"
                        "plate a(width = 100, length = 60, thickness = 2);\n"
                        "block b(width = 2, length = 60, height = 40);\n"
                        "position b.left to a.left = 49;\nposition b.front to a.front = 0;\n"
                        "position b.bottom to a.bottom = -20;\n"
                        "analysis { plate a; plate b; mesh size 5; }\n");
  Geometry g = geometryOf(e);
  REQUIRE(g.faces.size() == 4);
  auto r = meshed(g, sized(5));
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    if (g.edges[i].faces.size() != 4) continue;
    ++crossings;
    std::set<std::uint32_t> discretised(r.edgeNodes[i].begin(), r.edgeNodes[i].end());
    CHECK(discretised.size() == 13);  // 60 / 5 segments
    CHECK(nodesOnEdge(*r.mesh, 0, g.edges[i]) == discretised);
    CHECK(nodesOnEdge(*r.mesh, 1, g.edges[i]) == discretised);
  }
  CHECK(crossings == 1);
  auto area = areaByFeature(*r.mesh);
  CHECK(area[0] == Approx(6000).epsilon(1e-9));
  CHECK(area[1] == Approx(2400).epsilon(1e-9));
  requireOrientedAlongFaces(g, *r.mesh);
}

namespace {

// The rib's junction nodes: the plate's nodes on the body's top at z.
std::set<std::uint32_t> junctionNodes(const mesh::MixedMesh& m, double z) {
  std::set<std::uint32_t> junction;
  for (const auto& t : m.triangles)
    for (std::uint32_t n : t)
      if (std::abs(m.points[n][2] - z) < 1e-9) junction.insert(n);
  return junction;
}

// examples/rib.feat's analysis view: the body (100 × `length` × 20) stays a
// solid, the rib (x 0..100, z 20..45) becomes a plate standing on the body's
// top face along y = `ribY`. Its junction nodes are nodes of the body's
// boundary on that line, from x = 0 to 100, and the body's tets fill it.
void checkRibOnBody(const mesh::MixedMeshResult& r, double length, double ribY) {
  INFO(test::messageOf(r));
  REQUIRE(r.mesh);
  const mesh::MixedMesh& m = *r.mesh;
  REQUIRE_FALSE(m.tets.empty());
  for (std::uint32_t f : m.tetFeature) REQUIRE(m.featureNames[f] == "body");
  for (std::uint32_t f : m.triangleFeature) REQUIRE(m.featureNames[f] == "rib");
  // The faces of tets that only one tet has: the body's boundary.
  std::map<std::array<std::uint32_t, 3>, int> faces;
  for (const auto& t : m.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != skip) f[j++] = t[k];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  std::set<std::uint32_t> boundary;
  for (const auto& [f, count] : faces)
    if (count == 1) boundary.insert(f.begin(), f.end());
  std::set<std::uint32_t> junction = junctionNodes(m, 20);
  CHECK(junction.size() > 10);
  for (std::uint32_t n : junction) {
    INFO("node " << n << " at x " << m.points[n][0]);
    CHECK(std::abs(m.points[n][1] - ribY) < 1e-9);
    CHECK(boundary.count(n) == 1);
  }
  std::set<double> xs;
  for (std::uint32_t n : junction) xs.insert(m.points[n][0]);
  CHECK(*xs.begin() == Approx(0).margin(1e-9));
  CHECK(*xs.rbegin() == Approx(100).margin(1e-9));
  CHECK(closestPair(m.points, 0.1) > 1e-9);
  double volume = 0, qMin = 1;
  for (const auto& t : m.tets) {
    const auto &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]], &d = m.points[t[3]];
    volume += mesh::signedVolume(a, b, c, d);
    qMin = std::min(qMin, mesh::volumeLengthRatio(a, b, c, d));
  }
  CHECK(volume == Approx(100.0 * length * 20).epsilon(0.005));
  CHECK(qMin > 0.1);
  CHECK(r.stats.area == Approx(100.0 * 25).epsilon(1e-9));
  CHECK(r.stats.triangleQMin > 0.3);
}

}  // namespace

TEST_CASE("the rib's plate meets the body's tets at nodes of the body's boundary", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("rib"));
  auto r = session::meshAnalysis(e, session::mixedMeshOptions({.nodes = 3000}, e.abstraction.settings));
  REQUIRE(r.mesh);
  CHECK(std::abs(static_cast<double>(r.mesh->points.size()) - 3000) < 300);
  checkRibOnBody(r, 60, 30);
}

namespace {

// The rib's analysis view meshed at `nodes`, and its script with `from`
// replaced by `to` remeshed from it at its spacing, as the REPL remeshes.
struct RibEdit {
  session::MeshedAnalysis previous, remeshed;
  std::string edited;  // the script after the edit
  mesh::MixedMeshOptions options;
};

RibEdit ribEdited(std::size_t nodes, const std::string& from, const std::string& to) {
  RibEdit r;
  auto before = evaluationOf(test::example("rib"));
  r.options = session::mixedMeshOptions({.nodes = nodes}, before.abstraction.settings);
  r.previous = session::meshAnalysisToRemesh(before, r.options);
  REQUIRE(r.previous.result.mesh);
  REQUIRE(r.previous.result.solids);
  r.edited = test::edited(test::example("rib"), from, to);
  auto after = evaluationOf(r.edited);
  r.options.size = r.previous.result.stats.spacing;
  r.remeshed = session::remeshAnalysis(after, r.previous, r.options);
  return r;
}

}  // namespace

TEST_CASE("an edit of the rib's analysis view remeshes the body's tets from their previous mesh",
          "[mesh][mixed][remesh]") {
  // The body 10 longer: the rib's plane moves from y = 30 to y = 35.
  auto [previous, remeshed, edited, options] = ribEdited(3000, "param l = 60;", "param l = 70;");
  checkRibOnBody(remeshed.result, 70, 35);
  const mesh::RemeshStats& stats = remeshed.result.remesh;
  CHECK_FALSE(stats.fromScratch);
  // Most of the body's nodes are its previous ones, in place.
  std::size_t bodyNodes = remeshed.result.solids->points.size();
  CHECK(stats.reused > bodyNodes / 2);
  std::set<std::array<double, 3>> old(previous.result.solids->points.begin(), previous.result.solids->points.end());
  std::size_t inPlace = 0;
  for (const auto& p : remeshed.result.solids->points) inPlace += old.count(p);
  CHECK(inPlace > bodyNodes / 2);
  CHECK(stats.reused + stats.moved + stats.created == remeshed.result.mesh->points.size());
}

TEST_CASE("a rib whose body grows by three spacings keeps the full mesh's junction spacing and triangle quality",
          "[mesh][mixed][remesh]") {
  // The body 20 -> 30 high: its top and the rib's junction move up by 3.1 h
  // into a newcell. Its faces and edges are seeded as a mesh from scratch
  // seeds its boundary, and the fill keeps the seeds' depth; filled alone,
  // they would take the nodes nearest them from both sides
  // (docs/decisions/0018).
  auto [previous, remeshed, edited, options] = ribEdited(6000, "param t = 20;", "param t = 30;");
  INFO(test::messageOf(remeshed.result));
  REQUIRE(remeshed.result.mesh);
  REQUIRE_FALSE(remeshed.result.remesh.fromScratch);
  auto after = evaluationOf(edited);
  auto full = session::meshAnalysis(after, options);
  REQUIRE(full.mesh);
  double junction = static_cast<double>(junctionNodes(*remeshed.result.mesh, 30).size());
  CHECK(junction < 1.1 * static_cast<double>(junctionNodes(*full.mesh, 30).size()));
  CHECK(remeshed.result.stats.triangleQMin > full.stats.triangleQMin - 0.05);
  CHECK(remeshed.result.stats.triangleQMean > full.stats.triangleQMean - 0.003);
}

TEST_CASE("the mixed mesher reports a solid mesh that fails or lacks the junction nodes", "[mesh][mixed]") {
  auto e = evaluationOf(test::example("rib"));
  Geometry g = geometryOf(e);
  REQUIRE(g.solids.size() == 1);
  SECTION("the solids' mesher fails") {
    auto r = mesh::meshAnalysisView(g, sized(5), [](double, const mesh::TetMesh*) {
      mesh::RemeshResult failed;
      failed.failure = mesh::MeshFailure{.code = mesh::MeshError::CuspCorner, .message = "no luck", .advice = "try again"};
      return failed;
    });
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "the solids of the analysis view could not be meshed: no luck");
    CHECK(r.failure->advice == "try again");
  }
  SECTION("its mesh has no node at a junction") {
    auto r = mesh::meshAnalysisView(g, sized(5), [](double, const mesh::TetMesh*) {
      mesh::RemeshResult empty;
      empty.mesh = mesh::TetMesh{};
      return empty;
    });
    CHECK_FALSE(r.mesh);
    CHECK_THAT(test::messageOf(r), Catch::Contains("is not a node of the solids' tet mesh"));
  }
}

TEST_CASE("the same seed gives the same mixed mesh, another seed another", "[mesh][mixed]") {
  auto e = evaluationOf(plateWithHole());
  Geometry g = geometryOf(e);
  auto a = meshed(g, sized(10, 7)), b = meshed(g, sized(10, 7)), c = meshed(g, sized(10, 8));
  CHECK(a.mesh->points == b.mesh->points);
  CHECK(a.mesh->triangles == b.mesh->triangles);
  CHECK(a.mesh->points != c.mesh->points);
}

TEST_CASE("the mixed mesher refuses what it cannot mesh, with a reason", "[mesh][mixed]") {
  auto e = evaluationOf(cantileverPlate());
  Geometry g = geometryOf(e);
  SECTION("a non-positive element size") {
    auto r = mesh::meshAnalysisView(g, sized(-1));
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "the element size must be a positive number");
  }
  SECTION("a zero node count") {
    mesh::MixedMeshOptions o;
    o.nodes = 0;
    auto r = mesh::meshAnalysisView(g, o);
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "the node count must be positive");
  }
  SECTION("an element size that asks for too many nodes") {
    auto r = mesh::meshAnalysisView(g, sized(0.01));
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r).find("element size 0.01 gives about 46.2 million nodes, more than 10 million") != std::string::npos);
    CHECK(r.failure->code == mesh::MeshError::TooManyNodes);
  }
  SECTION("nothing to mesh") {
    Geometry empty;
    auto r = mesh::meshAnalysisView(empty, sized(1));
    CHECK(test::messageOf(r) == "the analysis view has nothing to mesh");
  }
  SECTION("a solid beside plates, without a mesher of solids") {
    Geometry withSolid = g;
    withSolid.solids.push_back({0, 1.0});
    auto r = mesh::meshAnalysisView(withSolid, sized(5));
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r).find("feature 'p' stays a solid in an analysis view with plates or beams") != std::string::npos);
  }
  // The analysis view of a script meshed at size 5.
  auto meshedScript = [](const std::string& script) {
    auto e = evaluationOf(script);
    return session::meshAnalysis(e, session::mixedMeshOptions({.size = 5.0}, e.abstraction.settings));
  };
  SECTION("a plate lying on a solid's face") {
    auto r = meshedScript("units mm;\nblock a(width = 60, length = 40, height = 20);\n"
                          "plate p(width = 40, length = 40, thickness = 2);\nattach p.bottom to a.top;\n"
                          "position p.left to a.left = 20;\nposition p.front to a.front = 0;\n");
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "plate 'p' lies on a face of a solid: plates on solids' faces are not meshed yet");
  }
  SECTION("a beam meeting a solid") {
    auto r = meshedScript("units mm;\nblock base(width = 50, length = 50, height = 10);\n"
                          "rod post(radius = 2, height = 40);\nattach post.bottom to base.top;\n"
                          "position post.axis to base.left = 25;\nposition post.axis to base.front = 25;\n");
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "beam 'post' meets solid 'base': beams meeting solids are not meshed yet");
  }
  SECTION("solids only") {
    Geometry solids;
    solids.featureNames = {"b"};
    solids.solids.push_back({0, 1.0});
    auto r = mesh::meshAnalysisView(solids, sized(5));
    CHECK(test::messageOf(r) == "the analysis view has only solids, which the tet mesher meshes");
  }
  SECTION("edges of a face that cross") {
    auto r = mesh::meshAnalysisView(squareFace(0, true), sized(20));
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "the edges of a face of feature 'p' cross each other");
  }
  SECTION("a face whose edges leave its plane") {
    auto r = mesh::meshAnalysisView(squareFace(1, false), sized(20));
    CHECK_FALSE(r.mesh);
    CHECK(test::messageOf(r) == "a face of feature 'p' cannot be meshed: its edges leave its plane");
  }
}

// --- remeshing (mesh::remeshAnalysisView) -----------------------------------

namespace {

// The bed with its width W replaced.
std::string bedOfWidth(int width) {
  return test::edited(test::example("bed"), "param W  = 900;", "param W  = " + std::to_string(width) + ";");
}

}  // namespace

TEST_CASE("remeshing the bed's unchanged analysis view reuses every node and gives the same mesh",
          "[mesh][mixed][remesh]") {
  auto e = evaluationOf(test::example("bed"));
  Geometry g = geometryOf(e);
  auto options = session::mixedMeshOptions({}, e.abstraction.settings);
  auto r = meshed(g, options);
  auto again = evaluationOf(test::example("bed"));
  Geometry same = geometryOf(again);
  auto rr = mesh::remeshAnalysisView(g, r, same, session::designChange(e.model, e.placement, again.model, again.placement), options);
  REQUIRE(rr.mesh);
  CHECK(rr.remesh.unchanged);
  CHECK_FALSE(rr.remesh.fromScratch);
  CHECK(rr.remesh.reused == r.mesh->points.size());
  CHECK(rr.remesh.moved + rr.remesh.created == 0);
  CHECK(rr.mesh->points == r.mesh->points);
  CHECK(rr.mesh->triangles == r.mesh->triangles);
  CHECK(rr.edgeNodes == r.edgeNodes);
}

TEST_CASE("remeshing the bed after W changes keeps most plate nodes and still conforms", "[mesh][mixed][remesh]") {
  auto e = evaluationOf(test::example("bed"));
  Geometry g = geometryOf(e);
  auto options = session::mixedMeshOptions({}, e.abstraction.settings);
  auto r = meshed(g, options);
  auto wider = evaluationOf(bedOfWidth(920));
  Geometry gw = geometryOf(wider);
  auto rr = mesh::remeshAnalysisView(g, r, gw, session::designChange(e.model, e.placement, wider.model, wider.placement), options);
  INFO(test::messageOf(rr));
  REQUIRE(rr.mesh);
  const mesh::MixedMesh& m = *rr.mesh;
  CHECK_FALSE(rr.remesh.unchanged);
  CHECK_FALSE(rr.remesh.fromScratch);
  CHECK(rr.remesh.reused + rr.remesh.moved + rr.remesh.created == m.points.size());
  CHECK(rr.remesh.reused > m.points.size() / 2);
  CHECK(rr.remesh.moved > 0);
  // The reused nodes are previous nodes mapped: an unmoved plate's in place,
  // the right rail's 20 along x. Count the new mesh's nodes that are
  // previous nodes, shifted or not.
  std::set<std::array<double, 3>> before;
  for (const auto& p : r.mesh->points) {
    before.insert(p);
    before.insert({p[0] + 20, p[1], p[2]});
  }
  std::size_t previousNodes = 0;
  for (const auto& p : m.points) previousNodes += before.count(p) > 0 ? 1 : 0;
  CHECK(previousNodes >= rr.remesh.reused / 2);
  CHECK(rr.stats.spacing == 25);
  CHECK(requireConformingJunctions(gw, rr, 25) >= 8);
  CHECK(closestPair(m.points, 1.0) > 1e-9);
  requirePlateAreas(wider, gw, m);
  CHECK(rr.stats.area == Approx(rr.stats.modelArea).epsilon(1e-9));
  CHECK(rr.stats.triangleQMin > 0.3);
  requireOrientedAlongFaces(gw, m);
}

TEST_CASE("an edit of the table's legs remeshes its top with a worst triangle near the full mesh's",
          "[mesh][mixed][remesh]") {
  // The legs' radius 2 -> 2.1 leaves the top in place, but every edge is
  // discretised afresh and the copies within 2h of an edge are freed: a
  // narrower band between the edge nodes and the fixed copies leaves the
  // sweeps too little room (docs/decisions/0022).
  std::string text = test::example("table");
  auto e = evaluationOf(text);
  Geometry g = geometryOf(e);
  auto options = session::mixedMeshOptions({}, e.abstraction.settings);
  auto r = meshed(g, options);
  auto thicker = evaluationOf(test::edited(text, "param r = 2;", "param r = 2.1;"));
  Geometry gt = geometryOf(thicker);
  auto rr = mesh::remeshAnalysisView(g, r, gt, session::designChange(e.model, e.placement, thicker.model, thicker.placement), options);
  INFO(test::messageOf(rr));
  REQUIRE(rr.mesh);
  REQUIRE_FALSE(rr.remesh.fromScratch);
  CHECK(rr.remesh.reused > rr.mesh->points.size() / 2);
  auto full = meshed(gt, options);
  CHECK(rr.stats.triangleQMin > full.stats.triangleQMin - 0.06);
}

namespace {

// VTM of an evaluation's analysis solids from scratch at the mixed mesher's
// h; a remesh from a previous mesh of them fails.
mesh::SolidMesher solidsFromScratchOnly(session::Evaluation& e) {
  auto solids = kernel::solidsOf(*session::viewShape(e, session::View::Analysis));
  REQUIRE(solids);
  return [&e, solids = *solids](double h, const mesh::TetMesh* previous) {
    mesh::RemeshResult r;
    if (previous) {
      r.failure = mesh::MeshFailure{.code = mesh::MeshError::BoundaryNotRecovered, .message = "no luck"};
      return r;
    }
    mesh::MeshOptions options;
    options.size = h;
    session::SolidDomain domain(solids, session::designSubdomains(e.model, e.placement));
    return mesh::fromScratch<mesh::RemeshResult>(mesh::meshSolid(domain, options));
  };
}

}  // namespace

TEST_CASE("a remesh of the analysis view whose solids cannot be remeshed is meshed from scratch",
          "[mesh][mixed][remesh]") {
  auto before = evaluationOf(test::example("rib"));
  auto after = evaluationOf(test::edited(test::example("rib"), "param l = 60;", "param l = 70;"));
  Geometry g = geometryOf(before), longer = geometryOf(after);
  auto previous = mesh::meshAnalysisView(g, sized(5), solidsFromScratchOnly(before));
  REQUIRE(previous.solids);
  auto rr = mesh::remeshAnalysisView(g, previous, longer, session::designChange(before.model, before.placement, after.model, after.placement), sized(5), solidsFromScratchOnly(after));
  INFO(test::messageOf(rr));
  REQUIRE(rr.mesh);
  CHECK(rr.remesh.fromScratch);
  CHECK(rr.remesh.whyFromScratch == "the remesh failed: the solids of the analysis view could not be meshed: no luck");
  CHECK(rr.remesh.created == rr.mesh->points.size());
  CHECK(rr.mesh->points == mesh::meshAnalysisView(longer, sized(5), solidsFromScratchOnly(after)).mesh->points);
}

TEST_CASE("remeshing the analysis view at another density meshes from scratch; an empty previous mesh fails",
          "[mesh][mixed][remesh]") {
  auto e = evaluationOf(test::example("bed"));
  Geometry g = geometryOf(e);
  auto r = meshed(g, sized(25));
  auto coarser = mesh::remeshAnalysisView(g, r, g, session::designChange(e.model, e.placement, e.model, e.placement), sized(30));
  REQUIRE(coarser.mesh);
  CHECK(coarser.remesh.fromScratch);
  CHECK(coarser.remesh.created == coarser.mesh->points.size());
  CHECK(coarser.mesh->points == meshed(g, sized(30)).mesh->points);

  mesh::MixedMeshResult empty;
  auto failed = mesh::remeshAnalysisView(g, empty, g, session::designChange(e.model, e.placement, e.model, e.placement), sized(25));
  CHECK_FALSE(failed.mesh);
  CHECK(test::messageOf(failed) == "the previous mesh has no nodes");
}
