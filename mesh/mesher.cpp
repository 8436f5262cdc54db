#include "mesh/mesher.hpp"
#include "mesh/detail/stages.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "base/number.hpp"
#include "mesh/detail/subdomain_query.hpp"
#include "mesh/domain.hpp"
#include "mesh/detail/extract.hpp"
#include "mesh/detail/improve.hpp"
#include "mesh/detail/morton.hpp"
#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/sizing.hpp"
#include "mesh/detail/splice.hpp"
#include "mesh/detail/topology.hpp"

namespace featc::mesh {

namespace {

constexpr std::size_t kMaxNodes = 100000000;
// Of h: how far in front of a spliced boundary triangle the material is looked for.
constexpr double kCrackProbe = 0.2;
// Rounds of peelFaultyBoundaryTets: each uncovers one layer of tets
// (docs/decisions/0027).
constexpr int kPeelRounds = 4;

// Six digits: a place in a model a thousand spacings long, without exponents.
std::string pointText(const Vec3& p) {
  return "(" + formatNumber(p[0], 6) + ", " + formatNumber(p[1], 6) + ", " + formatNumber(p[2], 6) + ")";
}

// Thesis 4.3: the mesh spacing must be below the local feature size. A
// closed model edge of length L (radius about L/2π) bounding a hole needs a
// spacing of at most L/6, the side of the inscribed hexagon. A rod (the
// material inside the loop) needs more: the mesh's inscribed polygon loses
// about (h/r)²/6 of its cross-section, 10 % at 8 nodes per turn, 4.6 % at
// L/12 (docs/decisions/0026).
std::optional<MeshFailure> tooFine(const BoundaryTriangulation& b, const SizingField& sizing, double volume,
                                   std::size_t nodes, const SubdomainQuery& material, const Subdomains& features) {
  // The loop that misses by the most; the spacing it asks for makes every
  // loop pass.
  std::optional<Loop> worst;
  double worstRatio = 1, most = sizing.spacing();
  for (const Loop& loop : closedLoops(b)) {
    double at = sizing.spacing();
    for (std::uint32_t v : b.curves[loop.curve].points) at = std::min(at, sizing(b.points[v]));
    most = std::min(most, loop.allowed());
    if (!(loop.allowed() < at * worstRatio)) continue;
    worstRatio = loop.allowed() / at;
    worst = loop;
  }
  if (!worst) return std::nullopt;
  const Loop& loop = *worst;
  double spacing = loop.allowed() / worstRatio;
  MeshFailure failure{.code = MeshError::TooFine, .face = loop.face, .where = b.points[b.curves[loop.curve].points[0]]};
  std::string what = "the hole in " + faceLabel(b, loop.face);
  if (loop.rod) {
    failure.feature = material.materialAt(loop.inside);
    what = "the rod-like " + faceLabel(b, loop.face) +
           (isNamed(b, loop.face) ? "" : " of feature " + features[failure.feature->v].name);
  }
  failure.message = "the model is too fine for " + std::to_string(nodes) + " nodes: " + what +
                    " is bounded by a closed edge near " + pointText(*failure.where) + ", " +
                    formatNumber(loop.length, 3) + " long, which needs a node spacing of at most " +
                    formatNumber(loop.allowed(), 3) + ", but the spacing is " + formatNumber(spacing, 3);
  // A uniform spacing that suits every loop, 5 % below the largest that
  // does: at that limit a rod's inscribed polygon leaves the volume check
  // (0.5 %) a margin that depends on the seed (docs/decisions/0026).
  constexpr double kHintMargin = 0.95;
  double hinted = kHintMargin * most;
  failure.nodes = static_cast<std::size_t>(std::ceil(nodeCountFor(volume, hinted)));
  failure.spacing = hinted;
  return failure;
}

// The angle of design face `face` at boundary point `corner`: the sum of the
// angles there of the face's triangles that have the point as a vertex.
std::vector<std::pair<std::uint32_t, double>> faceAnglesAt(const BoundaryTriangulation& b,
                                                           const std::vector<std::vector<std::uint32_t>>& around,
                                                           std::uint32_t corner) {
  std::vector<std::pair<std::uint32_t, double>> angles;
  for (std::uint32_t t : around[corner]) {
    const auto& tri = b.triangles[t];
    int k = tri[0] == corner ? 0 : tri[1] == corner ? 1 : 2;
    Vec3 u = b.points[tri[(k + 1) % 3]] - b.points[corner], v = b.points[tri[(k + 2) % 3]] - b.points[corner];
    double angle = std::atan2(norm(cross(u, v)), dot(u, v));
    auto entry = std::find_if(angles.begin(), angles.end(), [&](const auto& a) { return a.first == b.triangleFace[t]; });
    if (entry == angles.end()) angles.push_back({b.triangleFace[t], angle});
    else entry->second += angle;
  }
  return angles;
}

// Thesis 4.5: a conforming Delaunay mesh needs no sharp angles. A design
// face that narrows to a cusp at a model corner (two bodies touching
// tangentially, such as a beam as wide as the rod it ends in) cannot be
// meshed at any node count.
std::optional<MeshFailure> cuspCorner(const BoundaryTriangulation& b, const MeshOptions& options,
                                      const SubdomainQuery& material, const Subdomains& features) {
  std::vector<std::vector<std::uint32_t>> around(b.points.size());
  for (std::uint32_t t = 0; t < b.triangles.size(); ++t)
    for (std::uint32_t v : b.triangles[t]) around[v].push_back(t);
  double limit = options.minFaceAngle * std::numbers::pi / 180;
  for (std::uint32_t corner : b.corners)
    for (const auto& [face, angle] : faceAnglesAt(b, around, corner)) {
      if (angle >= limit) continue;
      SubdomainId feature = material.materialAt(b.points[corner]);
      return MeshFailure{
          .code = MeshError::CuspCorner,
          .message = "the model cannot be meshed: " + faceLabel(b, face) + " (feature " +
                     features[feature.v].name + ") narrows to a cusp of " +
                     formatNumber(angle * 180 / std::numbers::pi, 3) + " degrees at the corner " +
                     pointText(b.points[corner]) + " (two bodies touching tangentially)",
          .face = face,
          .feature = feature,
          .where = b.points[corner],
          .advice = "change the geometry there so that the faces meet at an angle (for example, a body narrower or "
                    "wider than the one it touches)"};
    }
  return std::nullopt;
}

Vec3 centroidOf(const std::vector<Vec3>& p, const Triangle& t) { return (1.0 / 3.0) * (p[t[0]] + p[t[1]] + p[t[2]]); }

// Thesis 4.4: a boundary triangle against the control mesh. Nothing when it
// follows the model boundary, else why not.
std::optional<MeshFailure> boundaryFault(const BoundaryTriangulation& boundary, BoundarySearch& search,
                                         const std::vector<Vec3>& points, const Triangle& f, const SizingField& sizing,
                                         const MeshOptions& options) {
  double minCos = std::cos(options.boundaryAngle * std::numbers::pi / 180);
  Vec3 n = cross(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
  double len = norm(n);
  Vec3 centroid = centroidOf(points, f);
  BoundaryPoint b = search.closest(centroid);
  bool far = b.distance > options.boundaryDistance * sizing(centroid);
  bool turned = len == 0 || dot((1.0 / len) * n, b.normal) < minCos;
  if (!far && !turned) return std::nullopt;
  return MeshFailure{.code = MeshError::BoundaryNotRecovered,
                     .message = "the mesh does not follow " + faceLabel(boundary, b.face) + " near " +
                                pointText(b.point) +
                                (far ? ": a boundary triangle lies " + formatNumber(b.distance, 3) + " from it"
                                     : ": a boundary triangle there is turned away from it"),
                     .face = b.face,
                     .where = b.point};
}

std::optional<MeshFailure> checkBoundary(const Domain& domain, const SizingField& sizing,
                                         const std::vector<Vec3>& points, const std::vector<Triangle>& faces,
                                         const MeshOptions& options) {
  double spacing = sizing.spacing();
  // In the Morton order of their centroids consecutive triangles lie close,
  // and mostly share a boundary patch. A failing mesh is checked again in
  // the given order, so that the fault named is the first there.
  std::vector<Vec3> centroids;
  centroids.reserve(faces.size());
  for (const Triangle& f : faces) centroids.push_back(centroidOf(points, f));
  BoundarySearch search(domain, spacing);
  bool passes = true;
  for (std::size_t i : mortonOrder(centroids, spacing))
    if (boundaryFault(domain.boundary(), search, points, faces[i], sizing, options)) {
      passes = false;
      break;
    }
  if (passes) return std::nullopt;
  for (const Triangle& f : faces)
    if (auto fault = boundaryFault(domain.boundary(), search, points, f, sizing, options)) return fault;
  return std::nullopt;
}

// Extraction rule 3 keeps a tet of four boundary nodes whose centroid lies
// inside. In a concave corner between a curved face and a plane (a table leg
// and the stretcher that ends in it) such a tet can span the air of the
// corner with its centroid just inside the curved face, by a fraction of its
// sagitta; its exposed faces then fail the boundary check. These tets go,
// and those they uncover are tried in turn, as rule 5 peels. Only a mesh
// that failed the check is peeled, so a mesh that passes is not changed.
// `neighbours`: those of mesh.tets, before and after.
std::size_t peelFaultyBoundaryTets(const Domain& domain, const SizingField& sizing, TetMesh& mesh,
                                   TetNeighbours& neighbours, const MeshOptions& options) {
  auto allBoundary = [&mesh](const Tet& t) {
    return isBoundary(mesh.nodeKind[t[0]]) && isBoundary(mesh.nodeKind[t[1]]) && isBoundary(mesh.nodeKind[t[2]]) &&
           isBoundary(mesh.nodeKind[t[3]]);
  };
  std::size_t peeled = 0;
  for (int round = 0; round < kPeelRounds; ++round) {
    BoundarySearch search(domain, sizing.spacing());
    std::vector<bool> keep(mesh.tets.size(), true);
    std::vector<Tet> kept;
    for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
      const Tet& t = mesh.tets[i];
      if (allBoundary(t))
        for (int k = 0; k < 4 && keep[i]; ++k)
          keep[i] = neighbours[i][k] != kNoNeighbour || !boundaryFault(domain.boundary(), search, mesh.points, tetFace(t, k), sizing, options);
      if (keep[i]) kept.push_back(t);
    }
    if (kept.size() == mesh.tets.size()) break;
    peeled += mesh.tets.size() - kept.size();
    neighbours = keptNeighbours(neighbours, keep);
    mesh.tets = std::move(kept);
  }
  return peeled;
}

// A boundary triangle with the model's material in front of it: a crack
// between tets that do not meet, which the distance and normal of
// checkBoundary let pass where it lies along a face of the model.
bool materialInFront(const Domain& domain, const std::vector<Vec3>& points, const std::vector<Triangle>& faces,
                     double spacing) {
  for (const Triangle& f : faces) {
    Vec3 n = cross(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
    if (!(norm(n) > 0)) return true;
    if (domain.inside(centroidOf(points, f) + (kCrackProbe * spacing / norm(n)) * n)) return true;
  }
  return false;
}

// Keeps the points the tets use, renumbered in order.
void dropUnusedPoints(TetMesh& mesh) {
  std::vector<std::uint32_t> index(mesh.points.size(), UINT32_MAX);
  for (const Tet& t : mesh.tets)
    for (std::uint32_t v : t) index[v] = 0;
  std::vector<Vec3> points;
  std::vector<NodeKind> kinds;
  std::vector<bool> fixed;
  std::vector<std::uint32_t> entities;
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (index[i] == UINT32_MAX) continue;
    index[i] = static_cast<std::uint32_t>(points.size());
    points.push_back(mesh.points[i]);
    kinds.push_back(mesh.nodeKind[i]);
    fixed.push_back(mesh.nodeFixed[i]);
    entities.push_back(mesh.nodeEntity[i]);
  }
  for (Tet& t : mesh.tets)
    for (std::uint32_t& v : t) v = index[v];
  for (Triangle& f : mesh.boundaryTriangles)
    for (std::uint32_t& v : f) v = index[v];
  mesh.points = std::move(points);
  mesh.nodeKind = std::move(kinds);
  mesh.nodeFixed = std::move(fixed);
  mesh.nodeEntity = std::move(entities);
}

// The design face of a boundary triangle: that of two of its nodes when
// they lie on one face (nodes stay on their face), else the face nearest to
// its centroid. One face node is not enough: a triangle between a model
// edge and a face node beside it may lie on the neighbouring face.
std::uint32_t faceOfTriangle(BoundarySearch& search, const TetMesh& mesh, const Triangle& f) {
  for (int i = 0; i < 3; ++i) {
    std::uint32_t u = f[i], v = f[(i + 1) % 3];
    if (mesh.nodeKind[u] == NodeKind::Face && mesh.nodeKind[v] == NodeKind::Face &&
        mesh.nodeEntity[u] == mesh.nodeEntity[v])
      return mesh.nodeEntity[u];
  }
  return search.closest(centroidOf(mesh.points, f)).face;
}

// Per tet its feature, per boundary triangle (mesh.boundaryTriangles) its
// design face, per design face its names.
void assignAttributes(const Domain& domain, double spacing, TetMesh& mesh) {
  for (const Tet& t : mesh.tets) {
    Vec3 c = 0.25 * (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]] + mesh.points[t[3]]);
    mesh.tetFeature.push_back(domain.subdomainAt(c).v);
  }
  for (const SubdomainExtent& f : domain.subdomains()) mesh.featureNames.push_back(f.name);
  BoundarySearch search(domain, spacing);
  for (const Triangle& f : mesh.boundaryTriangles) mesh.triangleFace.push_back(faceOfTriangle(search, mesh, f));
  mesh.faceCount = domain.boundary().faceCount;
  mesh.faceNames = domain.boundary().faceNames;
}

// Boundary nodes move on their face (staying on it) or along their model edge.
Placement onItsEntity(const Domain& domain, const TetMesh& mesh, double spacing) {
  // A face node's trials lie within a fraction of an edge of each other:
  // their closest boundary points are searched among the few triangles near
  // the node's first trial. Kept per node that has trials (a remesh moves
  // few of the mesh's nodes).
  std::unordered_map<std::uint32_t, BoundarySearch> searches;
  return [&domain, &mesh, spacing, searches](std::uint32_t v, const Vec3& candidate) mutable -> std::optional<Vec3> {
    switch (mesh.nodeKind[v]) {
      case NodeKind::Interior: return candidate;
      case NodeKind::Edge: return domain.closestOnCurve(mesh.nodeEntity[v], candidate);
      case NodeKind::Face: {
        BoundaryPoint b = searches.try_emplace(v, domain, 0.5 * spacing).first->second.closest(candidate);
        if (b.face != mesh.nodeEntity[v]) return std::nullopt;
        return b.point;
      }
      case NodeKind::Corner: return std::nullopt;
    }
    return std::nullopt;
  };
}

bool fail(MeshResult& result, MeshFailure failure) {
  result.failure = std::move(failure);
  return false;
}

}  // namespace

std::optional<std::size_t> nodeTarget(const MeshOptions& options, MeshResult& result) {
  MeshStats& stats = result.stats;
  if (options.size && !(*options.size > 0)) {
    fail(result, {.code = MeshError::SizeNotPositive, .message = "the mesh size must be positive"});
    return std::nullopt;
  }
  double count = options.size ? nodeCountFor(stats.modelVolume, *options.size) : options.vtm.nodes;
  if (!(count <= static_cast<double>(kMaxNodes))) {
    std::string asked = options.size ? "the mesh size " + formatNumber(*options.size, 3) + " asks" : "the mesh asks";
    fail(result, {.code = MeshError::TooManyNodes,
                  .message = asked + " for about " + countInWords(count) + " nodes, more than " +
                             countInWords(static_cast<double>(kMaxNodes))});
    return std::nullopt;
  }
  std::size_t nodes = static_cast<std::size_t>(std::llround(count));
  return nodes;
}

std::optional<MeshDomain> domainStage(const DomainSource& solid, std::size_t nodes, const MeshOptions& options,
                                      MeshResult& result, StageTimer& timer) {
  MeshStats& stats = result.stats;
  stats.requestedNodes = nodes;
  auto boundary = solid.boundary(stats.spacing);
  if (!boundary.boundary)
    return fail(result, {.code = MeshError::BoundaryNotTriangulated, .message = boundary.error}), std::nullopt;
  timer.done(Stage::Boundary, boundary.boundary->triangles.size(), "triangles");
  const Subdomains& features = solid.subdomains();
  SubdomainQuery material(features, kMaterialTolerance * stats.spacing);
  if (auto problem = cuspCorner(*boundary.boundary, options, material, features))
    return fail(result, std::move(*problem)), std::nullopt;
  // Uniform sizing fails a loop too fine for it before the domain is built.
  SizingField uniform(stats.spacing);
  if (!options.vtm.graded)
    if (auto problem = tooFine(*boundary.boundary, uniform, stats.modelVolume, nodes, material, features))
      return fail(result, std::move(*problem)), std::nullopt;
  if (std::size_t corners = boundary.boundary->corners.size(); nodes <= corners)
    return fail(result, {.code = MeshError::FewerNodesThanCorners,
                         .message = "the model is too fine for " + std::to_string(nodes) + " nodes: it has " +
                                    std::to_string(corners) + " corners",
                         .nodes = 10 * corners}),
           std::nullopt;

  DomainOptions sampling{stats.spacing, options.vtm.samplesPerBoundaryNode, {}};
  auto made = makeDomain(std::move(*boundary.boundary), features, sampling);
  if (!made.domain) return fail(result, std::move(*made.failure)), std::nullopt;
  MeshDomain m{std::move(*made.domain), uniform, std::nullopt, nodes};
  if (options.vtm.graded) {
    m.sizing = SizingField(m.domain, stats.spacing, options.localSizes);
    if (auto problem = tooFine(m.domain.boundary(), m.sizing, stats.modelVolume, nodes, material, features))
      return fail(result, std::move(*problem)), std::nullopt;
  }
  if (!m.sizing.uniform()) {
    sampling.localSpacing = [&sizing = m.sizing](const Vec3& p) { return sizing(p); };
    m.domain = m.domain.resampled(sampling);
    m.cells = gradedCells(m.domain, m.sizing);
    double count = static_cast<double>(m.domain.corners().size()) + m.cells->total;
    if (!(count <= static_cast<double>(kMaxNodes)))
      return fail(result, {.code = MeshError::TooManyNodes,
                           .message = "the geometry asks for about " + countInWords(count) + " nodes, more than " +
                                      countInWords(static_cast<double>(kMaxNodes))}),
             std::nullopt;
    m.nodes = std::max(nodes, static_cast<std::size_t>(std::llround(count)));
    stats.refinements = m.sizing.refinements();
  }
  stats.uniformNodes = nodes;
  stats.requestedNodes = m.nodes;
  stats.faceSamples = m.domain.faceSamples().size();
  stats.edgeSamples = m.domain.edgeSamples().size();
  stats.corners = m.domain.corners().size();
  timer.done(Stage::Domain, m.domain.controlTets(), "control tets");
  return m;
}

namespace {

TetMesh meshOfNodes(const std::vector<Node>& nodes) {
  TetMesh mesh;
  for (const Node& n : nodes) {
    mesh.points.push_back(n.p);
    mesh.nodeKind.push_back(n.kind);
    mesh.nodeFixed.push_back(n.fixed);
    mesh.nodeEntity.push_back(n.entity);
  }
  return mesh;
}

std::vector<bool> boundaryNodes(const TetMesh& mesh) {
  std::vector<bool> boundary;
  for (NodeKind k : mesh.nodeKind) boundary.push_back(isBoundary(k));
  return boundary;
}

// A failure after the optimisation: more nodes may resolve it.
MeshFailure withMoreNodes(MeshFailure failure, const MeshStats& stats) {
  failure.nodes = 2 * stats.requestedNodes;
  return failure;
}

// Thesis 4.5 on `tets`, the whole mesh or a region of it: flips for the
// worst, then small moves of the free interior nodes of the bad tets, then
// flips again. Only nodes in `inner` (whose every tet is in `tets`) move.
// Fixed nodes (the copied ones when remeshing) move only in a tet below
// the first move target: the flips made in the mesh they were copied from
// are not in their Delaunay connectivity. Corners never move.
// `neighbours`: empty or those of `tets`; on return those of the improved tets.
void improve(const Domain& domain, TetMesh& mesh, std::vector<Tet>& tets, const std::vector<bool>& inner,
             const MeshOptions& options, MeshStats& stats, TetNeighbours& neighbours) {
  stats.flips = improveByFlips(mesh.points, tets, neighbours, options.flips);
  std::vector<bool> movable(mesh.points.size(), false);
  for (const Tet& t : tets) {
    const auto& p = mesh.points;
    bool bad = volumeLengthRatio(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < options.moves.target;
    for (std::uint32_t v : t) movable[v] = movable[v] || bad;
  }
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    movable[i] = inner[i] && (movable[i] || !mesh.nodeFixed[i]) && mesh.nodeKind[i] != NodeKind::Corner;
  stats.moves = improveByMoves(mesh.points, tets, movable, onItsEntity(domain, mesh, stats.spacing), options.moves);
  FlipStats again = improveByFlips(mesh.points, tets, neighbours, options.flips);  // the moves keep the connectivity
  stats.flips.flips23 += again.flips23;
  stats.flips.flips32 += again.flips32;
  stats.flips.after = again.after;
}

void finishMesh(const Domain& domain, TetMesh mesh, MeshResult& result, StageTimer& timer) {
  assignAttributes(domain, result.stats.spacing, mesh);
  mesh.spacing = result.stats.spacing;
  result.quality = qualityOf(mesh.points, mesh.tets);
  timer.done(Stage::Attributes, mesh.boundaryTriangles.size(), "boundary triangles");
  result.mesh = std::move(mesh);
}

}  // namespace

bool finishStages(const MeshDomain& meshDomain, const OptimisedNodes& optimised, const MeshOptions& options,
                  MeshResult& result, StageTimer& timer) {
  const Domain& domain = meshDomain.domain;
  const SizingField& sizing = meshDomain.sizing;
  MeshStats& stats = result.stats;
  TetMesh mesh = meshOfNodes(optimised.nodes);
  DelaunayTets delaunay = delaunayTets(mesh.points);
  Extraction extraction = extractMesh(mesh.points, boundaryNodes(mesh), delaunay.tets, delaunay.neighbours,
                                      [&domain](const Vec3& p) { return domain.inside(p); }, options.extraction);
  stats.extraction = extraction.stats;
  for (std::size_t i = 0; i < delaunay.tets.size(); ++i)
    if (extraction.kept[i]) mesh.tets.push_back(delaunay.tets[i]);
  TetNeighbours neighbours = keptNeighbours(delaunay.neighbours, extraction.kept);
  dropUnusedPoints(mesh);
  timer.done(Stage::Extract, mesh.tets.size(), "tets");

  if (mesh.tets.empty())
    return fail(result, withMoreNodes({.code = MeshError::NoElementInside,
                                       .message = "no element was left inside the model"},
                                      stats));
  if (auto problem = checkBoundary(domain, sizing, mesh.points, boundaryFaces(mesh.tets, neighbours), options)) {
    stats.extraction.faultPeeled = peelFaultyBoundaryTets(domain, sizing, mesh, neighbours, options);
    dropUnusedPoints(mesh);
    problem = checkBoundary(domain, sizing, mesh.points, boundaryFaces(mesh.tets, neighbours), options);
    if (problem) return fail(result, withMoreNodes(std::move(*problem), stats));
  }
  timer.done(Stage::Check, stats.extraction.faultPeeled, "tets peeled where the boundary check failed");

  improve(domain, mesh, mesh.tets, std::vector<bool>(mesh.points.size(), true), options, stats, neighbours);
  mesh.boundaryTriangles = boundaryFaces(mesh.tets, neighbours);
  timer.done(Stage::Improve, stats.flips.flips23 + stats.flips.flips32 + stats.moves.moved + stats.moves.smoothed,
               "flips and moves");
  mesh.localSizes = localSizesOf(options);
  finishMesh(domain, std::move(mesh), result, timer);
  return true;
}

bool finishSplicedStages(const MeshDomain& meshDomain, const OptimisedNodes& optimised,
                         const ReusedConnectivity& reused, const MeshOptions& options, RemeshResult& result,
                         StageTimer& timer) {
  const Domain& domain = meshDomain.domain;
  MeshStats& stats = result.stats;
  TetMesh mesh = meshOfNodes(optimised.nodes);
  std::vector<bool> boundaryNode = boundaryNodes(mesh);
  // The nodes in a grid, for the splice's question whether a tet beyond its
  // core is one of the triangulation of all nodes: built when first asked.
  std::optional<NodeGrid> grid;
  auto delaunay = [&](const Tet& t) {
    if (!grid) grid.emplace(optimised.nodes, stats.spacing);
    const auto& p = mesh.points;
    Vec3 centre = circumcentre(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    double radius = distance(centre, p[t[0]]);
    return !grid->any(centre, radius * (1 + 1e-9), [&](std::uint32_t i) {
      return std::find(t.begin(), t.end(), i) == t.end() &&
             inOrOnCircumsphere(p[t[0]], p[t[1]], p[t[2]], p[t[3]], p[i]);
    });
  };
  std::optional<Splice> spliced;
  std::size_t layers = 0;
  for (const SpliceZone& z : kSpliceZones) {
    layers = z.zone;
    std::vector<bool> zone, core;
    for (std::size_t l : reused.layers(z.zone)) {
      zone.push_back(l <= z.zone);
      core.push_back(l <= z.core);
    }
    spliced = spliceConnectivity({mesh.points, boundaryNode, reused.previous.tets, reused.mapped,
                                  reused.previous.points.size(), reused.previousOf,
                                  reused.previous.boundaryTriangles, zone, core,
                                  [&domain](const Vec3& p) { return domain.inside(p); }, delaunay,
                                  options.extraction});
    if (spliced) break;
  }
  if (!spliced) {
    timer.done(Stage::Splice, 0, "the zone was too small: the whole mesh is extracted");
    return finishStages(meshDomain, optimised, options, result, timer);
  }
  stats.extraction = spliced->extraction;
  result.remesh.spliced = true;
  result.remesh.keptTets = spliced->keptCount;
  mesh.tets = std::move(spliced->tets);
  mesh.boundaryTriangles = std::move(spliced->boundary);
  dropUnusedPoints(mesh);
  timer.done(Stage::Splice, spliced->replaced, "previous tets replaced, in a zone of " + std::to_string(layers) + " layers");

  std::vector<Triangle> changed;
  for (std::size_t i = 0; i < mesh.boundaryTriangles.size(); ++i)
    if (spliced->zoneBoundary[i]) changed.push_back(mesh.boundaryTriangles[i]);
  if (checkBoundary(domain, meshDomain.sizing, mesh.points, changed, options) ||
      materialInFront(domain, mesh.points, changed, stats.spacing)) {
    // The whole mesh's extraction and check decide, and name the failure.
    timer.done(Stage::Check, changed.size(), "boundary triangles near the change: one failed");
    return finishStages(meshDomain, optimised, options, result, timer);
  }
  timer.done(Stage::Check, changed.size(), "boundary triangles near the change");

  // The region improved: the new tets and the kept ones that share a node
  // with them, so that every node of a new tet has all its tets in it.
  std::vector<bool> inner(mesh.points.size(), false);
  for (std::size_t i = spliced->keptCount; i < mesh.tets.size(); ++i)
    for (std::uint32_t v : mesh.tets[i]) inner[v] = true;
  // The rest stay in place, in their order, ahead of the region.
  std::vector<Tet> region;
  std::size_t rest = 0;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const Tet& t = mesh.tets[i];
    bool near = i >= spliced->keptCount || inner[t[0]] || inner[t[1]] || inner[t[2]] || inner[t[3]];
    if (near) region.push_back(t);
    else mesh.tets[rest++] = t;
  }
  mesh.tets.resize(rest);
  TetNeighbours regionNeighbours;
  improve(domain, mesh, region, inner, options, stats, regionNeighbours);
  mesh.tets.insert(mesh.tets.end(), region.begin(), region.end());
  timer.done(Stage::Improve, stats.flips.flips23 + stats.flips.flips32 + stats.moves.moved + stats.moves.smoothed,
               "flips and moves");
  mesh.localSizes = localSizesOf(options);
  finishMesh(domain, std::move(mesh), result, timer);
  return true;
}

MeshResult meshSolid(const DomainSource& solid, const MeshOptions& options, const ProgressFn& progress) {
  MeshResult result;
  MeshStats& stats = result.stats;
  StageTimer timer(stats);
  if (solid.empty())
    return fail(result, {.code = MeshError::NoMaterial, .message = "the design has no material to mesh"}), result;
  stats.modelVolume = solid.volume();
  auto nodes = nodeTarget(options, result);
  if (!nodes) return result;
  stats.spacing = options.size ? *options.size : nodeSpacing(stats.modelVolume, *nodes);
  auto domain = domainStage(solid, *nodes, options, result, timer);
  if (!domain) return result;
  meshOnDomain(*domain, options, progress, result, timer);
  stats.seconds = timer.total();
  return result;
}

void meshOnDomain(const MeshDomain& m, const MeshOptions& options, const ProgressFn& progress, MeshResult& result,
                  StageTimer& timer) {
  VtmOptions vtm = options.vtm;
  vtm.nodes = m.nodes;
  std::vector<Node> initial = m.cells ? distributeNodes(m.domain, vtm, m.sizing, *m.cells) : distributeNodes(m.domain, vtm);
  timer.done(Stage::Distribute, initial.size(), "nodes");

  OptimisedNodes optimised = optimiseNodes(m.domain, std::move(initial), vtm, m.sizing, progress);
  result.stats.iterations = optimised.iterations;
  result.stats.splits = optimised.splits;
  timer.done(Stage::Optimise, optimised.nodes.size(), "nodes");

  finishStages(m, optimised, options, result, timer);
}

}  // namespace featc::mesh
