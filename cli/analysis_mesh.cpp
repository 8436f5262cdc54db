#include "cli/analysis_mesh.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "cli/meshing.hpp"
#include "kernel/analysis_brep.hpp"
#include "mesh/mesher.hpp"

namespace featc::cli {
namespace {

bool hasOmitted(const Evaluation& e) {
  for (const auto& f : e.analysis.features)
    if (f.abstraction.kind == views::Abstraction::Omitted) return true;
  return false;
}

mesh::MixedMeshResult failure(std::string error, std::string hint = {}) {
  mesh::MixedMeshResult result;
  result.error = std::move(error);
  result.hint = std::move(hint);
  return result;
}

// Every feature a solid: VTM of the design, which is then the analysis solid.
mesh::MixedMeshResult meshSolids(Evaluation& e, const mesh::MixedMeshOptions& options) {
  if (hasOmitted(e))
    return failure("an analysis view of solids with omitted features is not meshed yet",
                   "mesh the design (--view design), or make features plates or beams");
  const kernel::Solid* design = viewShape(e, View::Design);
  if (!design) return failure("the design geometry could not be built");
  mesh::MeshOptions vtm;
  vtm.vtm.nodes = options.nodes;
  vtm.size = options.size;
  vtm.vtm.iterations = options.iterations;
  vtm.vtm.seed = options.seed;
  auto tets = mesh::meshSolid(*design, e.model, e.placement, vtm);
  mesh::MixedMeshResult result;
  result.error = tets.error;
  result.hint = tets.hint;
  result.stats.spacing = tets.stats.spacing;
  result.stats.seconds = tets.stats.seconds;
  if (tets.mesh) result.mesh = mesh::mixedMeshOf(*tets.mesh);
  return result;
}

// The geometry of an analysis view with plates or beams, and its solids
// (none when it has none) for their mesher.
struct ViewGeometry {
  std::optional<AnalysisGeometry> geometry;
  std::optional<kernel::Solid> solids;
  std::string error;
};

ViewGeometry viewGeometry(Evaluation& e) {
  ViewGeometry view;
  const kernel::Solid* shape = viewShape(e, View::Analysis);
  if (!shape) {
    view.error = "the analysis geometry could not be built";
    return view;
  }
  auto described = kernel::describeAnalysisBrep(*shape, e.model, e.placement, analysisPieces(e));
  view.error = described.error;
  view.geometry = std::move(described.geometry);
  if (view.geometry) view.solids = kernel::solidsOf(*shape);
  return view;
}

// VTM of the view's solids at the mixed mesher's h, or their remesh from
// their mesh in `previous`; none without solids.
mesh::SolidMesher solidMesher(const Evaluation& e, const ViewGeometry& view, const mesh::MixedMeshOptions& options,
                              const MeshedAnalysis* previous = nullptr) {
  if (!view.solids) return {};
  return [&e, &view, options, previous, pieces = analysisPieces(e)](double h, const mesh::TetMesh* from) {
    mesh::MeshOptions vtm;
    vtm.size = h;
    vtm.vtm.iterations = options.iterations;
    vtm.vtm.seed = options.seed;
    if (from && previous) {
      mesh::AnalysisSolids solids{previous->pieces, pieces};
      return mesh::remeshSolid(previous->model, previous->placement, *from, *view.solids, e.model, e.placement, vtm,
                               {}, &solids);
    }
    return mesh::fromScratch<mesh::RemeshResult>(mesh::meshSolid(*view.solids, e.model, e.placement, vtm));
  };
}

// An evaluation's analysis view kept with the mesh `mesher` makes of its
// geometry (given the view): what a remesh starts from. result.mesh is
// empty, result.error says why, when the geometry cannot be built.
template <class Mesher>
MeshedAnalysis keptWithGeometry(Evaluation& e, Mesher mesher) {
  MeshedAnalysis meshed{e.model, e.placement, {}, analysisPieces(e), {}};
  ViewGeometry view = viewGeometry(e);
  if (!view.geometry) {
    meshed.result.error = view.error;
    return meshed;
  }
  meshed.result = mesher(view);
  meshed.geometry = std::move(*view.geometry);
  return meshed;
}

// A mesh that no remesh made, as MeshedAnalysis holds it (no remesh counts).
mesh::MixedRemeshResult withoutRemesh(mesh::MixedMeshResult result) {
  mesh::MixedRemeshResult held;
  static_cast<mesh::MixedMeshResult&>(held) = std::move(result);
  return held;
}

}  // namespace

bool hasPlatesOrBeams(const Evaluation& e) {
  for (const auto& f : e.analysis.features)
    if (f.abstraction.kind == views::Abstraction::Plate || f.abstraction.kind == views::Abstraction::Beam)
      return true;
  return false;
}

mesh::MixedMeshOptions analysisMeshOptions(const Evaluation& e, std::optional<std::size_t> nodes,
                                           std::optional<double> size, int iterations, std::uint32_t seed) {
  mesh::MixedMeshOptions o;
  o.iterations = iterations;
  o.seed = seed;
  const auto& settings = e.abstraction.settings;
  if (nodes) {
    o.nodes = *nodes;
  } else if (size) {
    o.size = size;
  } else if (settings.meshNodes) {
    o.nodes = static_cast<std::size_t>(std::llround(*settings.meshNodes));
  } else if (settings.meshSize) {
    o.size = settings.meshSize;
  }
  return o;
}

mesh::MixedMeshResult meshAnalysis(Evaluation& e, const mesh::MixedMeshOptions& options) {
  if (!hasPlatesOrBeams(e)) return meshSolids(e, options);
  ViewGeometry view = viewGeometry(e);
  if (!view.geometry) return failure(view.error);
  return mesh::meshAnalysisView(*view.geometry, options, solidMesher(e, view, options));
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

std::optional<std::string> omittedFromSolidView(const Evaluation& e) {
  for (std::size_t i = 0; i < e.abstraction.features.size(); ++i) {
    auto kind = e.abstraction.features[i].kind;
    if (kind == views::Abstraction::Solid) continue;
    return "the analysis view of '" + e.source->path + "' is " + std::string(views::abstractionName(kind)) +
           " feature '" + e.model.features[i].name +
           "' and has no plates or beams; meshing solids with omitted features is not supported yet (use --view "
           "design)";
  }
  return std::nullopt;
}

MeshedAnalysis meshAnalysisToRemesh(Evaluation& e, const mesh::MixedMeshOptions& options) {
  return keptWithGeometry(e, [&](const ViewGeometry& view) {
    return withoutRemesh(mesh::meshAnalysisView(*view.geometry, options, solidMesher(e, view, options)));
  });
}

MeshedAnalysis keepAnalysisMesh(Evaluation& e, mesh::MixedMeshResult result) {
  return keptWithGeometry(e, [&](const ViewGeometry&) { return withoutRemesh(std::move(result)); });
}

MeshedAnalysis remeshAnalysis(Evaluation& e, const MeshedAnalysis& previous, const mesh::MixedMeshOptions& options) {
  return keptWithGeometry(e, [&](const ViewGeometry& view) {
    return mesh::remeshAnalysisView(previous.model, previous.placement, previous.geometry, previous.result,
                                    *view.geometry, e.model, e.placement, options,
                                    solidMesher(e, view, options, &previous));
  });
}

}  // namespace featc::cli
