// VTM against its peers: TetGen -pq1.2 without and with its
// optimisation, CGAL Mesh_3 plain and with ODT + perturb + exude, on the same
// boundary triangulation, for `simple`, `tool1` (examples/pins.feat) and the
// 3D bed, at about 15,000 and 100,000 nodes. Prints a markdown table, and
// one VTM iteration against a plain CGAL Delaunay construction of its nodes.
//
//   bench_mesh [--targets 15000,100000] [--models simple,tool1,bed3d] [--no-cgal]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "bench/mesh/peers.hpp"
#include "build_info.hpp"  // generated: the commit it is built from
#include "mesh/mesher.hpp"
#include "mesh/quality.hpp"
#include "mesh/detail/vtm.hpp"
#include "session/evaluation.hpp"
#include "session/heap.hpp"
#include "session/solid_domain.hpp"

using namespace featc;

namespace {

const char* kSimple =
    "units mm;\n"
    "block base(width = 100, length = 60, height = 20);\n"
    "block top(width = 30, length = 20, height = 15);\n"
    "attach top.bottom to base.top;\n"
    "position top.left to base.left = 20;\n"
    "position top.front to base.front = 15;\n";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string scriptOf(const std::string& model) {
  if (model == "simple") return kSimple;
  if (model == "tool1") return readFile(FEATC_SOURCE_DIR "/examples/pins.feat");
  if (model == "bed3d") return readFile(FEATC_SOURCE_DIR "/examples/bed.feat");
  throw std::runtime_error("unknown model " + model);
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  return parts;
}

void row(const std::string& model, std::size_t target, const std::string& tool, const std::vector<Vec3>& points,
         const std::vector<mesh::Tet>& tets, double seconds, double modelVolume) {
  auto q = mesh::qualityOf(points, tets);
  std::printf("| %s | %zu | %s | %zu | %zu | %.2f | %.3f | %.3f | %.3f | %.1f | %.1f | %zu | %.1e |\n", model.c_str(),
              target, tool.c_str(), points.size(), tets.size(), seconds, q.qMin, q.qP1, q.qMean, q.dihedralMin,
              q.dihedralMax, q.below01, (q.volume - modelVolume) / modelVolume);
  std::fflush(stdout);
}

// Node counts within this fraction of each other count as the same.
constexpr double kSameCount = 0.05;

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  featc::session::setUpHeapForMeshing();  // as featc does
  std::vector<std::string> models{"simple", "tool1", "bed3d"};
  std::vector<std::size_t> targets{15000, 100000};
  bool cgal = true;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--targets" && i + 1 < argc) {
      targets.clear();
      for (const auto& t : split(argv[++i])) targets.push_back(std::stoul(t));
    } else if (a == "--models" && i + 1 < argc) {
      models = split(argv[++i]);
    } else if (a == "--no-cgal") {
      cgal = false;
    } else {
      std::cerr << "usage: bench_mesh [--targets 15000,100000] [--models simple,tool1,bed3d] [--no-cgal]\n";
      return 2;
    }
  }
  std::printf("bench_mesh, built from %s\n\n", kBuiltFrom);
  std::printf("| model | target | tool / config | nodes | elements | wall s | q min | q p1 | q mean | dih min | dih max "
              "| #q<0.1 | vol err |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> floors;
  for (const auto& model : models) {
    auto source = std::make_shared<const SourceFile>(SourceFile{model + ".feat", scriptOf(model)});
    auto e = session::evaluateScript(source, {.overrides = {}, .buildGeometry = true});
    if (!e.design) {
      std::cerr << model << ": the design does not build\n";
      return 1;
    }
    double volume = e.design->volume();
    double tetgenScale = 1, cgalScale = 1;  // calibrated on the first target, kept for the next
    for (std::size_t target : targets) {
      mesh::MeshOptions options;
      options.vtm.nodes = target;
      session::SolidDomain design(*e.design, session::designSubdomains(e.model, e.placement));
      auto vtm = mesh::meshSolid(design, options);
      if (!vtm.mesh) {
        std::printf("| %s | %zu | VTM | failed: %s |\n", model.c_str(), target, vtm.failure->message.c_str());
        continue;
      }
      row(model, target, "VTM 10 it.", vtm.mesh->points, vtm.mesh->tets, vtm.stats.seconds, volume);
      double iteration = 0;
      for (const auto& it : vtm.stats.iterations) iteration += it.seconds / vtm.stats.iterations.size();
      auto start = std::chrono::steady_clock::now();
      auto delaunay = mesh::delaunayTets(vtm.mesh->points);
      double floor = since(start);
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %zu | %.3f | %.3f | %.1f |", model.c_str(), vtm.mesh->points.size(),
                    iteration, floor, iteration / floor);
      floors.push_back(line);

      double h = vtm.stats.spacing;
      auto boundary = design.boundary(h);
      if (!boundary.boundary) continue;
      const auto& b = *boundary.boundary;
      // TetGen gets VTM's boundary triangles, a surface mesh at spacing h
      // (CGAL Mesh_3 remeshes the surface itself, from the fine BRepMesh one).
      BoundaryTriangulation surface;
      for (const auto& p : vtm.mesh->points) surface.points.push_back(p);
      surface.triangles = vtm.mesh->boundaryTriangles;
      double maxVolume = h * h * h / (6 * std::sqrt(2.0)) * tetgenScale;
      auto calibration = bench::tetgenMesh(surface, "pq1.2a" + std::to_string(maxVolume) + "O0Q");
      if (tetgenScale == 1 && calibration.error.empty()) {
        tetgenScale = static_cast<double>(calibration.points.size()) / static_cast<double>(target);
        maxVolume *= tetgenScale;
      }
      for (const auto& [name, extra] : std::map<std::string, std::string>{{"TetGen -pq1.2 -O0", "O0"},
                                                                            {"TetGen -pq1.2 -O9/7", "O9/7"}}) {
        auto t = bench::tetgenMesh(surface, "pq1.2a" + std::to_string(maxVolume) + extra + "Q");
        if (t.error.empty()) row(model, target, name, t.points, t.tets, t.seconds, volume);
      }
      if (!cgal) continue;
      if (cgalScale == 1) {
        auto plain = bench::cgalMeshes(b, h, false).plain;
        cgalScale = std::cbrt(static_cast<double>(plain.points.size()) / static_cast<double>(target));
      }
      auto c = bench::cgalMeshes(b, h * cgalScale, true);
      row(model, target, "CGAL Mesh_3 plain", c.plain.points, c.plain.tets, c.plain.seconds, volume);
      row(model, target, "CGAL Mesh_3 odt+perturb+exude", c.optimised.points, c.optimised.tets, c.optimised.seconds,
          volume);
      // CGAL's calibrated count misses the target: VTM again at its count,
      // for the comparison at the same node count.
      std::size_t cgalNodes = c.optimised.points.size();
      if (std::abs(static_cast<double>(cgalNodes) / static_cast<double>(target) - 1) > kSameCount) {
        options.vtm.nodes = cgalNodes;
        auto again = mesh::meshSolid(design, options);
        if (again.mesh)
          row(model, target, "VTM 10 it. at CGAL's count", again.mesh->points, again.mesh->tets, again.stats.seconds,
              volume);
      }
    }
  }
  std::printf("\n| model | nodes | VTM iteration s (mean) | CGAL Delaunay of the nodes s | ratio |\n|---|---|---|---|---|\n");
  for (const auto& line : floors) std::printf("%s\n", line.c_str());
  return 0;
}
