// The mixed mesher (mesh/mixed_mesher.hpp): edges discretised once
// (mesh/detail/edge_nodes), each plate face meshed in its plane
// (mesh/detail/plate_face), beams as segments over their edges' nodes, the
// solids first by the tet mesher given.
#include "mesh/mixed_mesher.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "base/number.hpp"
#include "mesh/detail/edge_nodes.hpp"
#include "mesh/detail/feature_map.hpp"
#include "mesh/detail/plate_face.hpp"
#include "mesh/quality.hpp"

namespace featc::mesh {
namespace {

using Geometry = AnalysisGeometry;

// Above this many nodes the element size is taken for a mistake.
constexpr double kMaxNodes = 1e7;

double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) { return norm(cross(b - a, c - a)) / 2; }

// --- sizes ---------------------------------------------------------------

double facesArea(const Geometry& g) {
  double area = 0;
  for (const auto& face : g.faces) area += face.area;
  return area;
}

// Of the free edges (beams off every plate), which add nodes of their own.
double freeEdgesLength(const Geometry& g) {
  double length = 0;
  for (const auto& edge : g.edges)
    if (edge.faces.empty()) length += edge.curve.length;
  return length;
}

double beamsLength(const Geometry& g) {
  double length = 0;
  for (const auto& edge : g.edges)
    if (edge.feature != Geometry::kNone) length += edge.curve.length;
  return length;
}

double solidsVolume(const Geometry& g) {
  double volume = 0;
  for (const auto& solid : g.solids) volume += solid.volume;
  return volume;
}

// About 2/√3·A/h² nodes cover an area A with equilateral triangles of side h,
// L/h a beam of length L, and VTM's nodesForSpacing a volume V.
// About the nodes of `g` at element size h: plates' triangles, beams'
// segments and solids' tets. Only the parts `g` has count, so that a size
// whose powers underflow gives infinity, never 0/0.
double nodesForSpacing(const Geometry& g, double h) {
  double nodes = 0;
  if (double area = facesArea(g); area > 0) nodes += 2 * area / (std::sqrt(3.0) * h * h);
  if (double length = freeEdgesLength(g); length > 0) nodes += length / h;
  if (double volume = solidsVolume(g); volume > 0) nodes += 6 * std::numbers::sqrt2 * volume / (5.5 * h * h * h);
  return nodes;
}

// The h for which they add up to `nodes` (they fall as h grows): bisection.
double spacingForNodes(const Geometry& g, std::size_t nodes) {
  double n = static_cast<double>(nodes), lo = 1, hi = 1;
  while (nodesForSpacing(g, hi) > n) hi *= 2;
  while (nodesForSpacing(g, lo) < n) lo /= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    double mid = (lo + hi) / 2;
    (nodesForSpacing(g, mid) > n ? lo : hi) = mid;
  }
  return hi;
}

std::string featureName(const Geometry& g, std::uint32_t feature) {
  return feature < g.featureNames.size() ? g.featureNames[feature] : "feature " + std::to_string(feature);
}

// --- checks before meshing -------------------------------------------------

// Why the geometry cannot be meshed; empty when it can.
std::optional<MeshFailure> refusal(const Geometry& g, bool meshesSolids) {
  bool platesOrBeams = !g.faces.empty() || !g.edges.empty();
  if (!platesOrBeams && g.solids.empty())
    return MeshFailure{.code = MeshError::NothingToMesh,
                       .message = "the analysis view has nothing to mesh",
                       .advice = "check that not every feature is omitted"};
  if (!platesOrBeams)
    return MeshFailure{.code = MeshError::OnlySolids,
                       .message = "the analysis view has only solids, which the tet mesher meshes"};
  if (g.solids.empty()) return std::nullopt;
  SubdomainId solid{g.solids.front().feature};
  std::string name = featureName(g, solid.v);
  if (!meshesSolids)
    return MeshFailure{.code = MeshError::SolidsWithoutMesher,
                       .message = "feature '" + name + "' stays a solid in an analysis view with plates or beams, "
                                  "and no mesher of the view's solids was given",
                       .feature = solid};
  for (const auto& edge : g.edges) {
    bool endsOnSolid = onSolid(g, edge.first) || onSolid(g, edge.last);
    if (edge.feature != Geometry::kNone && endsOnSolid && !edge.onSolid) {
      std::string beam = featureName(g, edge.feature);
      return MeshFailure{.code = MeshError::BeamMeetsSolid,
                         .message = "beam '" + beam + "' meets solid '" + name +
                                    "': beams meeting solids are not meshed yet",
                         .feature = SubdomainId{edge.feature},
                         .advice = "make '" + beam + "' a solid, or the solid a plate or a beam"};
    }
    if (edge.onSolid && edge.curve.kind != AnalysisCurve::Kind::Line)
      return MeshFailure{.code = MeshError::CurvedJunction,
                         .message = "a curved junction of a plate with solid '" + name + "' is not meshed yet",
                         .feature = solid,
                         .advice = "make the plate meet the solid along straight edges, or make the solid a plate"};
  }
  return std::nullopt;
}

// The element size `options` asks for `g`, or none with why in `result`.
std::optional<double> spacingOf(const Geometry& g, const MixedMeshOptions& options, bool meshesSolids,
                                MixedMeshResult& result) {
  auto fail = [&](MeshFailure failure) -> std::optional<double> {
    result.failure = std::move(failure);
    return std::nullopt;
  };
  if (options.size && !(*options.size > 0 && std::isfinite(*options.size)))
    return fail({.code = MeshError::SizeNotPositive, .message = "the element size must be a positive number"});
  if (!options.size && options.nodes == 0)
    return fail({.code = MeshError::NodeCountNotPositive, .message = "the node count must be positive"});
  if (auto refused = refusal(g, meshesSolids)) return fail(std::move(*refused));
  double h = options.size ? *options.size : spacingForNodes(g, options.nodes);
  double expected = nodesForSpacing(g, h);
  if (!(expected <= kMaxNodes))
    return fail({.code = MeshError::TooManyNodes,
                 .message = "element size " + formatNumber(h, 3) + " gives about " + countInWords(expected) +
                            " nodes, more than " + countInWords(kMaxNodes)});
  return h;
}

// The segments along the geometry's named edges and the nodes at its named
// vertices (the first or last node of an edge at it), with the names.
void addNamedEdgesAndVertices(const Geometry& g, const std::vector<std::vector<std::uint32_t>>& edgeNodes,
                              MixedMesh& mesh) {
  std::vector<std::uint32_t> nodeOfVertex(g.vertices.size(), Geometry::kNone);
  for (std::uint32_t e = 0; e < g.edges.size(); ++e) {
    const auto& nodes = edgeNodes[e];
    mesh.edgeNames.push_back(g.edges[e].names);
    nodeOfVertex[g.edges[e].first] = nodes.front();
    nodeOfVertex[g.edges[e].last] = nodes.back();
    if (g.edges[e].names.empty()) continue;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      mesh.edgeSegments.push_back({nodes[i], nodes[i + 1]});
      mesh.edgeSegmentEdge.push_back(e);
    }
  }
  mesh.vertexNames = g.vertexNames;
  for (std::uint32_t v = 0; v < g.vertexNames.size(); ++v)
    if (!g.vertexNames[v].empty() && nodeOfVertex[v] != Geometry::kNone) {
      mesh.vertexNodes.push_back({nodeOfVertex[v]});
      mesh.vertexNodeVertex.push_back(v);
    }
}

// The mesh of `g` at element size h, each plate face starting from the
// copies of its plate's `candidates` (indexed by feature; empty when
// meshing from scratch) and the solids from `previousSolids` (null: from
// scratch), which `remesh` counts.
MixedMeshResult meshAtSpacing(const Geometry& g, const MixedMeshOptions& options, double h,
                              const SolidMesher& meshSolids, const std::vector<std::vector<Vec3>>& candidates,
                              const TetMesh* previousSolids, RemeshStats& remesh) {
  MixedMeshResult result;
  auto fail = [&](MeshFailure failure) {
    result.failure = std::move(failure);
    return result;
  };
  MixedMeshStats& stats = result.stats;
  stats.spacing = h;
  stats.faces = g.faces.size();
  stats.modelArea = facesArea(g);
  stats.modelLength = beamsLength(g);

  MixedMesh mesh;
  mesh.featureNames = g.featureNames;
  std::optional<TetMesh> solids;
  if (!g.solids.empty()) {
    RemeshResult tets = meshSolids(h, previousSolids);
    if (!tets.mesh) {
      MeshFailure failure = std::move(*tets.failure);
      failure.message = "the solids of the analysis view could not be meshed: " + failure.message;
      return fail(std::move(failure));
    }
    remesh.reused += tets.remesh.reused;
    remesh.moved += tets.remesh.moved;
    solids = std::move(tets.mesh);
    mesh.points = solids->points;
    mesh.tets = solids->tets;
    mesh.tetFeature = solids->tetFeature;
    mesh.boundaryTriangles = solids->boundaryTriangles;
    mesh.boundaryFace = solids->triangleFace;
    mesh.faceNames = solids->faceNames;
  }
  try {
    result.edgeNodes = discretiseEdges(g, h, solids ? &*solids : nullptr, mesh.points);
  } catch (const std::runtime_error& error) {
    return fail({.code = MeshError::EdgesNotDiscretised, .message = error.what()});
  }
  const std::vector<Vec3> none;
  for (const auto& face : g.faces) {
    try {
      const std::vector<Vec3>& copies = face.feature < candidates.size() ? candidates[face.feature] : none;
      meshPlateFace(face, result.edgeNodes, options, h, copies, mesh, remesh);
    } catch (const CrossingEdges&) {
      return fail({.code = MeshError::FaceEdgesCross,
                   .message = "the edges of a face of feature '" + featureName(g, face.feature) + "' cross each other",
                   .feature = SubdomainId{face.feature}});
    } catch (const std::runtime_error& error) {
      return fail({.code = MeshError::FaceNotMeshed,
                   .message = "a face of feature '" + featureName(g, face.feature) + "' cannot be meshed: " +
                              error.what(),
                   .feature = SubdomainId{face.feature}});
    }
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto& edge = g.edges[e];
    if (edge.faces.size() >= 2) ++stats.junctionEdges;
    if (edge.faces.empty()) ++stats.freeEdges;
    if (edge.feature == Geometry::kNone) continue;
    const auto& nodes = result.edgeNodes[e];
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      mesh.segments.push_back({nodes[i], nodes[i + 1]});
      mesh.segmentFeature.push_back(edge.feature);
      stats.length += distance(mesh.points[nodes[i]], mesh.points[nodes[i + 1]]);
    }
  }
  addNamedEdgesAndVertices(g, result.edgeNodes, mesh);
  double qSum = 0;
  stats.triangleQMin = mesh.triangles.empty() ? 0 : 1;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    double q = triangleQuality(a, b, c);
    stats.triangleQMin = std::min(stats.triangleQMin, q);
    qSum += q;
    stats.area += triangleArea(a, b, c);
  }
  stats.triangleQMean = mesh.triangles.empty() ? 0 : qSum / static_cast<double>(mesh.triangles.size());
  result.mesh = std::move(mesh);
  result.solids = std::move(solids);
  return result;
}

// Per feature of the modified model: the interior nodes of the previous
// mesh's triangles of the same plate (neither an edge's node nor a solid's),
// mapped through the plate's feature map.
std::vector<std::vector<Vec3>> mappedInteriorNodes(const MixedMeshResult& previous, const std::vector<FeatureMap>& maps,
                                                   std::size_t features) {
  const MixedMesh& m = *previous.mesh;
  std::vector<bool> bounding(m.points.size(), false);
  for (const auto& nodes : previous.edgeNodes)
    for (std::uint32_t n : nodes) bounding[n] = true;
  for (const Tet& t : m.tets)
    for (std::uint32_t n : t) bounding[n] = true;
  std::vector<std::uint32_t> plateOf(m.points.size(), Geometry::kNone);
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (std::uint32_t n : m.triangles[i])
      if (!bounding[n]) plateOf[n] = m.triangleFeature[i];
  std::unordered_map<std::uint32_t, const FeatureMap*> mapOf;  // by previous feature
  for (const FeatureMap& map : maps) mapOf[map.before.v] = &map;
  std::vector<std::vector<Vec3>> mapped(features);
  for (std::size_t n = 0; n < m.points.size(); ++n) {
    auto found = plateOf[n] == Geometry::kNone ? mapOf.end() : mapOf.find(plateOf[n]);
    if (found != mapOf.end()) mapped[found->second->after.v].push_back(found->second->forward(m.points[n]));
  }
  return mapped;
}

bool sameCurve(const AnalysisCurve& a, const AnalysisCurve& b) {
  return a.kind == b.kind && a.start == b.start && a.end == b.end && a.center == b.center && a.xAxis == b.xAxis &&
         a.yAxis == b.yAxis && a.radius == b.radius && a.angle0 == b.angle0 && a.angle1 == b.angle1 &&
         a.points == b.points;
}

// The same analysis geometry, to the last bit: the same mesh follows.
bool sameGeometry(const Geometry& a, const Geometry& b) {
  if (a.vertices != b.vertices || a.vertexOnSolid != b.vertexOnSolid || a.edges.size() != b.edges.size() ||
      a.faces.size() != b.faces.size() || a.solids.size() != b.solids.size() || a.featureNames != b.featureNames)
    return false;
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    const auto &e = a.edges[i], &f = b.edges[i];
    if (e.first != f.first || e.last != f.last || e.faces != f.faces || e.feature != f.feature ||
        e.onSolid != f.onSolid || !sameCurve(e.curve, f.curve))
      return false;
  }
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    const auto &e = a.faces[i], &f = b.faces[i];
    if (e.feature != f.feature || e.origin != f.origin || e.normal != f.normal || e.u != f.u || e.outer != f.outer ||
        e.inner != f.inner || e.internalEdges != f.internalEdges || e.internalVertices != f.internalVertices)
      return false;
  }
  for (std::size_t i = 0; i < a.solids.size(); ++i)
    if (a.solids[i].feature != b.solids[i].feature || a.solids[i].volume != b.solids[i].volume) return false;
  return true;
}

double secondsSince(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

MixedMeshResult meshAnalysisView(const Geometry& g, const MixedMeshOptions& options, const SolidMesher& meshSolids) {
  auto started = std::chrono::steady_clock::now();
  MixedMeshResult result;
  auto h = spacingOf(g, options, static_cast<bool>(meshSolids), result);
  if (!h) return result;
  RemeshStats unused;
  result = meshAtSpacing(g, options, *h, meshSolids, {}, nullptr, unused);
  result.stats.seconds = secondsSince(started);
  return result;
}

MixedRemeshResult remeshAnalysisView(const Geometry& previousGeometry, const MixedMeshResult& previous,
                                     const Geometry& g, const DomainChange& change, const MixedMeshOptions& options,
                                     const SolidMesher& meshSolids) {
  auto started = std::chrono::steady_clock::now();
  MixedRemeshResult result;
  if (!previous.mesh || previous.mesh->points.empty()) {
    result.failure = MeshFailure{.code = MeshError::PreviousMeshEmpty, .message = "the previous mesh has no nodes"};
    return result;
  }
  auto h = spacingOf(g, options, static_cast<bool>(meshSolids), result);
  if (!h) return result;
  double previousSpacing = previous.stats.spacing;
  auto meshFromScratch = [&](std::string why) {
    return fromScratch<MixedRemeshResult>(meshAnalysisView(g, options, meshSolids), std::move(why));
  };
  if (!(previousSpacing > 0) || std::abs(*h / previousSpacing - 1) > kDensityTolerance) {
    // Another density changes every node: a mesh from scratch.
    result = meshFromScratch("the node density changed");
  } else if (change.unchanged && sameGeometry(previousGeometry, g)) {
    static_cast<MixedMeshResult&>(result) = previous;
    result.remesh.unchanged = true;
    result.remesh.reused = previous.mesh->points.size();
  } else {
    auto maps = featureMaps(change);
    auto candidates = mappedInteriorNodes(previous, maps, g.featureNames.size());
    const TetMesh* previousSolids = previous.solids ? &*previous.solids : nullptr;
    static_cast<MixedMeshResult&>(result) =
        meshAtSpacing(g, options, previousSpacing, meshSolids, candidates, previousSolids, result.remesh);
    if (result.mesh) {
      result.remesh.created = result.mesh->points.size() - result.remesh.reused - result.remesh.moved;
    } else {
      // Nodes the remesh could not mesh: the mesher from scratch may still mesh the view.
      result = meshFromScratch("the remesh failed: " + result.failure->message);
    }
  }
  result.remesh.seconds = result.stats.seconds = secondsSince(started);
  return result;
}

}  // namespace featc::mesh
