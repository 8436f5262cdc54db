// The difference model as a VTK XML unstructured grid, so that ParaView colours
// every cell, face, edge and vertex of every feature difference by its
// classification (the thesis coloured its Figure 5.12 by hand).
#include <string>
#include <vector>

#include "base/vtu.hpp"
#include "kernel/difference.hpp"

namespace featc::kernel {

namespace {

// The difference's elements with their cell data: per element its
// classification (the row of the thesis's table), change, dimension and feature.
struct DifferenceGrid {
  VtuGrid grid;
  std::vector<double> classification, change, dimension, feature;

  // An element of `type` over `corners` (already mapped to the world).
  void add(VtkCell type, const std::vector<Vec3>& corners, Dimension d, const Classification& c,
           std::size_t featureIndex) {
    std::vector<std::uint32_t> nodes;
    for (const Vec3& p : corners) {
      nodes.push_back(static_cast<std::uint32_t>(grid.points.size()));
      grid.points.push_back(p);
    }
    grid.addCell(type, nodes.begin(), nodes.end());
    classification.push_back(c.row());
    change.push_back(static_cast<int>(*c.change()));
    dimension.push_back(static_cast<int>(index(d)));
    feature.push_back(static_cast<int>(featureIndex));
  }
};

void addTriangles(DifferenceGrid& grid, const TriangleMesh& mesh, const Frame& map, Dimension d,
                  const Classification& c, std::size_t featureIndex) {
  for (const auto& t : mesh.triangles)
    grid.add(VtkCell::Triangle,
             {map.toWorld(mesh.points[t[0]]), map.toWorld(mesh.points[t[1]]),
              map.toWorld(mesh.points[t[2]])},
             d, c, featureIndex);
}

void addPart(DifferenceGrid& grid, const DifferencePart& part, const Frame& map,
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
        grid.add(VtkCell::Line, {map.toWorld(line[k - 1]), map.toWorld(line[k])}, Dimension::Edge, *c,
                 featureIndex);
    }
  for (std::size_t v = 0; v < complex.count(Dimension::Vertex); ++v)
    if (auto* c = classified(Dimension::Vertex, v))
      grid.add(VtkCell::Vertex, {map.toWorld(complex.vertexPoint(v))}, Dimension::Vertex, *c,
               featureIndex);
}

}  // namespace

std::optional<std::string> writeDifferenceVtu(const DifferenceModel& difference,
                                              const Model& original,
                                              const Placement& originalPlacement,
                                              const Model& modified,
                                              const Placement& modifiedPlacement,
                                              const std::string& path) {
  DifferenceGrid grid;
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
  auto int32 = [](std::string name, std::vector<double> values) {
    return VtuArray{std::move(name), VtuArray::Type::Int32, 1, std::move(values)};
  };
  grid.grid.cellData = {int32("classification", std::move(grid.classification)), int32("change", std::move(grid.change)),
                        int32("dimension", std::move(grid.dimension)), int32("feature", std::move(grid.feature))};
  grid.grid.cellScalars = "classification";
  return writeVtu(grid.grid, path);
}

}  // namespace featc::kernel
