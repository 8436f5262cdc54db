#include "cli/mesh_report.hpp"

#include <cstdio>
#include <sstream>

#include "base/number.hpp"

namespace featc::cli {

std::string meshSummary(const std::string& name, const mesh::MeshResult& r) {
  const mesh::TetMesh& tm = *r.mesh;
  const mesh::QualityReport& q = r.quality;
  std::ostringstream out;
  out.precision(4);
  out << name << ": " << tm.points.size() << " nodes, " << tm.tets.size() << " tets, " << tm.boundaryTriangles.size()
      << " boundary triangles in " << r.stats.seconds << " s\n";
  out << "volume " << q.volume << " (model " << r.stats.modelVolume << ", error "
      << 100 * (q.volume - r.stats.modelVolume) / r.stats.modelVolume << " %)\n";
  out << "quality q min " << q.qMin << ", 1st percentile " << q.qP1 << ", mean " << q.qMean << "; " << q.below01
      << " below 0.1; dihedral " << q.dihedralMin << " .. " << q.dihedralMax << " degrees\n";
  out << "stages:";
  for (const auto& s : r.stats.stages) out << " " << toString(s.stage) << " " << s.seconds << " s;";
  out << "\n";
  return out.str();
}

std::string reasonText(mesh::Refinement::Reason reason) {
  switch (reason) {
    case mesh::Refinement::Reason::Thin: return "a wall or gap thinner than the spacing";
    case mesh::Refinement::Reason::Hole: return "a hole";
    case mesh::Refinement::Reason::Rod: return "a rod";
    case mesh::Refinement::Reason::Asked: return "a local mesh size";
  }
  return "";
}

std::string faceNamesOf(const mesh::TetMesh& mesh, std::uint32_t face) {
  if (face >= mesh.faceNames.size() || mesh.faceNames[face].empty()) return "design face " + std::to_string(face);
  std::string names;
  for (const std::string& n : mesh.faceNames[face]) names += (names.empty() ? "" : ", ") + n;
  return names;
}

std::string refinementWarning(const mesh::MeshResult& r) {
  const auto& s = r.stats;
  if (s.refinements.empty() || !r.mesh || s.requestedNodes <= s.uniformNodes) return "";
  std::string text = "the sizing field asks for " + std::to_string(s.requestedNodes) + " nodes rather than the " +
                     std::to_string(s.uniformNodes) + " of a uniform spacing " + formatNumber(s.spacing, 3) + ":";
  constexpr std::size_t kNamed = 3;  // the finest faces; the rest counted
  for (std::size_t i = 0; i < std::min(kNamed, s.refinements.size()); ++i) {
    const mesh::Refinement& f = s.refinements[i];
    text += (i ? "; " : " ") + std::string("face ") + faceNamesOf(*r.mesh, f.face) + " needs a spacing of " +
            formatNumber(f.size, 3) + " (" + reasonText(f.reason) + ")";
  }
  if (s.refinements.size() > kNamed) text += "; and " + std::to_string(s.refinements.size() - kNamed) + " more faces";
  return text;
}

std::string mixedMeshSummary(const std::string& name, const mesh::MixedMeshResult& r) {
  const mesh::MixedMesh& mm = *r.mesh;
  std::ostringstream text;
  text.precision(4);
  text << name << ": " << mm.points.size() << " nodes, " << mm.tets.size() << " tets, " << mm.triangles.size()
       << " triangles, " << mm.segments.size() << " segments in " << r.stats.seconds << " s\n";
  if (!mm.triangles.empty())
    text << "triangle quality min " << r.stats.triangleQMin << ", mean " << r.stats.triangleQMean << "\n";
  return text.str();
}

std::string remeshSummary(const mesh::RemeshStats& s) {
  std::ostringstream out;
  out.precision(4);
  if (s.unchanged) {
    out << "remeshed: nothing changed, all " << s.reused << " nodes reused";
  } else if (s.fromScratch) {
    out << "meshed from scratch: " << s.whyFromScratch << ", " << s.created << " new nodes";
  } else {
    out << "remeshed: " << s.reused << " nodes reused, " << s.moved << " moved, " << s.created << " new";
    if (s.spliced) out << ", " << s.keptTets << " elements kept";
    if (s.resized) out << ", " << s.resized << " copies refilled where the local sizes changed the density";
  }
  out << " in " << s.seconds << " s\n";
  return out.str();
}

std::string hintFor(const mesh::MeshFailure& f) {
  using mesh::MeshError;
  std::string nodes = f.nodes ? std::to_string(*f.nodes) : std::string();
  switch (f.code) {
    case MeshError::TooFine:
      return "use --nodes " + nodes + " or more, or --size " + formatNumber(f.spacing.value_or(0), 3) + " or less";
    case MeshError::FewerNodesThanCorners: return "use --nodes " + nodes + " or more";
    case MeshError::NoElementInside:
    case MeshError::BoundaryNotRecovered: return f.nodes ? "try more nodes (--nodes " + nodes + ")" : f.advice;
    case MeshError::TooManyNodes: return "use a larger --size or fewer --nodes";
    case MeshError::EdgesNotDiscretised: return "mesh with another --size or --seed";
    case MeshError::OnlySolids: return "mesh it with featc mesh --view analysis";
    case MeshError::SolidsWithoutMesher: return "mesh the analysis view with featc mesh --view analysis";
    case MeshError::OmittedFeature: return "mesh the design (--view design), or make features plates or beams";
    default: return f.advice;
  }
}

std::string failureText(const mesh::MeshFailure& failure) {
  std::string hint = hintFor(failure);
  return failure.message + (hint.empty() ? "" : "\n  hint: " + hint);
}

void drawProgress(const mesh::IterationStats& s) {
  std::fprintf(stderr, "\riteration %d: %zu nodes (%zu on the boundary, %zu splits), q min %.3f mean %.3f   ",
               s.iteration, s.nodes, s.boundaryNodes, s.splits, s.qMin, s.qMean);
  std::fflush(stderr);
}

}  // namespace featc::cli
