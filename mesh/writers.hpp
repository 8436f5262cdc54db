// Mesh writers: Gmsh MSH 4.1 (a physical volume per feature, boundary
// triangles in a physical surface per design face), VTK XML .vtu (cell data
// feature and quality), Medit .mesh (refs: feature + 1, design face + 1); for
// a mixed mesh one physical group (volume, surface, curve) per feature and
// element kind, cells of every kind in the VTU, refs feature + 1; and
// the quality report as an SVG plot. Every file is written beside its target
// and renamed into place, so an interrupted run never leaves half a file.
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
