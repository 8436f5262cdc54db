// Mesh writers, each carrying the script's names (docs/mesh.md): Gmsh MSH
// 4.1 (a physical group per feature, and the boundary triangles in one per
// name of their design face: `base.top`), VTK XML .vtu (cells of every kind
// and the boundary triangles, cell data feature, face and quality, field
// data naming features and faces), Medit .mesh with a sidecar .names (Medit
// has no names); and the quality report as an SVG plot. Every file is
// written beside its target and renamed into place, so an interrupted run
// never leaves half a file.
#pragma once

#include <optional>
#include <string>

#include "mesh/mesher.hpp"
#include "mesh/quality.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

enum class MeshFormat { Msh, Vtu, Medit };
// The format a path asks for by its extension (.msh, .vtu, .mesh).
std::optional<MeshFormat> meshFormatFor(const std::string& path);

// An error message on failure.
std::optional<std::string> writeMesh(const TetMesh& mesh, const std::string& path, MeshFormat format);
std::optional<std::string> writeMesh(const MixedMesh& mesh, const std::string& path, MeshFormat format);
std::optional<std::string> writeQualitySvg(const QualityReport& quality, const std::string& title,
                                           const std::string& path);

}  // namespace featc::mesh
