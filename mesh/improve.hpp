// Improvement of the worst elements by flips (thesis 4.5): 2-3 flips across
// a face and 3-2 flips around an edge of degree three, each done only when it
// raises the worst volume-length ratio of the tets it replaces. The boundary
// of the mesh is never changed (both flips only rearrange inner faces).
#pragma once

#include <cstddef>
#include <vector>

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

struct MoveOptions {
  double target = 0.3;  // the movable nodes of tets below this volume-length ratio are moved
  int passes = 3;
  int trials = 24;      // candidate positions per node and pass
};

struct MoveStats {
  std::size_t moved = 0;  // accepted node moves
};

// Moves the `movable` nodes of the worst tets (interior, free nodes: the
// boundary stays where VTM put it) to the candidate position — small steps
// in deterministic pseudo-random directions — that most raises the worst q
// of the tets around the node. Never lowers any ring's worst q.
MoveStats improveByMoves(std::vector<Vec3>& points, const std::vector<Tet>& tets,
                         const std::vector<bool>& movable, const MoveOptions& options = {});

}  // namespace featc::mesh
