// How the command line words the mesher's results: the summary of a mesh
// and of a remesh, a failure with its remedy as flags (--nodes, --size), and
// the VTM progress line on a terminal.
#pragma once

#include <string>

#include "mesh/failure.hpp"
#include "mesh/results.hpp"

namespace featc::cli {

// "N nodes, M tets ... in T s", the volume, quality and stage lines.
std::string meshSummary(const std::string& name, const mesh::MeshResult& result);
// Nodes and elements of an analysis view's mixed mesh, and its triangles' quality.
std::string mixedMeshSummary(const std::string& name, const mesh::MixedMeshResult& result);
// "remeshed: R nodes reused, M moved, F new in T s", that nothing changed,
// or "meshed from scratch: WHY".
std::string remeshSummary(const mesh::RemeshStats& stats);

// Where the sizing field spent more nodes than the uniform spacing would,
// and why ("the sizing field asks for N nodes rather than the M of a uniform
// spacing h: face rail_l.left needs 20 (a wall or gap 20 across), ..."), or
// empty when it spent none.
std::string refinementWarning(const mesh::MeshResult& result);
// "a wall or gap", "a hole", "a rod".
std::string reasonText(mesh::Refinement::Reason reason);
// A mesh's design face by its names, "rail_r.left, head.left".
std::string faceNamesOf(const mesh::TetMesh& mesh, std::uint32_t face);

// What the user can do about a failure, in the command line's flags or the
// mesher's advice; empty when nothing is known to help.
std::string hintFor(const mesh::MeshFailure& failure);
// The failure's message, then "  hint: ..." on its own line when there is one.
std::string failureText(const mesh::MeshFailure& failure);

// The per-iteration progress line drawn on a terminal's standard error.
void drawProgress(const mesh::IterationStats& stats);

}  // namespace featc::cli
