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

// The sizing field of graded meshing (thesis 4.1, after Alliez et al. 2005):
// at each face sample s, lfs(s) = half the distance (about the distance to
// the medial axis) to the nearest face sample of a design face that neither
// is nor touches s's face (a thin wall, a slot), or of any sample that lies
// along s's normal and faces the other way (across a hole or a curved wall),
// clamped to [hMin, hMax] = [h/3, 1.5h]; then
//   μ(x) = min(hMax, min_s (lfs(s) + K·|x − s|)),  K = 0.35,
// a K-Lipschitz extension. Model units; only ratios of μ matter to VTM.
class Sizing {
 public:
  Sizing(const Domain& domain, double spacing);
  double operator()(const Vec3& x) const;
  double hMin() const { return hMin_; }
  double hMax() const { return hMax_; }

 private:
  double hMin_ = 0, hMax_ = 0, cell_ = 0;
  static constexpr double kGradient = 0.35;
  struct Entry {
    Vec3 p;
    double lfs;
  };
  std::vector<std::vector<Entry>> buckets_;  // a grid of cell_ over the box
  std::array<std::size_t, 3> n_{};
  Vec3 origin_{0, 0, 0};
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
// Interior nodes start this deep (of the seed radius) behind the boundary
// seeds, so that the seeds rather than interior nodes become boundary nodes
// (docs/decisions/0001).
constexpr double kSeedDepth = 0.8;

// The corners as fixed nodes, then options.nodes minus that many free nodes.
// Uniform sizing: first seeds on the boundary (boundary samples no two closer
// than 0.85 times the spacing a mesh of that many nodes has when its boundary
// is counted), then the rest spread over a grid in serpentine order with
// spill-over, each at the deepest of a few random points around its cell, so
// that the seeds, not random nodes near the surface, become the boundary
// nodes (a thin plate keeps its middle layer). With options.graded no seeds,
// and a grid of 8 times as many cells, each given nodes in proportion to 1/μ³
// at its centre.
std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options);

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
// nodes move by equation 4.1. A last boundary phase, then the projection of
// the boundary nodes onto the boundary (thesis 4.3). Sizing μ = 1, or the
// Sizing field with options.graded (the interior update stays eq. 4.1 with
// μ = 1 there).
// Only free nodes move; with `local`, only its samples pull.
OptimisedNodes optimiseNodes(const Domain& domain, std::vector<Node> nodes,
                             const VtmOptions& options, const ProgressFn& progress = {},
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
