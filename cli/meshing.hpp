// Meshing an evaluated script's design, from scratch (issue 4) or from an
// earlier mesh of an earlier version of it (issue 6): what `featc mesh` and
// the REPL's `mesh` share — the sizing flags, the mesher's options, the call
// and the summary lines.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/pipeline.hpp"
#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"

namespace featc::cli {

// What the user asked of the mesher; unset sizing falls back to the
// script's `analysis { mesh nodes n; | mesh size h; }`, then 15000 nodes.
struct MeshRequest {
  std::optional<std::size_t> nodes;
  std::optional<double> size;
  int iterations = 10;
  std::uint32_t seed = 1;
  bool graded = false;
};

// Reads the sizing flag at args[i] (--nodes N, --size H, --iterations K,
// --seed S, --graded) into `request`, advancing i past its value. False
// when args[i] is none of them; UsageError on a bad value.
bool readMeshFlag(const std::vector<std::string>& args, std::size_t& i, MeshRequest& request);

mesh::MeshOptions meshOptions(const MeshRequest& request, const views::AnalysisSettings& settings);

// What a cached mesh must have been made with to be remeshed from: the
// view, the kind of sizing, the seed and the iterations (another seed or
// iteration count asks for another mesh; the node density itself may
// change, which remeshSolid handles). `featc mesh` and the REPL's `mesh -o`
// write caches with it.
std::string cacheSettings(View view, const MeshRequest& request);

// A mesh with the model it was made from: what a remesh starts from.
struct MeshedDesign {
  kernel::Model model;
  kernel::Placement placement;
  mesh::TetMesh mesh;
};

// Meshes the design of `evaluation` (building its BRep if needed): a remesh
// from `previous` when given (thesis chapter 6), else from scratch, when
// remesh.fresh counts every node. The evaluation must be placed.
mesh::RemeshResult meshDesign(Evaluation& evaluation, const mesh::MeshOptions& options,
                              const MeshedDesign* previous, const mesh::ProgressFn& progress = {});

// The mesh of a result that has one, kept for the next remesh.
MeshedDesign keepMesh(const Evaluation& evaluation, const mesh::RemeshResult& result);

// "N nodes, M tets ... in T s", the volume and quality lines.
std::string meshSummary(const std::string& name, const mesh::MeshResult& result);
// "remeshed: R nodes reused, M moved, F new in T s", that nothing changed,
// or "meshed from scratch: WHY" (stats.full).
std::string remeshSummary(const mesh::RemeshStats& stats);

// The per-iteration progress line drawn on a terminal's standard error.
void drawProgress(const mesh::IterationStats& stats);

}  // namespace featc::cli
