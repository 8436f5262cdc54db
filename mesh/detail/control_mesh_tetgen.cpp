#include "mesh/detail/control_mesh.hpp"

// The library interface of tetgen.h (tetrahedralize with a switch string,
// errors thrown as int) is behind this symbol.
#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <cmath>

namespace featc::mesh {

namespace {

void fillInput(const BoundaryTriangulation& boundary, tetgenio& in) {
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(boundary.points.size());
  in.pointlist = new REAL[3 * boundary.points.size()];
  for (std::size_t i = 0; i < boundary.points.size(); ++i)
    for (int j = 0; j < 3; ++j) in.pointlist[3 * i + j] = boundary.points[i][j];
  in.numberoffacets = static_cast<int>(boundary.triangles.size());
  in.facetlist = new tetgenio::facet[boundary.triangles.size()];
  in.facetmarkerlist = new int[boundary.triangles.size()];
  for (std::size_t i = 0; i < boundary.triangles.size(); ++i) {
    tetgenio::facet& f = in.facetlist[i];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int j = 0; j < 3; ++j) f.polygonlist[0].vertexlist[j] = static_cast<int>(boundary.triangles[i][j]);
    in.facetmarkerlist[i] = static_cast<int>(boundary.triangleFace[i]) + 1;
  }
}

}  // namespace

ControlMesh::ControlMesh(std::vector<Vec3> points, std::vector<Tet> tets)
    : points_(std::move(points)), tets_(std::move(tets)) {
  box_.min = box_.max = points_.empty() ? Vec3{0, 0, 0} : points_[0];
  for (const Vec3& p : points_)
    for (int j = 0; j < 3; ++j) {
      box_.min[j] = std::min(box_.min[j], p[j]);
      box_.max[j] = std::max(box_.max[j], p[j]);
    }
  for (const Tet& t : tets_) volume_ += signedVolume(points_[t[0]], points_[t[1]], points_[t[2]], points_[t[3]]);
  double diagonal = box_.diagonal();
  tolerance_ = 1e-12 * diagonal * diagonal * diagonal;
  lengthTolerance_ = 1e-9 * diagonal;
  // About one tet per cell, the cells as cubic as the box allows.
  double cell = std::cbrt(std::max(box_.size()[0], 1e-12 * diagonal) * std::max(box_.size()[1], 1e-12 * diagonal) *
                          std::max(box_.size()[2], 1e-12 * diagonal) / std::max<std::size_t>(tets_.size(), 1));
  for (int j = 0; j < 3; ++j) {
    cells_[j] = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(box_.size()[j] / cell)), 1, 1024);
    cellSize_[j] = std::max(box_.size()[j], 1e-12 * diagonal) / static_cast<double>(cells_[j]);
  }
  std::size_t count = cells_[0] * cells_[1] * cells_[2];
  std::vector<std::vector<std::uint32_t>> lists(count);
  for (std::size_t i = 0; i < tets_.size(); ++i) {
    Vec3 lo = points_[tets_[i][0]], hi = lo;
    for (std::uint32_t v : tets_[i])
      for (int j = 0; j < 3; ++j) {
        lo[j] = std::min(lo[j], points_[v][j]);
        hi[j] = std::max(hi[j], points_[v][j]);
      }
    std::array<std::size_t, 3> a{}, b{};
    for (int j = 0; j < 3; ++j) {
      a[j] = std::min(cells_[j] - 1, static_cast<std::size_t>(std::max(0.0, (lo[j] - box_.min[j]) / cellSize_[j])));
      b[j] = std::min(cells_[j] - 1, static_cast<std::size_t>(std::max(0.0, (hi[j] - box_.min[j]) / cellSize_[j])));
    }
    for (std::size_t x = a[0]; x <= b[0]; ++x)
      for (std::size_t y = a[1]; y <= b[1]; ++y)
        for (std::size_t z = a[2]; z <= b[2]; ++z)
          lists[(x * cells_[1] + y) * cells_[2] + z].push_back(static_cast<std::uint32_t>(i));
  }
  cellStart_.push_back(0);
  for (const auto& list : lists) {
    cellTets_.insert(cellTets_.end(), list.begin(), list.end());
    cellStart_.push_back(cellTets_.size());
  }
}

std::size_t ControlMesh::cellOf(const Vec3& p) const {
  std::array<std::size_t, 3> c{};
  for (int j = 0; j < 3; ++j)
    c[j] = std::min(cells_[j] - 1, static_cast<std::size_t>(std::max(0.0, (p[j] - box_.min[j]) / cellSize_[j])));
  return (c[0] * cells_[1] + c[1]) * cells_[2] + c[2];
}

bool ControlMesh::inTet(const Tet& t, const Vec3& p) const {
  const Vec3 &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]], &d = points_[t[3]];
  // The tet's box first: for a nearly degenerate tet (TetGen leaves some
  // almost flat ones along curved boundaries) every signed volume with a far
  // point is within the volume tolerance, which would make it "contain"
  // points centimetres away in the air (docs/decisions/0026).
  for (int j = 0; j < 3; ++j) {
    double lo = std::min({a[j], b[j], c[j], d[j]}), hi = std::max({a[j], b[j], c[j], d[j]});
    if (p[j] < lo - lengthTolerance_ || p[j] > hi + lengthTolerance_) return false;
  }
  return signedVolume(p, b, c, d) >= -tolerance_ && signedVolume(a, p, c, d) >= -tolerance_ &&
         signedVolume(a, b, p, d) >= -tolerance_ && signedVolume(a, b, c, p) >= -tolerance_;
}

bool ControlMesh::contains(const Vec3& p) const {
  for (int j = 0; j < 3; ++j)
    if (p[j] < box_.min[j] || p[j] > box_.max[j]) return false;
  std::size_t c = cellOf(p);
  for (std::size_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
    if (inTet(tets_[cellTets_[k]], p)) return true;
  return false;
}

ControlMeshResult buildControlMesh(const BoundaryTriangulation& boundary) {
  tetgenio in, out;
  fillInput(boundary, in);
  try {
    // p: tetrahedralise the piecewise linear boundary; Q: quiet.
    char switches[] = "pQ";
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    return {std::nullopt, "TetGen could not build the control mesh of the boundary (code " +
                              std::to_string(code) + ")"};
  }
  std::vector<Vec3> points(static_cast<std::size_t>(out.numberofpoints));
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
  std::vector<Tet> tets(static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t i = 0; i < tets.size(); ++i) {
    for (int j = 0; j < 4; ++j) tets[i][j] = static_cast<std::uint32_t>(out.tetrahedronlist[4 * i + j]);
    if (signedVolume(points[tets[i][0]], points[tets[i][1]], points[tets[i][2]], points[tets[i][3]]) < 0)
      std::swap(tets[i][0], tets[i][1]);
  }
  if (tets.empty()) return {std::nullopt, "TetGen found no volume inside the boundary"};
  return {ControlMesh(std::move(points), std::move(tets)), ""};
}

}  // namespace featc::mesh
