#include "mesh/writers.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>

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

// The names a tag stands for: a feature's, a design face's, a geometry
// edge's or vertex's (empty: in no named group).
std::vector<std::string> namesOf(const std::vector<std::vector<std::string>>& table, std::uint32_t tag) {
  return tag < table.size() ? table[tag] : std::vector<std::string>{};
}

std::vector<std::string> featureGroup(const std::vector<std::string>& features, std::uint32_t f) {
  return {f < features.size() ? features[f] : "feature_" + std::to_string(f)};
}

// A mesh's blocks: its elements by feature, its solids' boundary triangles
// by design face, and (a mixed mesh) the segments along named edges and the
// nodes at named vertices.
struct MeshBlocks {
  std::vector<ElementBlock> elements;
  ElementBlock faces;
  std::vector<ElementBlock> edges, vertices;
};

MeshBlocks blocksOf(const TetMesh& mesh) {
  auto feature = [&mesh](std::uint32_t f) { return featureGroup(mesh.featureNames, f); };
  auto face = [&mesh](std::uint32_t f) { return namesOf(mesh.faceNames, f); };
  return {{blockOf(mesh.tets, mesh.tetFeature, 3, feature)},
          blockOf(mesh.boundaryTriangles, mesh.triangleFace, 2, face),
          {},
          {}};
}

MeshBlocks blocksOf(const MixedMesh& mesh) {
  auto feature = [&mesh](std::uint32_t f) { return featureGroup(mesh.featureNames, f); };
  auto face = [&mesh](std::uint32_t f) { return namesOf(mesh.faceNames, f); };
  auto edge = [&mesh](std::uint32_t e) { return namesOf(mesh.edgeNames, e); };
  auto vertex = [&mesh](std::uint32_t v) { return namesOf(mesh.vertexNames, v); };
  return {{blockOf(mesh.tets, mesh.tetFeature, 3, feature), blockOf(mesh.triangles, mesh.triangleFeature, 2, feature),
           blockOf(mesh.segments, mesh.segmentFeature, 1, feature)},
          blockOf(mesh.boundaryTriangles, mesh.boundaryFace, 2, face),
          {blockOf(mesh.edgeSegments, mesh.edgeSegmentEdge, 1, edge)},
          {blockOf(mesh.vertexNodes, mesh.vertexNodeVertex, 0, vertex)}};
}

// The blocks of `groups`, one group after another.
std::vector<ElementBlock> joinedBlocks(std::initializer_list<std::vector<ElementBlock>> groups) {
  std::vector<ElementBlock> all;
  for (const auto& group : groups) all.insert(all.end(), group.begin(), group.end());
  return all;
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
VtuGrid vtuGridOf(const Mesh& mesh, const MeshBlocks& blocks) {
  VtuGrid grid;
  grid.points = mesh.points;
  VtuArray feature{"feature", VtuArray::Type::Int32, 1, {}}, face{"face", VtuArray::Type::Int32, 1, {}},
      quality{"quality", VtuArray::Type::Float64, 1, {}};
  std::vector<std::uint32_t> boundaryFeature =
      boundaryTriangleFeatures(mesh.tets, mesh.tetFeature, mesh.boundaryTriangles);
  auto addCells = [&](const ElementBlock& b) {
    for (const std::uint32_t* e : b.elements) {
      grid.addCell(vtkCellOf(b), e, e + b.nodesPer);
      quality.values.push_back(cellQuality(mesh.points, b, e));
    }
  };
  for (const auto& b : blocks.elements) {
    addCells(b);
    for (std::uint32_t tag : *b.tags) {
      feature.values.push_back(tag);
      face.values.push_back(-1);
    }
  }
  addCells(blocks.faces);
  for (std::size_t i = 0; i < blocks.faces.tags->size(); ++i) {
    feature.values.push_back(boundaryFeature[i]);
    face.values.push_back((*blocks.faces.tags)[i]);
  }
  grid.cellData = {std::move(feature), std::move(face), std::move(quality)};
  grid.cellScalars = "quality";
  VtuStrings featureNames{"feature_names", mesh.featureNames}, faceNames{"face_names", {}};
  for (const auto& list : mesh.faceNames) faceNames.values.push_back(joined(list));
  grid.fieldData = {std::move(featureNames), std::move(faceNames)};
  return grid;
}

// The Medit file's sidecar of names: bed.mesh's is bed.names.
std::string meditNamesPath(const std::string& path) {
  return std::filesystem::path(path).replace_extension(".names").string();
}

template <class Mesh>
std::optional<std::string> writeAny(const Mesh& mesh, const std::string& path, MeshFormat format) {
  MeshBlocks blocks = blocksOf(mesh);
  if (format == MeshFormat::Vtu) return writeVtu(vtuGridOf(mesh, blocks), path);
  auto write = [&](auto writer) {
    return [&, writer](std::ostream& stream) {
      TextWriter out(stream);
      writer(out);
    };
  };
  if (format == MeshFormat::Msh) {
    auto all = joinedBlocks({blocks.elements, {blocks.faces}, blocks.edges, blocks.vertices});
    return writeAtomically(path, write([&](TextWriter& out) { writeMsh(mesh.points, all, out); }));
  }
  // Medit has no section for named points: its references stop at edges.
  auto medit = joinedBlocks({blocks.elements, {blocks.faces}, blocks.edges});
  if (auto error = writeAtomically(path, write([&](TextWriter& out) { writeMedit(mesh.points, medit, out); })))
    return error;
  return writeAtomically(meditNamesPath(path), write([&](TextWriter& out) { writeMeditNames(medit, out); }));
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
  return writeAny(mesh, path, format);
}

std::optional<std::string> writeMesh(const MixedMesh& mesh, const std::string& path, MeshFormat format) {
  return writeAny(mesh, path, format);
}

}  // namespace featc::mesh
