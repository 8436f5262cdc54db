// Gmsh MSH 4.1 (mesh/detail/element_blocks.hpp).
#include "mesh/detail/element_blocks.hpp"

#include <algorithm>
#include <map>

namespace featc::mesh {

namespace {

Box3 boxOf(const std::vector<Vec3>& points) {
  Box3 box;
  if (points.empty()) return box;
  box.min = box.max = points[0];
  for (const Vec3& p : points)
    for (int j = 0; j < 3; ++j) {
      box.min[j] = std::min(box.min[j], p[j]);
      box.max[j] = std::max(box.max[j], p[j]);
    }
  return box;
}

// Element indices grouped by tag, tags ascending.
std::map<std::uint32_t, std::vector<std::size_t>> groupBy(const std::vector<std::uint32_t>& tags) {
  std::map<std::uint32_t, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < tags.size(); ++i) groups[tags[i]].push_back(i);
  return groups;
}

int mshElementType(const ElementBlock& b) {
  return b.nodesPer == 4 ? 4 : b.nodesPer == 3 ? 2 : b.nodesPer == 2 ? 1 : 15;  // 15: a point
}

// Physical groups by dimension and name, numbered from 1 in the order the
// blocks' tags first name them.
struct PhysicalGroups {
  std::map<std::pair<int, std::string>, std::size_t> number;
  std::vector<std::pair<int, std::string>> ordered;

  std::size_t of(int dimension, const std::string& name) {
    auto [entry, added] = number.emplace(std::make_pair(dimension, name), ordered.size() + 1);
    if (added) ordered.emplace_back(dimension, name);
    return entry->second;
  }
};

}  // namespace

std::vector<std::uint32_t> entityOffsets(const std::vector<ElementBlock>& blocks) {
  std::array<std::uint32_t, 4> next{};
  std::vector<std::uint32_t> offsets;
  for (const auto& b : blocks) {
    offsets.push_back(next[b.dimension]);
    if (!b.tags->empty()) next[b.dimension] += *std::max_element(b.tags->begin(), b.tags->end()) + 1;
  }
  return offsets;
}

void writeMsh(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out) {
  std::vector<std::map<std::uint32_t, std::vector<std::size_t>>> groups;
  for (const auto& b : blocks) groups.push_back(groupBy(*b.tags));
  // Per block and tag, the physical groups of its entity.
  PhysicalGroups physical;
  std::vector<std::map<std::uint32_t, std::vector<std::size_t>>> physicalOf(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (const auto& [tag, members] : groups[i])
      for (const std::string& name : blocks[i].groups(tag))
        physicalOf[i][tag].push_back(physical.of(blocks[i].dimension, name));
  Box3 box = boxOf(points);
  std::size_t entities = 0;
  std::array<std::size_t, 4> perDimension{};
  std::vector<std::uint32_t> offset = entityOffsets(blocks);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    entities += groups[i].size();
    perDimension[blocks[i].dimension] += groups[i].size();
  }
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << physical.ordered.size() << "\n";
  for (std::size_t k = 0; k < physical.ordered.size(); ++k)
    out << physical.ordered[k].first << ' ' << k + 1 << " \"" << physical.ordered[k].second << "\"\n";
  out << "$EndPhysicalNames\n";
  out << "$Entities\n"
      << perDimension[0] << ' ' << perDimension[1] << ' ' << perDimension[2] << ' ' << perDimension[3] << "\n";
  for (int dimension = 0; dimension <= 3; ++dimension)
    for (std::size_t i = 0; i < blocks.size(); ++i)
      if (blocks[i].dimension == dimension)
        for (const auto& [tag, members] : groups[i]) {
          const auto& tags = physicalOf[i][tag];
          out << offset[i] + tag + 1 << ' ';
          if (dimension == 0) {  // a point entity: its node's coordinates
            const Vec3& p = points[blocks[i].elements[members.front()][0]];
            out << p[0] << ' ' << p[1] << ' ' << p[2];
          } else {  // its bounding box (the mesh's), no bounding entities listed
            out << box.min[0] << ' ' << box.min[1] << ' ' << box.min[2] << ' ' << box.max[0] << ' ' << box.max[1]
                << ' ' << box.max[2];
          }
          out << ' ' << tags.size();
          for (std::size_t t : tags) out << ' ' << t;
          out << (dimension == 0 ? "\n" : " 0\n");
        }
  out << "$EndEntities\n";
  std::size_t n = points.size();
  int nodeDimension = 3;
  std::uint32_t nodeEntity = 1;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (!groups[i].empty()) {
      nodeDimension = blocks[i].dimension;
      nodeEntity = offset[i] + groups[i].begin()->first + 1;
      break;
    }
  out << "$Nodes\n1 " << n << " 1 " << n << "\n" << nodeDimension << ' ' << nodeEntity << " 0 " << n << "\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << "\n";
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  out << "$EndNodes\n";
  std::size_t elements = 0;
  for (const auto& b : blocks) elements += b.elements.size();
  out << "$Elements\n" << entities << ' ' << elements << " 1 " << elements << "\n";
  std::size_t number = 1;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (const auto& [tag, members] : groups[i]) {
      out << blocks[i].dimension << ' ' << offset[i] + tag + 1 << ' ' << mshElementType(blocks[i]) << ' ' << members.size()
          << "\n";
      for (std::size_t m : members) {
        out << number++;
        for (std::size_t k = 0; k < blocks[i].nodesPer; ++k) out << ' ' << blocks[i].elements[m][k] + 1;
        out << "\n";
      }
    }
  out << "$EndElements\n";
}

}  // namespace featc::mesh
