// Medit .mesh (mesh/detail/element_blocks.hpp).
#include "mesh/detail/element_blocks.hpp"

namespace featc::mesh {

void writeMedit(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out) {
  out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << points.size() << "\n";
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
  for (std::size_t nodesPer : {2, 3, 4}) {
    std::size_t count = 0;
    for (const auto& b : blocks)
      if (b.nodesPer == nodesPer) count += b.elements.size();
    if (count == 0 && nodesPer == 2) continue;
    out << (nodesPer == 2 ? "Edges" : nodesPer == 3 ? "Triangles" : "Tetrahedra") << "\n" << count << "\n";
    for (const auto& b : blocks)
      if (b.nodesPer == nodesPer)
        for (std::size_t i = 0; i < b.elements.size(); ++i) {
          for (std::size_t k = 0; k < nodesPer; ++k) out << b.elements[i][k] + 1 << ' ';
          out << (*b.tags)[i] + 1 << "\n";
        }
  }
  out << "End\n";
}

}  // namespace featc::mesh
