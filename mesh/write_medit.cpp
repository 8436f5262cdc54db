// Medit .mesh (mesh/detail/element_blocks.hpp).
#include "mesh/detail/element_blocks.hpp"

#include <set>

namespace featc::mesh {

namespace {

const char* meditSection(std::size_t nodesPer) {
  return nodesPer == 2 ? "Edges" : nodesPer == 3 ? "Triangles" : "Tetrahedra";
}

}  // namespace

void writeMedit(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out) {
  std::vector<std::uint32_t> offset = entityOffsets(blocks);
  out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << points.size() << "\n";
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
  for (std::size_t nodesPer : {2, 3, 4}) {
    std::size_t count = 0;
    for (const auto& b : blocks)
      if (b.nodesPer == nodesPer) count += b.elements.size();
    if (count == 0 && nodesPer == 2) continue;
    out << meditSection(nodesPer) << "\n" << count << "\n";
    for (std::size_t j = 0; j < blocks.size(); ++j) {
      const auto& b = blocks[j];
      if (b.nodesPer == nodesPer)
        for (std::size_t i = 0; i < b.elements.size(); ++i) {
          for (std::size_t k = 0; k < nodesPer; ++k) out << b.elements[i][k] + 1 << ' ';
          out << offset[j] + (*b.tags)[i] + 1 << "\n";
        }
    }
  }
  out << "End\n";
}

void writeMeditNames(const std::vector<ElementBlock>& blocks, TextWriter& out) {
  out << "# section reference names: what each reference of the .mesh beside this file stands for\n";
  std::vector<std::uint32_t> offset = entityOffsets(blocks);
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    std::set<std::uint32_t> tags(blocks[j].tags->begin(), blocks[j].tags->end());
    for (std::uint32_t tag : tags) {
      out << meditSection(blocks[j].nodesPer) << ' ' << offset[j] + tag + 1;
      for (const std::string& name : blocks[j].groups(tag)) out << ' ' << name;
      out << "\n";
    }
  }
}

}  // namespace featc::mesh
