// The analysis view's geometry as one BRep: plates as faces on their
// mid-surfaces, beams as edges on their mid-lines, the other features as
// solids, all fused so that junctions share their edges (non-manifold).
// Built from plain descriptions; OCCT stays in kernel/*.cpp.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"

namespace featc::kernel {

// One feature of the analysis view, in declaration order.
struct AnalysisPiece {
  enum class Dimension { Solid, Face, Edge };
  FeatureId feature;
  Dimension dimension = Dimension::Solid;
  // The geometry in the feature's local frame: a box or (for cylinder
  // shapes) a cylinder of radius local.max[0] spanning z in [min, max]; a
  // Face is flat (min == max) along exactly one local axis, a rectangle for
  // a box, a disc for a cylinder; an Edge is a segment along one local axis.
  Box3 local;
};

// Fuses the pieces in declaration order: additive pieces add their
// geometry; a subtractive piece (a hole or slot, always a Solid) cuts what
// was declared before it, so a hole crossing a plate's mid-surface becomes a
// cut-out of the plate. Then one General Fuse makes every junction shared.
// Errors name the feature whose geometry failed.
SolidResult buildAnalysisShape(const Model& model, const Placement& placement,
                               const std::vector<AnalysisPiece>& pieces);

// Topology counts, for tests and reports.
struct ShapeCounts {
  std::size_t solids = 0, faces = 0, edges = 0, vertices = 0;
  std::size_t edgesSharedByFaces = 0;  // edges bounding two or more faces
};
ShapeCounts countTopology(const Solid& shape);

}  // namespace featc::kernel
