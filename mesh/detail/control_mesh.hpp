// Private to mesh/: the control mesh (thesis 4.1), TetGen's constrained
// tetrahedralisation of the boundary triangulation, with a bucket grid for
// point-in-mesh tests. TetGen's types stay in control_mesh_tetgen.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/boundary.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

class ControlMesh {
 public:
  ControlMesh(std::vector<Vec3> points, std::vector<Tet> tets);
  bool contains(const Vec3& p) const;
  double volume() const { return volume_; }
  std::size_t tetCount() const { return tets_.size(); }

 private:
  std::size_t cellOf(const Vec3& p) const;
  bool inTet(const Tet& t, const Vec3& p) const;

  std::vector<Vec3> points_;
  std::vector<Tet> tets_;
  Box3 box_;
  std::array<std::size_t, 3> cells_{1, 1, 1};
  Vec3 cellSize_{1, 1, 1};
  std::vector<std::size_t> cellStart_;  // tets of cell c: cellTets_[cellStart_[c] .. cellStart_[c+1])
  std::vector<std::uint32_t> cellTets_;
  double volume_ = 0;
  double tolerance_ = 0;        // on signed volumes, for points on shared faces
  double lengthTolerance_ = 0;  // on coordinates, for the tet's box
};

struct ControlMeshResult {
  std::optional<ControlMesh> mesh;
  std::string error;
};

ControlMeshResult buildControlMesh(const BoundaryTriangulation& boundary);

}  // namespace featc::mesh
