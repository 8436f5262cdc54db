// Why a mesh could not be made, as a value: what failed (a code), where
// (the design face or feature and a point), a message in the mesher's words
// that names them, and what would work (a node count, a node spacing, or a
// change to the model). The mesher never writes command-line flags: the
// command line words the remedy (cli/).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "base/geometry.hpp"
#include "mesh/subdomains.hpp"

namespace featc::mesh {

enum class MeshError {
  GeometryNotBuilt,       // the BRep to mesh could not be built (its diagnostics say why)
  OmittedFeature,         // an analysis view of solids that omits a feature
  NoMaterial,             // the solid is empty (everything cut away)
  SizeNotPositive,        // the size asked for is not a positive number
  NodeCountNotPositive,   // the node count asked for is zero
  TooManyNodes,           // the size asked for implies more nodes than the mesher takes
  BoundaryNotTriangulated,  // the solid's boundary could not be triangulated
  ControlMeshFailed,      // TetGen could not tetrahedralise the boundary
  CuspCorner,             // a face narrows to a cusp at a corner: no node count meshes it
  TooFine,                // a hole or rod is too small for the node spacing
  FewerNodesThanCorners,  // the node count does not cover the model's corners
  NoElementInside,        // extraction left no element inside the model
  BoundaryNotRecovered,   // the mesh does not follow a design face (thesis 4.4)
  PreviousMeshEmpty,      // a remesh was asked of a mesh without elements or nodes
  PreviousMeshNoSpacing,  // a remesh was asked of a mesh that does not record its spacing
  NothingToMesh,          // an analysis view whose every feature is omitted
  OnlySolids,             // an analysis view of solids only, given to the mixed mesher
  SolidsWithoutMesher,    // an analysis view with solids, and no mesher of them given
  BeamMeetsSolid,         // beams meeting solids are not meshed
  CurvedJunction,         // a plate meets a solid along a curved edge
  EdgesNotDiscretised,    // the edges of the analysis view could not be given nodes
  FaceEdgesCross,         // a plate face's edges cross each other
  FaceNotMeshed,          // a plate face could not be triangulated
};

// A stable kebab-case name of the code, e.g. "boundary-not-recovered".
std::string_view toString(MeshError error);

struct MeshFailure {
  MeshError code = MeshError::NoMaterial;
  std::string message;  // what failed, naming the design face or feature and where
  std::optional<std::uint32_t> face;     // the design face it concerns
  std::optional<SubdomainId> feature;    // the feature it concerns
  std::optional<Vec3> where;             // a point where it failed
  // What would work: at least this many nodes, at most this node spacing
  // (model units), or a change to the model in the mesher's words.
  std::optional<std::size_t> nodes;
  std::optional<double> spacing;
  std::string advice;
};

}  // namespace featc::mesh
