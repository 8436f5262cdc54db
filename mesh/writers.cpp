#include "mesh/writers.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <type_traits>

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

// The names each block's tags stand for: features, and for a block of
// boundary triangles design faces.
struct MeshNames {
  const std::vector<std::string>& features;
  const std::vector<std::vector<std::string>>& faces;

  std::vector<std::string> ofFeature(std::uint32_t f) const {
    return {f < features.size() ? features[f] : "feature_" + std::to_string(f)};
  }
  std::vector<std::string> ofFace(std::uint32_t face) const {
    return face < faces.size() ? faces[face] : std::vector<std::string>{};
  }
};

// The blocks of a mesh: per element kind its elements by feature, then its
// solids' boundary triangles by design face.
template <class Mesh>
std::vector<ElementBlock> blocksOf(const Mesh& mesh, const std::vector<std::uint32_t>& boundaryFace,
                                   const MeshNames& names) {
  auto feature = [&names](std::uint32_t f) { return names.ofFeature(f); };
  std::vector<ElementBlock> blocks{blockOf(mesh.tets, mesh.tetFeature, 3, feature)};
  if constexpr (std::is_same_v<Mesh, MixedMesh>) {
    blocks.push_back(blockOf(mesh.triangles, mesh.triangleFeature, 2, feature));
    blocks.push_back(blockOf(mesh.segments, mesh.segmentFeature, 1, feature));
  }
  blocks.push_back(blockOf(mesh.boundaryTriangles, boundaryFace, 2,
                           [&names](std::uint32_t face) { return names.ofFace(face); }));
  return blocks;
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

// Per boundary triangle the feature of the tet it bounds.
std::vector<std::uint32_t> boundaryTriangleFeatures(const std::vector<Tet>& tets,
                                                    const std::vector<std::uint32_t>& tetFeature,
                                                    const std::vector<Triangle>& triangles) {
  auto key = [](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::array<std::uint32_t, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> featureOf;
  for (const Triangle& t : triangles) featureOf[key(t[0], t[1], t[2])] = 0;
  for (std::size_t i = 0; i < tets.size(); ++i) {
    const Tet& t = tets[i];
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> face{};
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != skip) face[j++] = t[k];
      auto entry = featureOf.find(key(face[0], face[1], face[2]));
      if (entry != featureOf.end()) entry->second = tetFeature[i];
    }
  }
  std::vector<std::uint32_t> features;
  for (const Triangle& t : triangles) features.push_back(featureOf[key(t[0], t[1], t[2])]);
  return features;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// VTU: every block's cells in order, cell data `feature`, `face` (a
// boundary triangle's design face, -1 for other cells) and `quality`, and
// as field data the names `feature` and `face` stand for.
template <class Mesh>
VtuGrid vtuGridOf(const Mesh& mesh, const std::vector<ElementBlock>& blocks, const MeshNames& names) {
  VtuGrid grid;
  grid.points = mesh.points;
  VtuArray feature{"feature", VtuArray::Type::Int32, 1, {}}, face{"face", VtuArray::Type::Int32, 1, {}},
      quality{"quality", VtuArray::Type::Float64, 1, {}};
  std::vector<std::uint32_t> boundaryFeature =
      boundaryTriangleFeatures(mesh.tets, mesh.tetFeature, mesh.boundaryTriangles);
  for (const auto& b : blocks) {
    bool faces = &b == &blocks.back();
    for (const std::uint32_t* e : b.elements) {
      grid.addCell(vtkCellOf(b), e, e + b.nodesPer);
      quality.values.push_back(cellQuality(mesh.points, b, e));
    }
    for (std::size_t i = 0; i < b.tags->size(); ++i) {
      feature.values.push_back(faces ? boundaryFeature[i] : (*b.tags)[i]);
      face.values.push_back(faces ? static_cast<double>((*b.tags)[i]) : -1.0);
    }
  }
  grid.cellData = {std::move(feature), std::move(face), std::move(quality)};
  grid.cellScalars = "quality";
  VtuStrings featureNames{"feature_names", names.features}, faceNames{"face_names", {}};
  for (const auto& list : names.faces) faceNames.values.push_back(joined(list));
  grid.fieldData = {std::move(featureNames), std::move(faceNames)};
  return grid;
}

// The Medit file's sidecar of names: bed.mesh's is bed.names.
std::string meditNamesPath(const std::string& path) {
  return std::filesystem::path(path).replace_extension(".names").string();
}

template <class Mesh>
std::optional<std::string> writeAny(const Mesh& mesh, const std::vector<std::uint32_t>& boundaryFace,
                                    const std::string& path, MeshFormat format) {
  MeshNames names{mesh.featureNames, mesh.faceNames};
  std::vector<ElementBlock> blocks = blocksOf(mesh, boundaryFace, names);
  if (format == MeshFormat::Vtu) return writeVtu(vtuGridOf(mesh, blocks, names), path);
  auto write = [&](auto writer) {
    return [&, writer](std::ostream& stream) {
      TextWriter out(stream);
      writer(out);
    };
  };
  if (format == MeshFormat::Msh)
    return writeAtomically(path, write([&](TextWriter& out) { writeMsh(mesh.points, blocks, out); }));
  if (auto error = writeAtomically(path, write([&](TextWriter& out) { writeMedit(mesh.points, blocks, out); })))
    return error;
  return writeAtomically(meditNamesPath(path), write([&](TextWriter& out) { writeMeditNames(blocks, out); }));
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
  return writeAny(mesh, mesh.triangleFace, path, format);
}

std::optional<std::string> writeMesh(const MixedMesh& mesh, const std::string& path, MeshFormat format) {
  return writeAny(mesh, mesh.boundaryFace, path, format);
}

}  // namespace featc::mesh
