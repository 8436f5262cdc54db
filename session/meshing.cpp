#include "session/meshing.hpp"

#include <cmath>
#include <string>

#include "session/solid_domain.hpp"

namespace featc::session {

namespace {

mesh::MeshFailure failure(mesh::MeshError code, std::string message) {
  return {.code = code, .message = std::move(message)};
}

bool hasOmitted(const Evaluation& e) {
  for (const auto& f : e.analysis.features)
    if (f.abstraction.kind == views::Abstraction::Omitted) return true;
  return false;
}

mesh::MixedMeshResult failedMixed(mesh::MeshFailure why) {
  mesh::MixedMeshResult result;
  result.failure = std::move(why);
  return result;
}

// Every feature a solid: VTM of the design, which is then the analysis solid.
mesh::MixedMeshResult meshSolids(Evaluation& e, const mesh::MixedMeshOptions& options) {
  if (hasOmitted(e))
    return failedMixed(failure(mesh::MeshError::OmittedFeature,
                               "an analysis view of solids with omitted features is not meshed yet"));
  const kernel::Solid* design = viewShape(e, View::Design);
  if (!design) return failedMixed(failure(mesh::MeshError::GeometryNotBuilt, "the design geometry could not be built"));
  mesh::MeshOptions vtm;
  vtm.vtm.nodes = options.nodes;
  vtm.size = options.size;
  vtm.vtm.iterations = options.iterations;
  vtm.vtm.seed = options.seed;
  auto tets = mesh::meshSolid(SolidDomain(*design, designSubdomains(e.model, e.placement)), vtm);
  mesh::MixedMeshResult result;
  result.failure = std::move(tets.failure);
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
  std::optional<mesh::MeshFailure> failure;
};

ViewGeometry viewGeometry(Evaluation& e) {
  ViewGeometry view;
  const kernel::Solid* brep = viewShape(e, View::Analysis);
  if (!brep) {
    view.failure = failure(mesh::MeshError::GeometryNotBuilt, "the analysis geometry could not be built");
    return view;
  }
  auto described = kernel::describeAnalysisBrep(*brep, e.model, e.placement, analysisPieces(e));
  if (!described.geometry) {
    view.failure = failure(mesh::MeshError::GeometryNotBuilt, described.error);
    return view;
  }
  view.geometry = std::move(described.geometry);
  view.solids = kernel::solidsOf(*brep);
  return view;
}

// VTM of the view's solids at the mixed mesher's h, or their remesh from
// their mesh in `previous`; none without solids. The tets take their
// features from the design's extents, as a design mesh does.
mesh::SolidMesher solidMesher(const Evaluation& e, const ViewGeometry& view, const mesh::MixedMeshOptions& options,
                              const MeshedAnalysis* previous = nullptr) {
  if (!view.solids) return {};
  return [&e, &view, options, previous, pieces = analysisPieces(e)](double h, const mesh::TetMesh* from) {
    mesh::MeshOptions vtm;
    vtm.size = h;
    vtm.vtm.iterations = options.iterations;
    vtm.vtm.seed = options.seed;
    SolidDomain solids(*view.solids, designSubdomains(e.model, e.placement));
    if (from && previous)
      return mesh::remeshSolid(*from, solids,
                               solidsChange(previous->model, previous->placement, previous->pieces, e.model,
                                            e.placement, pieces),
                               vtm);
    return mesh::fromScratch<mesh::RemeshResult>(mesh::meshSolid(solids, vtm));
  };
}

// An evaluation's analysis view kept with the mesh `mesher` makes of its
// geometry (given the view): what a remesh starts from. result.mesh is
// empty, result.failure says why, when the geometry cannot be built.
template <class Mesher>
MeshedAnalysis keptWithGeometry(Evaluation& e, Mesher mesher) {
  MeshedAnalysis meshed{e.model, e.placement, {}, analysisPieces(e), {}};
  ViewGeometry view = viewGeometry(e);
  if (!view.geometry) {
    meshed.result.failure = std::move(view.failure);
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

mesh::MeshOptions meshOptions(const MeshRequest& request, const views::AnalysisSettings& settings) {
  mesh::MeshOptions o;
  o.vtm.iterations = request.iterations;
  o.vtm.seed = request.seed;
  o.vtm.graded = request.graded;
  if (request.nodes) {
    o.vtm.nodes = *request.nodes;
  } else if (request.size) {
    o.size = request.size;
  } else if (settings.meshNodes) {
    o.vtm.nodes = static_cast<std::size_t>(std::llround(*settings.meshNodes));
  } else if (settings.meshSize) {
    o.size = settings.meshSize;
  }
  for (const views::LocalMeshSize& l : settings.localSizes)
    o.localSizes.push_back({l.entity ? l.feature + "." + *l.entity : l.feature, !l.entity, l.size});
  return o;
}

mesh::MixedMeshOptions mixedMeshOptions(const MeshRequest& request, const views::AnalysisSettings& settings) {
  mesh::MixedMeshOptions o;
  o.iterations = request.iterations;
  o.seed = request.seed;
  if (request.nodes) {
    o.nodes = *request.nodes;
  } else if (request.size) {
    o.size = request.size;
  } else if (settings.meshNodes) {
    o.nodes = static_cast<std::size_t>(std::llround(*settings.meshNodes));
  } else if (settings.meshSize) {
    o.size = settings.meshSize;
  }
  return o;
}

std::string cacheSettings(View view, const MeshRequest& request) {
  return std::string("view=") + (view == View::Design ? "design" : "analysis") +
         " graded=" + (request.graded ? "1" : "0") + " seed=" + std::to_string(request.seed) +
         " iterations=" + std::to_string(request.iterations);
}

mesh::RemeshResult meshDesign(Evaluation& evaluation, const mesh::MeshOptions& options,
                              const MeshedDesign* previous, const mesh::ProgressFn& progress) {
  const kernel::Solid* design = viewShape(evaluation, View::Design);
  if (!design) {
    mesh::RemeshResult failed;
    failed.failure =
        failure(mesh::MeshError::GeometryNotBuilt, "the design of '" + evaluation.source->path + "' was not built");
    return failed;
  }
  SolidDomain solid(*design, designSubdomains(evaluation.model, evaluation.placement));
  if (previous)
    return mesh::remeshSolid(previous->mesh, solid,
                             designChange(previous->model, previous->placement, evaluation.model,
                                          evaluation.placement),
                             options, progress);
  return mesh::fromScratch<mesh::RemeshResult>(mesh::meshSolid(solid, options, progress));
}

MeshedDesign keepMesh(const Evaluation& evaluation, const mesh::RemeshResult& result) {
  return {evaluation.model, evaluation.placement, *result.mesh};
}

bool hasPlatesOrBeams(const Evaluation& e) {
  for (const auto& f : e.analysis.features)
    if (f.abstraction.kind == views::Abstraction::Plate || f.abstraction.kind == views::Abstraction::Beam)
      return true;
  return false;
}

std::optional<Diagnostic> omittedFromSolidView(const Evaluation& e) {
  for (std::size_t i = 0; i < e.abstraction.features.size(); ++i) {
    auto kind = e.abstraction.features[i].kind;
    if (kind == views::Abstraction::Solid) continue;
    const kernel::Feature& feature = e.model.features[i];
    Diagnostic d;
    d.code = "not-supported";
    d.range = feature.nameRange;
    d.message = "the analysis view of '" + e.source->path + "' is " + std::string(views::abstractionName(kind)) +
                " feature '" + feature.name +
                "' and has no plates or beams; meshing solids with omitted features is not supported yet (mesh "
                "the design view)";
    return d;
  }
  return std::nullopt;
}

mesh::MixedMeshResult meshAnalysis(Evaluation& e, const mesh::MixedMeshOptions& options) {
  if (!hasPlatesOrBeams(e)) return meshSolids(e, options);
  ViewGeometry view = viewGeometry(e);
  if (!view.geometry) return failedMixed(std::move(*view.failure));
  return mesh::meshAnalysisView(*view.geometry, options, solidMesher(e, view, options));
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
    return mesh::remeshAnalysisView(previous.geometry, previous.result, *view.geometry,
                                    designChange(previous.model, previous.placement, e.model, e.placement),
                                    options, solidMesher(e, view, options, &previous));
  });
}

}  // namespace featc::session
