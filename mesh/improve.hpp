// Improvement of the worst elements by flips (thesis 4.5): 2-3 flips across
// a face and 3-2 flips around an edge of degree three, each done only when it
// raises the worst volume-length ratio of the tets it replaces. The boundary
// of the mesh is never changed (both flips only rearrange inner faces).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "mesh/topology.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

struct FlipOptions {
  double target = 0.1;  // tets below this volume-length ratio are improved
  int maxPasses = 8;    // passes over the tets below target
};

struct FlipStats {
  std::size_t flips23 = 0, flips32 = 0;
  std::size_t before = 0, after = 0;  // tets below target
};

FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
                         const FlipOptions& options = {});
// The same, given `neighbours`: empty, or the tets'; on return the flipped
// tets', so that the caller's next flips or boundary need not pair the
// faces again.
FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets, TetNeighbours& neighbours,
                         const FlipOptions& options);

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

struct MoveStats {
  std::size_t moved = 0;     // accepted trial moves of the nodes of bad tets
  std::size_t smoothed = 0;  // accepted eq. 4.1 moves
};

// Where a node may go when asked to go to `candidate`: the candidate itself
// for an interior node, its projection onto the node's face or model edge for
// a boundary node, nothing when the projection leaves that face.
using Placement = std::function<std::optional<Vec3>(std::uint32_t node, const Vec3& candidate)>;

// Moves the `movable` nodes of the worst tets to the candidate position —
// small steps in deterministic pseudo-random directions, placed by `place`
// (empty: anywhere) — that most raises the worst q of the tets around the
// node; these moves never lower a ring's worst q. Then eq. 4.1 passes over
// every movable node (placed by `place`) that raise a ring's mean q and
// lower its worst q at most to options.smoothFloor. Never inverts a tet.
MoveStats improveByMoves(std::vector<Vec3>& points, const std::vector<Tet>& tets,
                         const std::vector<bool>& movable, const Placement& place,
                         const MoveOptions& options = {});

}  // namespace featc::mesh
