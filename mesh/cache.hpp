// The mesh cache that `featc mesh` keeps beside its output (its policy is
// session/mesh_cache.hpp, docs/session.md): the script text the mesh was
// made from, the settings it was made with, and the mesh itself, so that
// meshing an edited script again can remesh from it. A binary file with a
// magic line and a version; written through a temporary file and a rename.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <variant>

#include "mesh/mesher.hpp"
#include "mesh/mixed_mesher.hpp"

namespace featc::mesh {

// A tet mesh (the design, or an analysis view of solids), or an analysis
// view's mixed mesh with what remeshAnalysisView needs of it: the mesh, its
// stats, its edges' nodes and its solids' tet mesh (no error or hint).
using CachedMesh = std::variant<TetMesh, MixedMeshResult>;

struct MeshCache {
  std::string sourcePath;  // the script as it was named
  std::string sourceText;  // its text when it was meshed
  std::string settings;    // what must match to remesh (view, sizing), opaque here
  CachedMesh mesh;
};

// The cache file kept for an output path.
std::string meshCachePath(const std::string& output);

// An error message on failure.
std::optional<std::string> writeMeshCache(const MeshCache& cache, const std::string& path);

// The cache, or why it cannot be used (missing, another version, damaged).
std::variant<MeshCache, std::string> readMeshCache(const std::string& path);

// The cache whose bytes `in` holds, or why it cannot be used (another
// version, damaged): what the file reader reads, without the file.
std::variant<MeshCache, std::string> readMeshCache(std::istream& in);

}  // namespace featc::mesh
