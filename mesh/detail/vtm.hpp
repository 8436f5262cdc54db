// Variational tetrahedral meshing (thesis 4.1 and 4.3): node distribution
// and the optimisation loop over a Delaunay triangulation of the nodes.
// Every node carries a free/fixed flag: fixed nodes never move (model
// corners here; copied nodes when remeshing, thesis 6.5).
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/detail/sizing.hpp"
#include "mesh/domain.hpp"
#include "mesh/options.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

struct Node {
  Vec3 p{0, 0, 0};
  NodeKind kind = NodeKind::Interior;
  bool fixed = false;                  // never moved by the optimisation
  std::uint32_t entity = UINT32_MAX;   // Face: design face id; Edge: curve index
};

// The node spacing h that `nodes` nodes give a uniform mesh of `volume`:
// about 5.5 regular tets of edge h per node (model units).
double nodeSpacing(double volume, std::size_t nodes);
// The inverse: nodes for spacing h; nodeCountFor without rounding, which
// stays finite (or infinite) however small h is, to be checked before it
// is taken for a count.
std::size_t nodesForSpacing(double volume, double spacing);
double nodeCountFor(double volume, double spacing);

// The spacing a of a uniform mesh of `nodes` nodes that counts its boundary:
// interior nodes take the volume per node of nodeSpacing (c·a³), a boundary
// node half of it plus its share of the surface (√3/2·a²): solves
//   nodes = V / (c·a³) + A / (√3·a²)
// (A the boundary area). Without the surface term a thin plate gets the
// spacing of a solid and its surface too many nodes: sample pulls then
// capture nearly every node of a plate two spacings thick.
double surfaceSpacing(double volume, double area, std::size_t nodes);
// The same for the domain's boundary and control volume.
double surfaceSpacing(const Domain& domain, std::size_t nodes);

// The radius of the greedy Poisson-disk seeds that distributeNodes puts on
// the boundary of a mesh of `freeNodes` free nodes (the remesher seeds the
// faces that a change left bare with the same).
double boundarySeedRadius(const Domain& domain, std::size_t freeNodes);
// The radius of the boundary seeds at each point (no more than `largest`):
// boundarySeedRadius for a uniform field; for a graded one kSeedRadius·λ·μ,
// λ the surface spacing over the field's (surfaceScale).
struct SeedRadius {
  std::function<double(const Vec3&)> at;
  double largest = 0;
};

// Interior nodes start this deep (of the seed radius) behind the boundary
// seeds, so that the seeds rather than interior nodes become boundary nodes
// (docs/decisions/0001).
constexpr double kSeedDepth = 0.8;

// The corners as fixed nodes, then options.nodes minus that many free nodes,
// for a uniform field: first seeds on the boundary (boundary samples no two
// closer than 0.85 times the spacing a mesh of that many nodes has when its
// boundary is counted), then the rest spread over a grid in serpentine order
// with spill-over, each at the deepest of a few random points around its
// cell, so that the seeds, not random nodes near the surface, become the
// boundary nodes (a thin plate keeps its middle layer).
std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options);

// A graded field's cells: a grid of h/2 over the domain's box, each cell
// split in eight while it is larger than half the field at its centre, kept
// where the centre is inside; each owes nodeCountFor(its volume, μ) nodes.
struct GradedCells {
  std::vector<Vec3> corners;
  std::vector<double> sizes;
  std::vector<double> nodes;
  double total = 0;  // the nodes the field asks for
};
GradedCells gradedCells(const Domain& domain, const SizingField& sizing);

// λ of a graded mesh of `freeNodes` free nodes: solves
//   freeNodes = total/λ³ + Σ_s ds/(√3·μ(s)²)/λ²
// (the cells' total, and what the boundary adds), as surfaceSpacing does for
// a uniform one.
double surfaceScale(const Domain& domain, const SizingField& sizing, const GradedCells& cells, double freeNodes);
// The seeds' radius for `freeNodes` free nodes; `cells` with a graded field.
SeedRadius seedRadius(const Domain& domain, const SizingField& sizing, const GradedCells* cells, std::size_t freeNodes);

// The graded distribution: the corners, Poisson-disk seeds on the boundary at
// 0.85 times the field there scaled to count the boundary (as the uniform
// one), then the cells' nodes in proportion to what each owes, `nodes` in all.
std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options, const SizingField& sizing,
                                  const GradedCells& cells);

struct OptimisedNodes {
  std::vector<Node> nodes;  // boundary nodes projected onto the boundary
  std::vector<IterationStats> iterations;
  std::size_t splits = 0;
};

// Remeshing (thesis 6.5-6.6): which boundary samples pull (the active and
// border-active ones; an empty mask: all), and a call after each of the
// iterations `expansions` lists that may free fixed nodes and add some (the
// expansion of the free set). It is given the Delaunay tets that the
// iteration's interior step built, of the nodes before that step moved them;
// the other iterations keep no tets.
struct LocalOptimisation {
  std::vector<bool> faceSamples, edgeSamples;  // per Domain::faceSamples() / edgeSamples()
  std::vector<int> expansions;
  std::function<void(std::vector<Node>& nodes, const std::vector<Tet>& delaunay)> expand;
};

// The optimisation loop: per iteration the boundary phase (face samples pull
// their nearest free node with weight ds/μ⁴, then edge samples with dl/μ³;
// corners stay), node splits in the chosen iterations, then the interior
// nodes move by equation 4.1 (each tet's circumcentre weighted by |T|/μ³ at
// its centroid). A last boundary phase, then the projection of the boundary
// nodes onto the boundary (thesis 4.3). μ is the sizing field over its
// largest spacing (1 everywhere for a uniform field).
// Only free nodes move; with `local`, only its samples pull.
OptimisedNodes optimiseNodes(const Domain& domain, std::vector<Node> nodes, const VtmOptions& options,
                             const SizingField& sizing, const ProgressFn& progress = {},
                             const LocalOptimisation& local = {});

// The boundary phase alone, once (with splits when `split`): exposed for the
// node-split test. Returns the number of splits.
std::size_t boundaryPhase(const Domain& domain, std::vector<Node>& nodes, bool split);

// The Delaunay tets of the points (CGAL), positively oriented, finite only,
// and the tet across each face as tetNeighbours gives it (kNoNeighbour on
// the hull), which the triangulation knows already.
// Coincident points: only the first is used (optimiseNodes returns none:
// of coincident nodes it keeps a fixed one).
struct DelaunayTets {
  std::vector<Tet> tets;
  std::vector<std::array<std::int64_t, 4>> neighbours;
};
DelaunayTets delaunayTets(const std::vector<Vec3>& points);

// Whether p lies inside or on the circumsphere of tet abcd (CGAL's exact
// predicate).
bool inOrOnCircumsphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p);

}  // namespace featc::mesh
