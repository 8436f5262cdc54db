#include <chrono>

#define TETLIBRARY
#include <tetgen.h>

#include "bench/mesh/peers.hpp"

namespace featc::bench {

PeerMesh tetgenMesh(const BoundaryTriangulation& b, const std::string& switches) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(b.points.size());
  in.pointlist = new REAL[3 * b.points.size()];
  for (std::size_t i = 0; i < b.points.size(); ++i)
    for (int j = 0; j < 3; ++j) in.pointlist[3 * i + j] = b.points[i][j];
  in.numberoffacets = static_cast<int>(b.triangles.size());
  in.facetlist = new tetgenio::facet[b.triangles.size()];
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    tetgenio::facet& f = in.facetlist[i];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int j = 0; j < 3; ++j) f.polygonlist[0].vertexlist[j] = static_cast<int>(b.triangles[i][j]);
  }
  PeerMesh m;
  std::vector<char> text(switches.begin(), switches.end());
  text.push_back('\0');
  auto start = std::chrono::steady_clock::now();
  try {
    tetrahedralize(text.data(), &in, &out);
  } catch (int code) {
    m.error = "tetgen failed with code " + std::to_string(code);
    return m;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int i = 0; i < out.numberofpoints; ++i)
    m.points.push_back({out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]});
  for (int i = 0; i < out.numberoftetrahedra; ++i) {
    mesh::Tet t;
    for (int j = 0; j < 4; ++j) t[j] = static_cast<std::uint32_t>(out.tetrahedronlist[4 * i + j]);
    if (mesh::signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0) std::swap(t[0], t[1]);
    m.tets.push_back(t);
  }
  return m;
}

}  // namespace featc::bench
