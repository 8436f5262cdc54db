// Meshing an evaluated script, from scratch or by remeshing an earlier mesh
// of an earlier version of it: the one orchestration `featc mesh`, `featc
// run --mesh` and the REPL share. The design (and an analysis view of
// solids only) goes to the tet mesher; an analysis view with plates or
// beams to the mixed mesher, its solids first to the tet mesher.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/analysis_brep.hpp"
#include "mesh/mesher.hpp"
#include "mesh/mixed_mesher.hpp"
#include "mesh/remesh.hpp"
#include "session/evaluation.hpp"

namespace featc::session {

// What the user asked of the mesher; unset sizing falls back to the
// script's `analysis { mesh nodes n; | mesh size h; }`, then 15000 nodes.
struct MeshRequest {
  std::optional<std::size_t> nodes;
  std::optional<double> size;  // model units
  int iterations = 10;
  std::uint32_t seed = 1;
  bool graded = true;
};

mesh::MeshOptions meshOptions(const MeshRequest& request, const views::AnalysisSettings& settings);
mesh::MixedMeshOptions mixedMeshOptions(const MeshRequest& request, const views::AnalysisSettings& settings);

// What a cached mesh must have been made with to be remeshed from: the
// view, the kind of sizing, the seed and the iterations (another seed or
// iteration count asks for another mesh; the node density itself may
// change, which the remesher handles).
std::string cacheSettings(View view, const MeshRequest& request);

// A mesh with the model it was made from: what a remesh starts from.
struct MeshedDesign {
  kernel::Model model;
  kernel::Placement placement;
  mesh::TetMesh mesh;
};

// Meshes the design of `evaluation` (building its BRep if needed): a remesh
// from `previous` when given (thesis chapter 6), else from scratch, when
// remesh.created counts every node. The evaluation must be placed.
mesh::RemeshResult meshDesign(Evaluation& evaluation, const mesh::MeshOptions& options,
                              const MeshedDesign* previous, const mesh::ProgressFn& progress = {});

// The mesh of a result that has one, kept for the next remesh.
MeshedDesign keepMesh(const Evaluation& evaluation, const mesh::RemeshResult& result);

// Whether any feature of the analysis view is a plate or a beam.
bool hasPlatesOrBeams(const Evaluation& evaluation);

// Why an analysis view without plates or beams cannot be meshed as the
// design: it omits a feature, which the tet mesher cannot leave out yet. An
// error at the feature's declaration; nothing when it can be meshed.
std::optional<Diagnostic> omittedFromSolidView(const Evaluation& evaluation);

// The mesh of an evaluation whose analysis view is complete (no errors).
mesh::MixedMeshResult meshAnalysis(Evaluation& evaluation, const mesh::MixedMeshOptions& options);

// An analysis view with plates or beams, meshed: what a remesh starts from.
struct MeshedAnalysis {
  kernel::Model model;
  kernel::Placement placement;
  AnalysisGeometry geometry;
  std::vector<kernel::AnalysisPiece> pieces;  // the view's features as built, for its solids' remesh
  mesh::MixedRemeshResult result;             // result.mesh empty on failure, result.failure says why
};

// meshAnalysis of an evaluation whose analysis view has plates or beams,
// kept with its model and geometry for remeshAnalysis.
MeshedAnalysis meshAnalysisToRemesh(Evaluation& evaluation, const mesh::MixedMeshOptions& options);

// A mixed mesh made earlier of this evaluation's analysis view (a cache's),
// kept with its model and geometry as meshAnalysisToRemesh keeps its own;
// result.mesh is empty, result.failure says why, when the geometry cannot
// be built.
MeshedAnalysis keepAnalysisMesh(Evaluation& evaluation, mesh::MixedMeshResult result);

// The mesh of an evaluation's analysis view with plates or beams from
// `previous` (its solids remeshed from theirs), kept for the next remesh.
MeshedAnalysis remeshAnalysis(Evaluation& evaluation, const MeshedAnalysis& previous,
                              const mesh::MixedMeshOptions& options);

}  // namespace featc::session
