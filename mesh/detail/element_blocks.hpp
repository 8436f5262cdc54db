// The element blocks every mesh file is written from: per element kind
// (tets, triangles, segments) the elements in array order, each with its tag
// (a feature or a design face) and the tag's name.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "base/geometry.hpp"
#include "base/text_writer.hpp"

namespace featc::mesh {

// The elements of one kind (tets, triangles or segments) in their array
// order, each with its tag: a feature or a design face.
struct ElementBlock {
  int dimension = 3;
  std::size_t nodesPer = 4;
  std::vector<const std::uint32_t*> elements;  // each points at its node indices
  const std::vector<std::uint32_t>* tags = nullptr;  // per element
  std::function<std::string(std::uint32_t)> name;    // of a tag
};

template <std::size_t N>
inline ElementBlock blockOf(const std::vector<std::array<std::uint32_t, N>>& elements, const std::vector<std::uint32_t>& tags,
                     int dimension, std::function<std::string(std::uint32_t)> name) {
  ElementBlock b{dimension, N, {}, &tags, std::move(name)};
  for (const auto& e : elements) b.elements.push_back(e.data());
  return b;
}

// Gmsh MSH 4.1 ASCII: a Gmsh entity and physical group (tag + 1) per tag of
// each block, physical names block by block, entities by dimension, every
// node in one block of the first entity.
void writeMsh(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out);
// Medit .mesh: Edges (only when there are segments), Triangles, Tetrahedra,
// each element with ref tag + 1.
void writeMedit(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out);

}  // namespace featc::mesh
