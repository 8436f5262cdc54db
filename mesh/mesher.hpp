// The mesher of a solid, stage by stage (thesis chapter 4): the boundary
// triangulated at the node spacing, the domain, node distribution, VTM
// optimisation, extraction, boundary check, flips and moves, attributes and
// quality. The entry point of featc_mesh for a mesh from scratch; remeshing
// is mesh/remesh.hpp, analysis views with plates and beams
// mesh/mixed_mesher.hpp.
#pragma once

#include <optional>

#include "mesh/domain.hpp"
#include "mesh/failure.hpp"
#include "mesh/options.hpp"
#include "mesh/quality.hpp"
#include "mesh/results.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// The mesh of `solid` at options.size, else at the spacing that gives about
// options.vtm.nodes nodes. Failures: NoMaterial, SizeNotPositive,
// TooManyNodes, BoundaryNotTriangulated, CuspCorner, TooFine,
// FewerNodesThanCorners, ControlMeshFailed, NoElementInside,
// BoundaryNotRecovered (mesh/failure.hpp).
MeshResult meshSolid(const DomainSource& solid, const MeshOptions& options, const ProgressFn& progress = {});

}  // namespace featc::mesh
