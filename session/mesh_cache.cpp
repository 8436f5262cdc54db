#include "session/mesh_cache.hpp"

#include <filesystem>
#include <variant>

namespace featc::session {

namespace {

// The cache beside the job's output when it was made with the job's
// settings; a cache that exists but cannot be read adds a warning.
template <class Meshed>
std::optional<mesh::MeshCache> usableCache(const MeshJob& job, Meshed& meshed) {
  std::string path = mesh::meshCachePath(job.output);
  if (!std::filesystem::exists(path)) return std::nullopt;
  auto read = mesh::readMeshCache(path);
  if (auto* problem = std::get_if<std::string>(&read)) {
    meshed.warnings.push_back(*problem + "; meshing from scratch");
    return std::nullopt;
  }
  auto& cache = std::get<mesh::MeshCache>(read);
  if (cache.settings != cacheSettings(job.view, job.request)) return std::nullopt;
  return std::move(cache);
}

Evaluation evaluateCached(const mesh::MeshCache& cache, bool buildGeometry) {
  auto source = std::make_shared<const SourceFile>(SourceFile{cache.sourcePath, cache.sourceText});
  return evaluateScript(source, {.overrides = {}, .buildGeometry = buildGeometry});
}

// The cached script's model and placement with its tet mesh, to remesh from.
std::optional<MeshedDesign> cachedDesign(mesh::MeshCache cache) {
  auto e = evaluateCached(cache, false);
  if (e.designDiagnostics.hasErrors() || !e.placed) return std::nullopt;
  return MeshedDesign{std::move(e.model), std::move(e.placement), std::get<mesh::TetMesh>(std::move(cache.mesh))};
}

// What the design is remeshed from: --from OLD's mesh (the cache's when it
// was made from OLD's exact text, else OLD meshed from scratch first), or
// the cache's when it was made from this script, or nothing.
std::optional<MeshedDesign> designOrigin(const MeshJob& job, const mesh::MeshOptions& options, TetMeshed& meshed) {
  if (job.fromScratch) return std::nullopt;
  if (job.from) {
    // No BRep yet: a cached mesh needs none, and meshDesign builds it otherwise.
    auto old = evaluateScript(job.from, {.overrides = {}, .buildGeometry = false});
    meshed.oldDiagnostics = diagnosticsOf(old, View::Design);
    if (meshed.oldDiagnostics.hasErrors()) {
      meshed.oldFailed = true;
      return std::nullopt;
    }
    meshed.remeshedFrom = job.from->path;
    auto cache = usableCache(job, meshed);
    auto* tets = cache ? std::get_if<mesh::TetMesh>(&cache->mesh) : nullptr;
    if (tets && cache->sourceText == old.source->text)
      return MeshedDesign{std::move(old.model), std::move(old.placement), std::move(*tets)};
    auto result = meshDesign(old, options, nullptr);
    if (!result.mesh) {
      meshed.oldFailed = true;
      meshed.oldFailure = std::move(result.failure);
      return std::nullopt;
    }
    return keepMesh(old, result);
  }
  auto cache = usableCache(job, meshed);
  if (!cache || cache->sourcePath != job.script->path || !std::holds_alternative<mesh::TetMesh>(cache->mesh))
    return std::nullopt;
  meshed.remeshedFrom = mesh::meshCachePath(job.output);
  auto design = cachedDesign(std::move(*cache));
  if (!design) meshed.remeshedFrom.reset();
  return design;
}

// The cache's mixed mesh, when it holds one made from the text of `script`
// (an evaluation with its geometry), kept with that script's model.
std::optional<MeshedAnalysis> cachedAnalysis(std::optional<mesh::MeshCache> cache, Evaluation& script) {
  auto* mixed = cache ? std::get_if<mesh::MixedMeshResult>(&cache->mesh) : nullptr;
  if (!mixed || cache->sourceText != script.source->text) return std::nullopt;
  MeshedAnalysis kept = keepAnalysisMesh(script, std::move(*mixed));
  if (!kept.result.mesh) return std::nullopt;
  return kept;
}

// The cache's mixed mesh when it was made from this script (now evaluated
// as `e`), kept with the model of the script's text then: `e`'s own when the
// text is unchanged.
std::optional<MeshedAnalysis> cachedAnalysisOfScript(const MeshJob& job, Evaluation& e, MixedMeshed& meshed) {
  auto cache = usableCache(job, meshed);
  if (!cache || cache->sourcePath != job.script->path || !std::holds_alternative<mesh::MixedMeshResult>(cache->mesh))
    return std::nullopt;
  if (cache->sourceText == e.source->text) return cachedAnalysis(std::move(cache), e);
  auto cached = evaluateCached(*cache, true);
  if (diagnosticsOf(cached, View::Analysis).hasErrors() || !cached.analysed) return std::nullopt;
  return cachedAnalysis(std::move(cache), cached);
}

// A remesh from --from OLD's mixed mesh (the cache's when it was made from
// OLD's exact text, else OLD meshed from scratch first).
void remeshFromOld(const MeshJob& job, Evaluation& e, const mesh::MixedMeshOptions& options, MixedMeshed& meshed) {
  meshed.remeshedFrom = job.from->path;
  auto old = evaluateScript(job.from, {.overrides = {}, .buildGeometry = true});
  meshed.oldDiagnostics = diagnosticsOf(old, View::Analysis);
  if (meshed.oldDiagnostics.hasErrors()) {
    meshed.oldFailed = true;
    return;
  }
  if (!hasPlatesOrBeams(old)) {
    // Solids alone give the plates and beams nothing to be copied from,
    // as in the REPL after such an edit.
    meshed.result = mesh::fromScratch<mesh::MixedRemeshResult>(
        meshAnalysis(e, options), "the analysis view of '" + job.from->path + "' has no plates or beams");
    return;
  }
  auto previous = cachedAnalysis(usableCache(job, meshed), old);
  if (!previous) previous = meshAnalysisToRemesh(old, options);
  if (!previous->result.mesh) {
    meshed.oldFailed = true;
    meshed.oldFailure = std::move(previous->result.failure);
    return;
  }
  meshed.result = remeshAnalysis(e, *previous, options).result;
}

}  // namespace

TetMeshed meshForJob(const MeshJob& job, Evaluation& evaluation, const mesh::ProgressFn& progress) {
  TetMeshed meshed;
  auto options = meshOptions(job.request, evaluation.abstraction.settings);
  auto origin = designOrigin(job, options, meshed);
  if (meshed.oldFailed) return meshed;
  meshed.result = meshDesign(evaluation, options, origin ? &*origin : nullptr, progress);
  if (!origin) meshed.remeshedFrom.reset();
  return meshed;
}

MixedMeshed mixedMeshForJob(const MeshJob& job, Evaluation& e) {
  MixedMeshed meshed;
  auto options = mixedMeshOptions(job.request, e.abstraction.settings);
  if (job.from) {
    remeshFromOld(job, e, options, meshed);
  } else if (auto previous = job.fromScratch ? std::nullopt : cachedAnalysisOfScript(job, e, meshed)) {
    meshed.remeshedFrom = mesh::meshCachePath(job.output);
    meshed.result = remeshAnalysis(e, *previous, options).result;
  } else {
    static_cast<mesh::MixedMeshResult&>(meshed.result) = meshAnalysis(e, options);
  }
  return meshed;
}

std::optional<std::string> writeJobCache(const MeshJob& job, mesh::CachedMesh mesh) {
  mesh::MeshCache cache{job.script->path, job.script->text, cacheSettings(job.view, job.request), std::move(mesh)};
  return mesh::writeMeshCache(cache, mesh::meshCachePath(job.output));
}

}  // namespace featc::session
