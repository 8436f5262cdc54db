// The analysis view's geometry as one BRep: plates as faces on their
// mid-surfaces, beams as edges on their mid-lines, the other features as
// solids, all fused so that junctions share their edges (non-manifold); and
// its description as plain data for the mixed mesher
// (base/analysis_geometry.hpp). OCCT stays in kernel/*_occt.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "base/analysis_geometry.hpp"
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
SolidResult buildAnalysisBrep(const Model& model, const Placement& placement,
                               const std::vector<AnalysisPiece>& pieces);

// Topology counts, for tests and reports.
struct ShapeCounts {
  std::size_t solids = 0, faces = 0, edges = 0, vertices = 0;
  std::size_t edgesSharedByFaces = 0;  // edges bounding two or more faces
};
ShapeCounts countTopology(const Solid& shape);

// The solids of the analysis BRep as one shape (with the junction edges of
// plates on their faces, which become model edges of its tet mesh); none when
// the shape has no solid.
std::optional<Solid> solidsOf(const Solid& analysisBrep);

// Describes the BRep `buildAnalysisBrep(model, placement, pieces)` built.
// Faces belonging to solids are left out (a solid's boundary is meshed by
// the tet mesher); every other face must lie on a plate's mid-surface and
// every free edge on a beam's mid-line.
AnalysisGeometryResult describeAnalysisBrep(const Solid& shape, const Model& model,
                                             const Placement& placement,
                                             const std::vector<AnalysisPiece>& pieces);

}  // namespace featc::kernel
