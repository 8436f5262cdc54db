#include "mesh/writers.hpp"

#include <algorithm>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "base/vtu.hpp"
#include "mesh/detail/element_blocks.hpp"
#include "mesh/quality.hpp"

namespace featc::mesh {

namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string featureName(const std::vector<std::string>& names, std::uint32_t feature) {
  return feature < names.size() ? names[feature] : "feature_" + std::to_string(feature);
}

// Tets: the volume-length ratio; triangles: triangleQuality; segments: 1.
double cellQuality(const std::vector<Vec3>& points, const ElementBlock& b, const std::uint32_t* e) {
  if (b.nodesPer == 4) return volumeLengthRatio(points[e[0]], points[e[1]], points[e[2]], points[e[3]]);
  if (b.nodesPer == 3) return triangleQuality(points[e[0]], points[e[1]], points[e[2]]);
  return 1;
}

VtkCell vtkCellOf(const ElementBlock& b) {
  return b.nodesPer == 4 ? VtkCell::Tetra : b.nodesPer == 3 ? VtkCell::Triangle : VtkCell::Line;
}

// VTU: the blocks' cells in order, cell data `feature` (the tag) and `quality`.
VtuGrid vtuGridOf(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks) {
  VtuGrid grid;
  grid.points = points;
  VtuArray feature{"feature", VtuArray::Type::Int32, 1, {}}, quality{"quality", VtuArray::Type::Float64, 1, {}};
  for (const auto& b : blocks) {
    for (const std::uint32_t* e : b.elements) {
      grid.addCell(vtkCellOf(b), e, e + b.nodesPer);
      quality.values.push_back(cellQuality(points, b, e));
    }
    for (std::uint32_t tag : *b.tags) feature.values.push_back(tag);
  }
  grid.cellData = {std::move(feature), std::move(quality)};
  grid.cellScalars = "quality";
  return grid;
}

// Medit: Edges (only when there are segments), Triangles, Tetrahedra, each

std::optional<std::string> writeBlocks(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks,
                                       const std::string& path, MeshFormat format) {
  if (format == MeshFormat::Vtu) return writeVtu(vtuGridOf(points, blocks), path);
  return writeAtomically(path, [&](std::ostream& stream) {
    TextWriter out(stream);
    if (format == MeshFormat::Msh) writeMsh(points, blocks, out);
    else writeMedit(points, blocks, out);
  });
}

}  // namespace

std::optional<MeshFormat> meshFormatFor(const std::string& path) {
  std::string extension = lowercase(std::filesystem::path(path).extension().string());
  if (extension == ".msh") return MeshFormat::Msh;
  if (extension == ".vtu") return MeshFormat::Vtu;
  if (extension == ".mesh") return MeshFormat::Medit;
  return std::nullopt;
}

std::optional<std::string> writeMesh(const TetMesh& mesh, const std::string& path, MeshFormat format) {
  auto feature = [&](std::uint32_t f) { return featureName(mesh.featureNames, f); };
  std::vector<ElementBlock> blocks{blockOf(mesh.tets, mesh.tetFeature, 3, feature)};
  // The VTU of a tet mesh holds its tets only; the others add the boundary
  // triangles by design face.
  if (format != MeshFormat::Vtu)
    blocks.push_back(blockOf(mesh.boundaryTriangles, mesh.triangleFace, 2,
                             [](std::uint32_t face) { return "face_" + std::to_string(face); }));
  return writeBlocks(mesh.points, blocks, path, format);
}

// One block per element kind, each element tagged by its feature.
std::optional<std::string> writeMesh(const MixedMesh& mesh, const std::string& path, MeshFormat format) {
  auto feature = [&](std::uint32_t f) { return featureName(mesh.featureNames, f); };
  std::vector<ElementBlock> blocks{blockOf(mesh.tets, mesh.tetFeature, 3, feature),
                                   blockOf(mesh.triangles, mesh.triangleFeature, 2, feature),
                                   blockOf(mesh.segments, mesh.segmentFeature, 1, feature)};
  return writeBlocks(mesh.points, blocks, path, format);
}

}  // namespace featc::mesh
