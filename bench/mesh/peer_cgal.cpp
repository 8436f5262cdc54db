#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <map>

#include "bench/mesh/peers.hpp"

namespace featc::bench {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Mesh_polyhedron_3<K>::type;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

PeerMesh extract(const C3t3& c3t3) {
  PeerMesh m;
  std::map<const void*, std::uint32_t> index;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    mesh::Tet t;
    for (int k = 0; k < 4; ++k) {
      auto v = c->vertex(k);
      auto [it, inserted] = index.try_emplace(&*v, static_cast<std::uint32_t>(m.points.size()));
      if (inserted) {
        const auto& p = v->point().point();
        m.points.push_back({p.x(), p.y(), p.z()});
      }
      t[k] = it->second;
    }
    if (mesh::signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0) std::swap(t[0], t[1]);
    m.tets.push_back(t);
  }
  return m;
}

}  // namespace

CgalMeshes cgalMeshes(const BoundaryTriangulation& b, double h, bool optimise) {
  std::vector<K::Point_3> points;
  for (const auto& p : b.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : b.triangles) polygons.push_back({t[0], t[1], t[2]});
  Polyhedron polyhedron;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, polyhedron);
  CgalMeshes out;
  auto start = std::chrono::steady_clock::now();
  Domain domain(polyhedron);
  domain.detect_features();
  Criteria criteria(CGAL::parameters::edge_size = h, CGAL::parameters::facet_size = h,
                    CGAL::parameters::facet_distance = h / 20, CGAL::parameters::cell_radius_edge_ratio = 2,
                    CGAL::parameters::cell_size = h);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude());
  double plainSeconds = since(start);
  out.plain = extract(c3t3);
  out.plain.seconds = plainSeconds;
  if (!optimise) return out;
  start = std::chrono::steady_clock::now();
  CGAL::odt_optimize_mesh_3(c3t3, domain);
  CGAL::perturb_mesh_3(c3t3, domain);
  CGAL::exude_mesh_3(c3t3);
  double optimiseSeconds = since(start);
  out.optimised = extract(c3t3);
  out.optimised.seconds = plainSeconds + optimiseSeconds;
  return out;
}

}  // namespace featc::bench
