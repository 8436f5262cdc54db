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

#include "mesh/detail/topology.hpp"
#include "mesh/options.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
                         const FlipOptions& options = {});
// The same, given `neighbours`: empty, or the tets'; on return the flipped
// tets', so that the caller's next flips or boundary need not pair the
// faces again.
FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets, TetNeighbours& neighbours,
                         const FlipOptions& options);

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
