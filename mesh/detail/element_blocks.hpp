// The element blocks every mesh file is written from: per element kind
// (tets, triangles, segments) the elements in array order, each with its tag
// (a feature or a design face) and the names of the groups the tag is in.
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
  // The named groups a tag's elements belong to: its feature's name, or a
  // design face's names (two where faces coincide); empty for none.
  std::function<std::vector<std::string>(std::uint32_t)> groups;
};

template <std::size_t N>
inline ElementBlock blockOf(const std::vector<std::array<std::uint32_t, N>>& elements,
                            const std::vector<std::uint32_t>& tags, int dimension,
                            std::function<std::vector<std::string>(std::uint32_t)> groups) {
  ElementBlock b{dimension, N, {}, &tags, std::move(groups)};
  for (const auto& e : elements) b.elements.push_back(e.data());
  return b;
}

// Per block, the offset of its entity numbers (offset + tag + 1): a block's
// entities follow those of the blocks of its dimension before it, so that
// every entity of a dimension has a number of its own.
std::vector<std::uint32_t> entityOffsets(const std::vector<ElementBlock>& blocks);

// Gmsh MSH 4.1 ASCII: a Gmsh entity (its number) per tag of each block, in as
// many physical groups as the tag has names; physical groups numbered from 1
// in the order the blocks first name them; every node in one block of the
// first entity.
void writeMsh(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out);
// Medit .mesh: Edges (only when there are segments), Triangles, Tetrahedra,
// each element with its entity number as its reference.
void writeMedit(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out);
// The sidecar of a Medit file, which has no names: per block and reference
// ("Triangles 4") the names of its groups.
void writeMeditNames(const std::vector<ElementBlock>& blocks, TextWriter& out);

}  // namespace featc::mesh
