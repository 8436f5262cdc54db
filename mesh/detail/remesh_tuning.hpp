// The remesher's tuning constants, in one place: each says what it decides
// and why it has its value. Lengths are fractions of the node spacing h.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace featc::mesh {

// A node this close to a feature's extent lies in it, a boundary node this
// close to the boundary lies on it: both models' boundary triangulations
// deviate from the geometry by up to 0.02h.
inline constexpr double kTolerance = 0.05;
// A copied node this close to a model corner is that corner.
inline constexpr double kSamePoint = 1e-3;
// The free set grows by one layer after these iterations (thesis 6.6).
inline constexpr std::array<int, 2> kExpansions{1, 4};
// Nodes closer than this are neighbours when the free set is marked and its
// surroundings are layered: about a Delaunay edge, without building the
// Delaunay triangulation of every node (docs/decisions/0012).
inline constexpr double kNeighbourhood = 1.25;
// Samples whose nearest node lies within kSampleLayers layers of the free
// set pull (active: layer 0; border-active: the rest, which covers the two
// expansions). The local optimisation holds the fixed nodes within
// kHaloLayers more layers than the free set has, so that the free nodes'
// one-rings and their samples' nearest nodes are those of the whole mesh.
inline constexpr std::size_t kSampleLayers = 3;
inline constexpr std::size_t kHaloLayers = 1;
// A new node this close to a copied one would crowd it: the copies hold that
// layer already (docs/decisions/0013).
inline constexpr double kFillClearance = 0.6;
// A seed on a bare face takes a copy off the boundary this close: the
// boundary node of a face that moved out by less than that
// (docs/decisions/0015).
inline constexpr double kSnap = 0.6;
// How far (of the count) a remesh's nodes may miss a mesh from scratch's
// count before matchNodeCount corrects them (docs/decisions/0015, 0020).
inline constexpr double kCountTolerance = 0.01;
// When fewer than this share of the nodes lie beyond the free set's
// expansions, the local optimisation would be a whole one from a worse
// start: the model is meshed from scratch (docs/decisions/0016).
inline constexpr double kLeastBeyond = 0.1;
// A remesh whose worst element has a lower volume-length ratio than this is
// meshed from scratch instead: meshes from scratch of our models stay
// above it (docs/decisions/0019).
inline constexpr double kLeastWorstQuality = 0.1;
// A node matchNodeCount adds lies half a spacing from a free node, and no
// nearer than this to any other.
inline constexpr double kAddClearance = 0.4;
// The index of a node matchNodeCount dropped.
inline constexpr std::uint32_t kDropped = UINT32_MAX;

}  // namespace featc::mesh
