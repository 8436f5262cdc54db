#include "cli/mesh_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <variant>

#include "cli/analysis_mesh.hpp"
#include "cli/commands.hpp"
#include "cli/json_number.hpp"
#include "cli/meshing.hpp"
#include "cli/pipeline.hpp"
#include "cli/report.hpp"
#include "mesh/cache.hpp"
#include "mesh/mesher.hpp"
#include "mesh/writers.hpp"

namespace featc::cli {

namespace {

constexpr const char* kMeshUsage =
    "usage: featc mesh FILE [--view design|analysis] [--nodes N | --size H] [--iterations K]\n"
    "                  [--seed S] [--graded] [--from OLD.feat | --full]\n"
    "                  -o OUT.msh|OUT.vtu|OUT.mesh [--report OUT.svg] [--json]\n";

struct MeshArgs {
  std::string file;
  View view = View::Design;
  MeshRequest request;
  std::string output;
  std::optional<std::string> report;
  std::optional<std::string> from;  // --from OLD.feat: remesh from OLD's mesh
  bool full = false;                // --full: ignore the cache, mesh from scratch
  bool json = false;
};

MeshArgs parseMeshArgs(const std::vector<std::string>& args) {
  MeshArgs m;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (readMeshFlag(args, i, m.request)) continue;
    if (a == "--view") {
      m.view = viewNamed(value());
    } else if (a == "-o") {
      m.output = value();
    } else if (a == "--report") {
      m.report = value();
    } else if (a == "--from") {
      m.from = value();
    } else if (a == "--full") {
      m.full = true;
    } else if (a == "--json") {
      m.json = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError{"unknown option '" + a + "' for 'featc mesh'"};
    } else if (m.file.empty()) {
      m.file = a;
    } else {
      throw UsageError{"unexpected argument '" + a + "'"};
    }
  }
  if (m.file.empty()) throw UsageError{"'featc mesh' needs a FILE"};
  if (m.output.empty()) throw UsageError{"'featc mesh' needs -o OUT.msh, OUT.vtu or OUT.mesh"};
  if (!mesh::meshFormatFor(m.output))
    throw UsageError{"-o: unknown format of '" + m.output + "' (use .msh, .vtu or .mesh)"};
  if (m.from && m.full) throw UsageError{"--from and --full exclude each other"};
  return m;
}

// An analysis view of solids only is meshed as the design (with VTM's full
// report); omitted features there wait for their mesher. Views with plates or
// beams go to the mixed mesher (mixedMeshCommand).
void refuseOmitted(const Evaluation& e) {
  if (auto problem = omittedFromSolidView(e)) throw UsageError{*problem};
}

// The fields every `featc mesh --json` document starts with.
nlohmann::ordered_json jsonHeader(const MeshArgs& m, std::size_t nodes) {
  nlohmann::ordered_json j;
  j["file"] = m.file;
  j["output"] = m.output;
  j["nodes"] = nodes;
  return j;
}

// "FILE: error: ERROR", and the hint when there is one.
void reportFailure(const std::string& file, const std::string& error, const std::string& hint, std::ostream& err) {
  err << file << ": error: " << error << "\n";
  if (!hint.empty()) err << "  hint: " << hint << "\n";
}

// Where a remesh starts, and what to call it in reports.
struct Origin {
  std::optional<MeshedDesign> design;  // none: mesh from scratch
  std::string name;
  bool failed = false;  // an error was reported: stop

  static Origin failure() {
    Origin origin;
    origin.failed = true;
    return origin;
  }
};

// The cache beside the output when it was made with the same settings; a
// cache that exists but cannot be used is a warning, never an error.
std::optional<mesh::MeshCache> usableCache(const MeshArgs& m, std::ostream& err) {
  std::string path = mesh::meshCachePath(m.output);
  if (!std::filesystem::exists(path)) return std::nullopt;
  auto read = mesh::readMeshCache(path);
  if (auto* problem = std::get_if<std::string>(&read)) {
    err << "featc: warning: " << *problem << "; meshing from scratch\n";
    return std::nullopt;
  }
  auto& cache = std::get<mesh::MeshCache>(read);
  if (cache.settings != cacheSettings(m.view, m.request)) return std::nullopt;
  return std::move(cache);
}

// The cache is a convenience: failing to write it is only a warning.
void writeCache(const mesh::MeshCache& cache, const MeshArgs& m, std::ostream& err) {
  if (auto problem = mesh::writeMeshCache(cache, mesh::meshCachePath(m.output)))
    err << "featc: warning: " << *problem << " (the next run meshes from scratch)\n";
}

// The cached script's model and placement, to remesh from.
std::optional<MeshedDesign> cachedDesign(mesh::MeshCache cache) {
  auto source = std::make_shared<const SourceFile>(SourceFile{cache.sourcePath, std::move(cache.sourceText)});
  auto e = evaluateScript(source, {.overrides = {}, .buildGeometry = false});
  if (e.diagnostics.hasErrors() || !e.placed) return std::nullopt;
  return MeshedDesign{std::move(e.model), std::move(e.placement), std::get<mesh::TetMesh>(std::move(cache.mesh))};
}

// --from OLD.feat: OLD's mesh from the cache when it was made from OLD's
// text, else meshed from scratch first.
Origin originFromScript(const MeshArgs& m, const mesh::MeshOptions& options, std::ostream& err) {
  // No BRep yet: a cached mesh needs none, and meshDesign builds it otherwise.
  auto old = evaluateScript(readScriptArgument(*m.from), {.overrides = {}, .buildGeometry = false});
  err << formatDiagnostics(old.diagnostics);
  if (old.diagnostics.hasErrors()) return Origin::failure();
  auto cache = usableCache(m, err);
  auto* tets = cache ? std::get_if<mesh::TetMesh>(&cache->mesh) : nullptr;
  if (tets && cache->sourceText == old.source->text)
    return {MeshedDesign{std::move(old.model), std::move(old.placement), std::move(*tets)}, *m.from};
  auto result = meshDesign(old, options, nullptr);
  if (!result.mesh) {
    reportFailure(*m.from, result.error, result.hint, err);
    return Origin::failure();
  }
  return {keepMesh(old, result), *m.from};
}

Origin originOf(const MeshArgs& m, const mesh::MeshOptions& options, std::ostream& err) {
  if (m.full) return {};
  if (m.from) return originFromScript(m, options, err);
  auto cache = usableCache(m, err);
  if (!cache || cache->sourcePath != m.file || !std::holds_alternative<mesh::TetMesh>(cache->mesh)) return {};
  return {cachedDesign(std::move(*cache)), mesh::meshCachePath(m.output)};
}

// The --json document's "remesh": what the mesh was remeshed from and how;
// `detail` (a tet mesh's kept elements and pulling samples) goes before the time.
nlohmann::ordered_json remeshJson(const std::string& from, const mesh::RemeshStats& s,
                                  const nlohmann::ordered_json& detail = nlohmann::ordered_json::object()) {
  nlohmann::ordered_json j = {{"from", from},           {"reused", s.reused},       {"moved", s.moved},
                              {"new", s.fresh},         {"unchanged", s.unchanged}, {"from_scratch", s.full}};
  for (const auto& [key, value] : detail.items()) j[key] = value;
  j["time_s"] = jsonNumber(s.seconds);
  if (s.full) j["why_from_scratch"] = s.whyFull;
  return j;
}

std::string mixedJsonDocument(const MeshArgs& m, const mesh::MixedRemeshResult& r,
                              const std::optional<std::string>& from) {
  const mesh::MixedMesh& mm = *r.mesh;
  const mesh::MixedMeshStats& s = r.stats;
  auto j = jsonHeader(m, mm.points.size());
  j["elements"] = {{"tetra", mm.tets.size()}, {"triangle", mm.triangles.size()}, {"segment", mm.segments.size()}};
  j["spacing"] = jsonNumber(s.spacing);
  j["time_s"] = jsonNumber(s.seconds);
  j["area"] = jsonNumber(s.area);
  j["model_area"] = jsonNumber(s.modelArea);
  j["length"] = jsonNumber(s.length);
  j["model_length"] = jsonNumber(s.modelLength);
  j["junction_edges"] = s.junctionEdges;
  j["quality"] = {{"triangle_q_min", jsonNumber(s.triangleQMin)}, {"triangle_q_mean", jsonNumber(s.triangleQMean)}};
  if (from) j["remesh"] = remeshJson(*from, r.remesh);
  return j.dump(2) + "\n";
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

// The cache's mixed mesh when it was made from this script (`file`, now
// evaluated as `e`), kept with the model of the script's text then: `e`'s
// own when the text is unchanged.
std::optional<MeshedAnalysis> cachedAnalysisOfFile(const MeshArgs& m, Evaluation& e, std::ostream& err) {
  auto cache = usableCache(m, err);
  if (!cache || cache->sourcePath != m.file || !std::holds_alternative<mesh::MixedMeshResult>(cache->mesh))
    return std::nullopt;
  if (cache->sourceText == e.source->text) return cachedAnalysis(std::move(cache), e);
  auto source = std::make_shared<const SourceFile>(SourceFile{cache->sourcePath, cache->sourceText});
  auto cached = evaluateScript(source, {.overrides = {}, .buildGeometry = true});
  if (cached.diagnostics.hasErrors() || !cached.placed) return std::nullopt;
  return cachedAnalysis(std::move(cache), cached);
}

// A mixed mesh: a remesh from OLD's (--from: the cache's when it was made
// from OLD's exact text, else OLD meshed from scratch first) or from the
// cache's when it was made from this script, else from scratch. The cache
// is written after the mesh, as for tet meshes.
int mixedMeshCommand(const MeshArgs& m, Evaluation& e, std::ostream& out, std::ostream& err) {
  if (m.request.graded) throw UsageError{"--graded applies to tet meshes; the analysis view of '" + m.file +
                                 "' has plates or beams"};
  if (m.report) throw UsageError{"--report plots tet quality; the analysis view of '" + m.file +
                                 "' has plates or beams"};
  auto options = analysisMeshOptions(e, m.request.nodes, m.request.size, m.request.iterations, m.request.seed);
  mesh::MixedRemeshResult result;
  std::optional<std::string> from;  // what the mesh was remeshed from
  if (m.from) {
    from = *m.from;
    auto old = evaluateScript(readScriptArgument(*m.from), {.overrides = {}, .buildGeometry = true});
    err << formatDiagnostics(old.diagnostics);
    if (old.diagnostics.hasErrors()) return kExitScriptError;
    if (hasPlatesOrBeams(old)) {
      auto previous = cachedAnalysis(usableCache(m, err), old);
      if (!previous) previous = meshAnalysisToRemesh(old, options);
      if (!previous->result.mesh) {
        reportFailure(*m.from, previous->result.error, previous->result.hint, err);
        return kExitScriptError;
      }
      result = remeshAnalysis(e, *previous, options).result;
    } else {
      // Solids alone give the plates and beams nothing to be copied from,
      // as in the REPL after such an edit.
      result = mesh::fromScratch<mesh::MixedRemeshResult>(
          meshAnalysis(e, options), "the analysis view of '" + *m.from + "' has no plates or beams");
    }
  } else if (auto previous = m.full ? std::nullopt : cachedAnalysisOfFile(m, e, err)) {
    from = mesh::meshCachePath(m.output);
    result = remeshAnalysis(e, *previous, options).result;
  } else {
    static_cast<mesh::MixedMeshResult&>(result) = meshAnalysis(e, options);
  }
  if (!result.mesh) {
    reportFailure(m.file, result.error, result.hint, err);
    return kExitScriptError;
  }
  if (auto problem = mesh::writeMesh(*result.mesh, m.output, *mesh::meshFormatFor(m.output))) {
    err << "featc: " << *problem << "\n";
    return kExitScriptError;
  }
  writeCache({m.file, e.source->text, cacheSettings(m.view, m.request),
              static_cast<const mesh::MixedMeshResult&>(result)},
             m, err);
  std::ostringstream text;
  text << mixedMeshSummary(m.file, result);
  if (from) text << remeshSummary(result.remesh) << "  from " << *from << "\n";
  text << "wrote " << m.output << "\n";
  out << (m.json ? mixedJsonDocument(m, result, from) : text.str());
  return kExitOk;
}

std::string jsonDocument(const MeshArgs& m, const mesh::RemeshResult& r, const Origin& origin) {
  using nlohmann::ordered_json;
  const mesh::TetMesh& tm = *r.mesh;
  const mesh::QualityReport& q = r.quality;
  auto j = jsonHeader(m, tm.points.size());
  j["elements"] = {{"tetra", tm.tets.size()}, {"triangle", tm.boundaryTriangles.size()}};
  j["volume"] = jsonNumber(q.volume);
  j["model_volume"] = jsonNumber(r.stats.modelVolume);
  j["time_s"] = jsonNumber(r.stats.seconds);
  j["spacing"] = jsonNumber(r.stats.spacing);
  j["quality"] = {{"q_min", jsonNumber(q.qMin)},           {"q_p1", jsonNumber(q.qP1)},
                  {"q_mean", jsonNumber(q.qMean)},         {"dihedral_min", jsonNumber(q.dihedralMin)},
                  {"dihedral_max", jsonNumber(q.dihedralMax)}, {"below_0_1", q.below01},
                  {"q_histogram", q.qHistogram},         {"dihedral_histogram", q.dihedralHistogram}};
  if (origin.design) {
    const mesh::RemeshStats& s = r.remesh;
    j["remesh"] = remeshJson(origin.name, s,
                             {{"kept_elements", s.keptTets},
                              {"active_samples", s.activeSamples},
                              {"border_samples", s.borderSamples}});
  }
  j["samples"] = {{"face", r.stats.faceSamples}, {"edge", r.stats.edgeSamples}, {"corners", r.stats.corners}};
  j["splits"] = r.stats.splits;
  j["extraction"] = {{"all_boundary", r.stats.extraction.allBoundary},
                     {"centroid_outside", r.stats.extraction.centroidOutside},
                     {"candidates", r.stats.extraction.candidates},
                     {"peeled", r.stats.extraction.peeled},
                     {"fault_peeled", r.stats.extraction.faultPeeled}};
  j["flips"] = {{"flips23", r.stats.flips.flips23}, {"flips32", r.stats.flips.flips32},
                {"below_before", r.stats.flips.before}, {"below_after", r.stats.flips.after}};
  j["moves"] = r.stats.moves.moved;
  j["smoothed"] = r.stats.moves.smoothed;
  ordered_json stages = ordered_json::array();
  for (const auto& s : r.stats.stages)
    stages.push_back({{"name", s.name}, {"time_s", jsonNumber(s.seconds)}, {"count", s.count}, {"of", s.what}});
  j["stages"] = stages;
  ordered_json iterations = ordered_json::array();
  for (const auto& it : r.stats.iterations)
    iterations.push_back({{"iteration", it.iteration}, {"nodes", it.nodes}, {"boundary_nodes", it.boundaryNodes},
                          {"splits", it.splits}, {"q_min", jsonNumber(it.qMin)}, {"q_mean", jsonNumber(it.qMean)},
                          {"time_s", jsonNumber(it.seconds)}});
  j["iterations"] = iterations;
  return j.dump(2) + "\n";
}

// The outputs of a mesh: the mesh file, the report, then the cache.
bool writeOutputs(const MeshArgs& m, const Evaluation& e, const mesh::RemeshResult& result, std::ostream& err) {
  if (auto problem = mesh::writeMesh(*result.mesh, m.output, *mesh::meshFormatFor(m.output))) {
    err << "featc: " << *problem << "\n";
    return false;
  }
  if (m.report) {
    if (auto problem = mesh::writeQualitySvg(result.quality, m.file, *m.report)) {
      err << "featc: " << *problem << "\n";
      return false;
    }
  }
  writeCache({m.file, e.source->text, cacheSettings(m.view, m.request), *result.mesh}, m, err);
  return true;
}

int meshCommand(const MeshArgs& m, std::ostream& out, std::ostream& err) {
  auto e = evaluateScript(readScriptArgument(m.file), {.overrides = {}, .buildGeometry = true});
  bool mixed = !e.diagnostics.hasErrors() && m.view == View::Analysis && hasPlatesOrBeams(e);
  if (mixed) viewShape(e, View::Analysis);  // its warnings are the script's: reported with them, once
  err << formatDiagnostics(e.diagnostics);
  if (e.diagnostics.hasErrors()) return kExitScriptError;
  if (mixed) return mixedMeshCommand(m, e, out, err);
  if (m.view == View::Analysis) refuseOmitted(e);
  auto options = meshOptions(m.request, e.abstraction.settings);
  Origin origin = originOf(m, options, err);
  if (origin.failed) return kExitScriptError;
  bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO);
  auto result = meshDesign(e, options, origin.design ? &*origin.design : nullptr,
                           terminal ? mesh::ProgressFn(drawProgress) : mesh::ProgressFn());
  if (terminal) std::fputs("\n", stderr);
  if (!result.mesh) {
    reportFailure(m.file, result.error, result.hint, err);
    return kExitScriptError;
  }
  if (!writeOutputs(m, e, result, err)) return kExitScriptError;
  if (m.json) {
    out << jsonDocument(m, result, origin);
  } else {
    out << meshSummary(m.file, result);
    if (origin.design) out << remeshSummary(result.remesh) << "  from " << origin.name << "\n";
    out << "wrote " << m.output << "\n";
  }
  return kExitOk;
}

}  // namespace

int runMesh(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    return meshCommand(parseMeshArgs(args), out, err);
  } catch (const UsageError& e) {
    err << "featc: " << e.message << "\n" << kMeshUsage;
    return kExitUsage;
  }
}

}  // namespace featc::cli
