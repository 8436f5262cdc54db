// What a caller of the mesher chooses, each option with its unit and
// default: the VTM loop's, the extraction's, the improvement's, and the
// mixed mesher's of an analysis view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "mesh/types.hpp"

namespace featc::mesh {

struct VtmOptions {
  std::size_t nodes = 15000;   // target node count, corners included
  int iterations = 10;         // optimisation sweeps (thesis 4.1)
  // Iterations (1-based) in which a node pulled by samples of several model
  // edges is split (thesis 4.3); each is followed by iterations without.
  std::vector<int> splitIterations{1, 3, 5};
  double samplesPerBoundaryNode = 10;  // boundary samples per boundary node
  std::uint32_t seed = 1;              // same seed, same mesh
  // Graded sizing (thesis 4.1), the default: the node spacing follows a
  // sizing field μ ≤ h from the geometry (walls and gaps thinner than h,
  // holes and rods; mesh/detail/sizing.hpp), and the node count is the
  // field's. When false μ = h everywhere (uniform sizing).
  bool graded = true;
};

struct ExtractionOptions {
  double cleanupQuality = 1e-1;  // rule 4: all-boundary tets below this q are peeling candidates
  double flatQuality = 1e-4;     // rule 5: a candidate with one boundary face goes below this q
  // Rule 6: an all-boundary tet below slabQuality whose faces on the
  // boundary (two or more) face within slabAngle degrees of one another is a
  // slab lying on a curved face; the worst go while their volume stays within
  // slabVolume of the mesh's (decision 0036).
  double slabQuality = 0.3;
  double slabAngle = 30;
  double slabVolume = 2e-4;
};

struct FlipOptions {
  double target = 0.1;  // tets below this volume-length ratio are improved
  int maxPasses = 8;    // passes over the tets below target
};

struct MoveOptions {
  double target = 0.3;      // first the movable nodes of tets below this q, for the ring's worst q
  double meanTarget = 0.7;  // then those of tets below this q, keeping the ring's mean q
  int passes = 3;
  int trials = 24;      // candidate positions per node and pass
  // Then eq. 4.1 for every movable node, kept when it raises the mean q of
  // the node's ring and keeps its worst q at least min(worst before, floor).
  int smoothPasses = 2;
  double smoothFloor = 0.6;
};

struct MeshOptions {
  VtmOptions vtm;
  std::optional<double> size;  // node spacing h, model units; replaces vtm.nodes when set
  // Finer spacings on named faces (the script's `mesh size S near F` and
  // `on F.E`); graded sizing only.
  std::vector<LocalSize> localSizes;
  ExtractionOptions extraction;
  // Flips for every tet below 0.7, not only the worst below 0.1: each still
  // must raise the worst q of the tets it replaces (docs/decisions/0003).
  FlipOptions flips{0.7};
  MoveOptions moves;
  // Boundary check (thesis 4.4): a boundary triangle of the mesh whose
  // centroid lies farther than boundaryDistance·h from the model boundary, or
  // whose normal deviates more than boundaryAngle degrees from the model's
  // there, means the boundary was not recovered.
  double boundaryDistance = 0.3;
  double boundaryAngle = 60;
  // A design face whose angle at a model corner is below this many degrees
  // (a cusp) is refused before meshing.
  double minFaceAngle = 12;
};

struct MixedMeshOptions {
  std::optional<double> size;  // element size h, model units; replaces `nodes` when set
  std::size_t nodes = 15000;   // target node count (plates and beams)
  int iterations = 10;         // ODT sweeps of each plate face's interior nodes
  std::uint32_t seed = 1;      // jitter of the initial lattice: same seed, same mesh
};

}  // namespace featc::mesh
