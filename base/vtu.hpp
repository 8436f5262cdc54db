// The one VTK XML unstructured-grid writer (ASCII .vtu, which ParaView
// opens): the mesh writers, the feature difference and the solver results
// all fill a VtuGrid with named arrays and write it here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/geometry.hpp"

namespace featc {

// VTK cell types featc writes.
enum class VtkCell : std::uint8_t {
  Vertex = 1,
  Line = 3,
  Triangle = 5,
  Tetra = 10,
  Hexahedron = 12,
  Wedge = 13,
  QuadraticLine = 21,
  QuadraticTriangle = 22,
  QuadraticTetra = 24,
  QuadraticHexahedron = 25,
  QuadraticWedge = 26,
};

// A named array of point or cell data: `components` values per point (or
// cell), one point after another.
struct VtuArray {
  enum class Type { Int32, Float64 };
  std::string name;
  Type type = Type::Float64;
  int components = 1;
  std::vector<double> values;  // Int32 arrays hold whole numbers
};

// A named table of strings, written as VTK field data: what the integers of
// a cell array stand for (`feature_names[k]` names feature k).
struct VtuStrings {
  std::string name;
  std::vector<std::string> values;
};

struct VtuGrid {
  std::vector<Vec3> points;
  std::vector<std::uint32_t> connectivity;  // every cell's point indices, one cell after another
  std::vector<std::uint32_t> offsets;       // per cell: the end of its points in `connectivity`
  std::vector<VtkCell> types;               // per cell
  std::vector<VtuArray> pointData, cellData;
  std::vector<VtuStrings> fieldData;
  // The arrays ParaView colours by at first (VTK's active attributes); empty: none.
  std::string pointScalars, pointVectors, cellScalars;

  // Appends a cell over the point indices [first, last).
  template <class It>
  void addCell(VtkCell type, It first, It last) {
    connectivity.insert(connectivity.end(), first, last);
    offsets.push_back(static_cast<std::uint32_t>(connectivity.size()));
    types.push_back(type);
  }
};

// Writes `grid` to `path` through a temporary file renamed into place; an
// error message on failure.
std::optional<std::string> writeVtu(const VtuGrid& grid, const std::string& path);

}  // namespace featc
