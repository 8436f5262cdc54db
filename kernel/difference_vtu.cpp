// The difference model as a VTK XML unstructured grid, so that ParaView colours
// every cell, face, edge and vertex of every feature difference by its
// classification (the thesis coloured its Figure 5.12 by hand).
#include <cstdio>
#include <sstream>

#include "base/atomic_file.hpp"
#include "kernel/difference.hpp"

namespace featc::kernel {

namespace {

// VTK cell types.
constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;
constexpr int kVtkTriangle = 5;

struct VtuGrid {
  std::vector<Vec3> points;
  std::vector<std::uint32_t> connectivity, offsets;
  std::vector<int> types, classification, change, dimension, feature;

  // An element of `type` over `corners` (already mapped to the world).
  void add(int type, const std::vector<Vec3>& corners, Dimension d, const Classification& c,
           std::size_t featureIndex) {
    for (const Vec3& p : corners) {
      connectivity.push_back(static_cast<std::uint32_t>(points.size()));
      points.push_back(p);
    }
    offsets.push_back(static_cast<std::uint32_t>(connectivity.size()));
    types.push_back(type);
    classification.push_back(c.row());
    change.push_back(static_cast<int>(*c.change()));
    dimension.push_back(static_cast<int>(index(d)));
    feature.push_back(static_cast<int>(featureIndex));
  }
};

void addTriangles(VtuGrid& grid, const TriangleMesh& mesh, const Frame& map, Dimension d,
                  const Classification& c, std::size_t featureIndex) {
  for (const auto& t : mesh.triangles)
    grid.add(kVtkTriangle,
             {map.toWorld(mesh.points[t[0]]), map.toWorld(mesh.points[t[1]]),
              map.toWorld(mesh.points[t[2]])},
             d, c, featureIndex);
}

void addPart(VtuGrid& grid, const DifferencePart& part, const Frame& map,
             std::size_t featureIndex) {
  const CellComplex& complex = part.complex;
  ComplexMesh mesh = triangulate(complex);
  auto classified = [&](Dimension d, std::size_t i) -> const Classification* {
    const Classification& c = part.classes[index(d)][i];
    return c.change() ? &c : nullptr;
  };
  for (std::size_t cell = 0; cell < complex.count(Dimension::Cell); ++cell)
    if (auto* c = classified(Dimension::Cell, cell))
      for (std::size_t face : complex.facesOfCell(cell))
        addTriangles(grid, mesh.faces[face], map, Dimension::Cell, *c, featureIndex);
  for (std::size_t face = 0; face < complex.count(Dimension::Face); ++face)
    if (auto* c = classified(Dimension::Face, face))
      addTriangles(grid, mesh.faces[face], map, Dimension::Face, *c, featureIndex);
  for (std::size_t edge = 0; edge < complex.count(Dimension::Edge); ++edge)
    if (auto* c = classified(Dimension::Edge, edge)) {
      const auto& line = mesh.edges[edge];
      for (std::size_t k = 1; k < line.size(); ++k)
        grid.add(kVtkLine, {map.toWorld(line[k - 1]), map.toWorld(line[k])}, Dimension::Edge, *c,
                 featureIndex);
    }
  for (std::size_t v = 0; v < complex.count(Dimension::Vertex); ++v)
    if (auto* c = classified(Dimension::Vertex, v))
      grid.add(kVtkVertex, {map.toWorld(complex.vertexPoint(v))}, Dimension::Vertex, *c,
               featureIndex);
}

template <class T>
void writeArray(std::ostream& out, const char* type, const char* name, const std::vector<T>& values,
                int components = 1) {
  out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"ascii\">\n";
  for (const auto& v : values) out << v << ' ';
  out << "\n</DataArray>\n";
}

void writeGrid(std::ostream& out, const VtuGrid& grid) {
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << grid.points.size()
      << "\" NumberOfCells=\"" << grid.types.size() << "\">\n<Points>\n";
  std::vector<double> coordinates;
  for (const Vec3& p : grid.points) coordinates.insert(coordinates.end(), p.begin(), p.end());
  writeArray(out, "Float64", "points", coordinates, 3);
  out << "</Points>\n<Cells>\n";
  writeArray(out, "Int64", "connectivity", grid.connectivity);
  writeArray(out, "Int64", "offsets", grid.offsets);
  // Held as int so that the ASCII writer prints numbers, not characters.
  writeArray(out, "UInt8", "types", grid.types);
  out << "</Cells>\n<CellData Scalars=\"classification\">\n";
  writeArray(out, "Int32", "classification", grid.classification);
  writeArray(out, "Int32", "change", grid.change);
  writeArray(out, "Int32", "dimension", grid.dimension);
  writeArray(out, "Int32", "feature", grid.feature);
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

std::optional<std::string> writeDifferenceVtu(const DifferenceModel& difference,
                                              const Model& original,
                                              const Placement& originalPlacement,
                                              const Model& modified,
                                              const Placement& modifiedPlacement,
                                              const std::string& path) {
  VtuGrid grid;
  try {
    for (std::size_t i = 0; i < difference.features.size(); ++i) {
      const FeatureDifference& d = difference.features[i];
      Frame map = d.modified ? alignedToWorld(modified.feature(*d.modified),
                                              modifiedPlacement.frame(*d.modified),
                                              difference.alignment)
                             : alignedToWorld(original.feature(*d.original),
                                              originalPlacement.frame(*d.original),
                                              difference.alignment);
      for (const auto& part : d.parts) addPart(grid, part, map, i);
    }
  } catch (const GeometryError& error) {
    return "cannot triangulate the difference: " + std::string(error.what());
  }
  return writeAtomically(path, [&](std::ostream& out) { writeGrid(out, grid); });
}

}  // namespace featc::kernel
