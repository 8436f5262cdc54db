// The mesh of a script's analysis view (issue 7), shared by `featc mesh
// --view analysis` and `featc run --mesh`: plates and beams by the mixed
// mesher over the view's fused shape, its solids first by VTM at the same
// element size (the plates' junction edges on them taking the solid mesh's
// nodes); a view whose every feature stays a solid by VTM (meshSolid of the
// design), as a mixed mesh of tets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "cli/pipeline.hpp"
#include "kernel/analysis_brep.hpp"
#include "mesh/mixed_mesher.hpp"

namespace featc::cli {

// Whether any feature of the analysis view is a plate or a beam.
bool hasPlatesOrBeams(const Evaluation& evaluation);

// The mixed mesher's options: `nodes` or `size` when given, else the
// script's `analysis { mesh nodes n; }` or `mesh size h;`, else the default.
mesh::MixedMeshOptions analysisMeshOptions(const Evaluation& evaluation, std::optional<std::size_t> nodes,
                                           std::optional<double> size, int iterations, std::uint32_t seed);

// The mesh of an evaluation whose analysis view is complete (no errors).
mesh::MixedMeshResult meshAnalysis(Evaluation& evaluation, const mesh::MixedMeshOptions& options);

// The summary of a mixed mesh of `name`'s analysis view: its nodes and
// elements, the time it took, its triangles' quality.
std::string mixedMeshSummary(const std::string& name, const mesh::MixedMeshResult& result);

// Why an analysis view without plates or beams cannot be meshed as the
// design: the feature it omits (its mesher is not there yet); else nothing.
std::optional<std::string> omittedFromSolidView(const Evaluation& evaluation);

// An analysis view with plates or beams, meshed: what a remesh starts from.
struct MeshedAnalysis {
  kernel::Model model;
  kernel::Placement placement;
  AnalysisGeometry geometry;
  std::vector<kernel::AnalysisPiece> pieces;  // the view's features as built, for its solids' remesh
  mesh::MixedRemeshResult result;             // result.mesh empty on failure, result.error says why
};

// meshAnalysis of an evaluation whose analysis view has plates or beams,
// kept with its model and geometry for remeshAnalysis.
MeshedAnalysis meshAnalysisToRemesh(Evaluation& evaluation, const mesh::MixedMeshOptions& options);

// A mixed mesh made earlier of this evaluation's analysis view (a cache's),
// kept with its model and geometry as meshAnalysisToRemesh keeps its own;
// result.mesh is empty, result.error says why, when the geometry cannot be built.
MeshedAnalysis keepAnalysisMesh(Evaluation& evaluation, mesh::MixedMeshResult result);

// The mesh of an evaluation's analysis view with plates or beams from
// `previous` (mesh::remeshAnalysisView, its solids by mesh::remeshSolid),
// kept for the next remesh.
MeshedAnalysis remeshAnalysis(Evaluation& evaluation, const MeshedAnalysis& previous,
                              const mesh::MixedMeshOptions& options);

}  // namespace featc::cli
