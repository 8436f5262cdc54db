#include "cli/args.hpp"
#include "cli/commands.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <variant>

#include "cli/json.hpp"
#include "cli/mesh_report.hpp"
#include "cli/report.hpp"
#include "mesh/writers.hpp"
#include "session/mesh_cache.hpp"

namespace featc::cli {

namespace {

struct MeshArgs {
  std::string file;
  session::View view = session::View::Design;
  session::MeshRequest request;
  std::string output;
  std::optional<std::string> report;
  std::optional<std::string> from;  // --from OLD.feat: remesh from OLD's mesh
  bool full = false;                // --full: ignore the cache, mesh from scratch
  bool json = false;
};

MeshArgs parseMeshArgs(const std::vector<std::string>& args) {
  MeshArgs m;
  ArgReader a(args, "featc mesh");
  while (a.next()) {
    if (readMeshFlag(a, m.request)) continue;
    if (a.is("--view")) {
      m.view = viewNamed(a.value());
    } else if (a.is("-o")) {
      if (!m.output.empty()) throw UsageError{"-o given twice: a mesh is written to one file ('" + m.output + "')"};
      m.output = a.value();
    } else if (a.is("--report")) {
      m.report = a.value();
    } else if (a.is("--from")) {
      m.from = a.value();
    } else if (a.is("--full")) {
      m.full = true;
    } else if (a.is("--json")) {
      m.json = true;
    } else {
      a.file(m.file);
    }
  }
  if (m.file.empty()) throw UsageError{"'featc mesh' needs a FILE"};
  if (m.output.empty()) throw UsageError{"'featc mesh' needs -o OUT.msh, OUT.vtu or OUT.mesh"};
  if (!mesh::meshFormatFor(m.output))
    throw UsageError{"-o: unknown format of '" + m.output + "' (use .msh, .vtu or .mesh)"};
  if (m.from && m.full) throw UsageError{"--from and --full exclude each other"};
  return m;
}

// "FILE: error: MESSAGE", and the hint when there is one.
void reportFailure(const std::string& file, const mesh::MeshFailure& failure, std::ostream& err) {
  err << file << ": error: " << failure.message << "\n";
  if (std::string hint = hintFor(failure); !hint.empty()) err << "  hint: " << hint << "\n";
}

void reportWarnings(const std::vector<std::string>& warnings, std::ostream& err) {
  for (const auto& warning : warnings) err << "featc: warning: " << warning << "\n";
}

// A failed mesh: exit 1, and with --json its document, the diagnostics
// and the error in it (the words went to standard error already).
int failed(const MeshArgs& m, std::ostream& out, const Diagnostics& diagnostics,
           const nlohmann::ordered_json& error = nullptr) {
  if (m.json) {
    nlohmann::ordered_json j{{"file", m.file}, {"output", m.output}, {"diagnostics", diagnosticsJson(diagnostics)}};
    if (!error.is_null()) j["error"] = error;
    out << j.dump(2) << "\n";
  }
  return kExitScriptError;
}

// What a job's --from OLD said; when it failed, the failure (then nothing
// else is done).
template <class Meshed>
std::optional<int> reportOld(const MeshArgs& m, const Meshed& meshed, std::ostream& out, std::ostream& err) {
  err << formatDiagnostics(meshed.oldDiagnostics);
  if (meshed.oldFailure) reportFailure(*m.from, *meshed.oldFailure, err);
  if (!meshed.oldFailed) return std::nullopt;
  return failed(m, out, meshed.oldDiagnostics,
                meshed.oldFailure ? errorJson(*meshed.oldFailure) : nlohmann::ordered_json(nullptr));
}

// The cache is a convenience: failing to write it is only a warning.
void writeCache(const session::MeshJob& job, mesh::CachedMesh mesh, std::ostream& err) {
  if (auto problem = session::writeJobCache(job, std::move(mesh)))
    err << "featc: warning: " << *problem << " (the next run meshes from scratch)\n";
}

// The fields every `featc mesh --json` document starts with.
nlohmann::ordered_json jsonHeader(const MeshArgs& m, std::size_t nodes) {
  nlohmann::ordered_json j;
  j["file"] = m.file;
  j["output"] = m.output;
  j["nodes"] = nodes;
  return j;
}

// The --json document's "remesh": what the mesh was remeshed from and how;
// `detail` (a tet mesh's kept elements and pulling samples) goes before the time.
nlohmann::ordered_json remeshJson(const std::string& from, const mesh::RemeshStats& s,
                                  const nlohmann::ordered_json& detail = nlohmann::ordered_json::object()) {
  nlohmann::ordered_json j = {{"from", from},         {"reused", s.reused},       {"moved", s.moved},
                              {"new", s.created},     {"unchanged", s.unchanged}, {"from_scratch", s.fromScratch},
                              {"resized", s.resized}};
  for (const auto& [key, value] : detail.items()) j[key] = value;
  j["time_s"] = jsonNumber(s.seconds);
  if (s.fromScratch) j["why_from_scratch"] = s.whyFromScratch;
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

std::string jsonDocument(const MeshArgs& m, const mesh::RemeshResult& r, const std::optional<std::string>& from) {
  using nlohmann::ordered_json;
  const mesh::TetMesh& tm = *r.mesh;
  const mesh::QualityReport& q = r.quality;
  auto j = jsonHeader(m, tm.points.size());
  j["elements"] = {{"tetra", tm.tets.size()}, {"triangle", tm.boundaryTriangles.size()}};
  j["volume"] = jsonNumber(q.volume);
  j["model_volume"] = jsonNumber(r.stats.modelVolume);
  j["time_s"] = jsonNumber(r.stats.seconds);
  j["spacing"] = jsonNumber(r.stats.spacing);
  j["uniform_nodes"] = r.stats.uniformNodes;
  j["refinements"] = ordered_json::array();
  for (const mesh::Refinement& f : r.stats.refinements)
    j["refinements"].push_back(
        {{"face", faceNamesOf(tm, f.face)}, {"size", jsonNumber(f.size)}, {"reason", reasonText(f.reason)}});
  j["quality"] = {{"q_min", jsonNumber(q.qMin)},           {"q_p1", jsonNumber(q.qP1)},
                  {"q_mean", jsonNumber(q.qMean)},         {"dihedral_min", jsonNumber(q.dihedralMin)},
                  {"dihedral_max", jsonNumber(q.dihedralMax)}, {"below_0_1", q.below01},
                  {"q_histogram", q.qHistogram},         {"dihedral_histogram", q.dihedralHistogram}};
  if (from) {
    const mesh::RemeshStats& s = r.remesh;
    j["remesh"] = remeshJson(*from, s,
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
    stages.push_back(
        {{"name", toString(s.stage)}, {"time_s", jsonNumber(s.seconds)}, {"count", s.count}, {"of", s.what}});
  j["stages"] = stages;
  ordered_json iterations = ordered_json::array();
  for (const auto& it : r.stats.iterations)
    iterations.push_back({{"iteration", it.iteration}, {"nodes", it.nodes}, {"boundary_nodes", it.boundaryNodes},
                          {"splits", it.splits}, {"q_min", jsonNumber(it.qMin)}, {"q_mean", jsonNumber(it.qMean)},
                          {"time_s", jsonNumber(it.seconds)}});
  j["iterations"] = iterations;
  return j.dump(2) + "\n";
}

// A write that failed: reported, and the failure.
int writeFailed(const MeshArgs& m, const std::string& problem, std::ostream& out, std::ostream& err) {
  err << "featc: " << problem << "\n";
  return failed(m, out, {}, errorJson("write-failed", problem));
}

// An analysis view with plates or beams, by the mixed mesher.
int mixedMeshCommand(const MeshArgs& m, const session::MeshJob& job, session::Evaluation& e, std::ostream& out,
                     std::ostream& err) {
  if (m.report) throw UsageError{"--report plots tet quality; the analysis view of '" + m.file +
                                 "' has plates or beams"};
  auto meshed = session::mixedMeshForJob(job, e);
  reportWarnings(meshed.warnings, err);
  if (auto old = reportOld(m, meshed, out, err)) return *old;
  const auto& result = meshed.result;
  if (!result.mesh) {
    reportFailure(m.file, *result.failure, err);
    return failed(m, out, session::diagnosticsOf(e, session::View::Analysis), errorJson(*result.failure));
  }
  if (auto problem = mesh::writeMesh(*result.mesh, m.output, *mesh::meshFormatFor(m.output)))
    return writeFailed(m, *problem, out, err);
  writeCache(job, static_cast<const mesh::MixedMeshResult&>(result), err);
  std::ostringstream text;
  text << mixedMeshSummary(m.file, result);
  if (meshed.remeshedFrom) text << remeshSummary(result.remesh) << "  from " << *meshed.remeshedFrom << "\n";
  text << "wrote " << m.output << "\n";
  out << (m.json ? mixedJsonDocument(m, result, meshed.remeshedFrom) : text.str());
  return kExitOk;
}

// The outputs of a tet mesh: the mesh file, the report, then the cache; the
// first that could not be written.
std::optional<std::string> writeOutputs(const MeshArgs& m, const session::MeshJob& job,
                                        const mesh::RemeshResult& result, std::ostream& err) {
  if (auto problem = mesh::writeMesh(*result.mesh, m.output, *mesh::meshFormatFor(m.output))) return problem;
  if (m.report)
    if (auto problem = mesh::writeQualitySvg(result.quality, m.file, *m.report)) return problem;
  writeCache(job, *result.mesh, err);
  return std::nullopt;
}

int meshCommand(const MeshArgs& m, std::ostream& out, std::ostream& err) {
  session::MeshJob job{readScriptArgument(m.file), m.view, m.request, m.output,
                       m.from ? readScriptArgument(*m.from) : nullptr, m.full};
  auto e = session::evaluateScript(job.script, {.overrides = {}, .buildGeometry = true});
  bool mixed = m.view == session::View::Analysis && e.analysed && session::hasPlatesOrBeams(e);
  if (mixed) session::viewShape(e, session::View::Analysis);  // its warnings are the script's: reported with them, once
  Diagnostics diagnostics = session::diagnosticsOf(e, m.view);
  err << formatDiagnostics(diagnostics);
  if (diagnostics.hasErrors()) return failed(m, out, diagnostics);
  if (mixed) return mixedMeshCommand(m, job, e, out, err);
  if (m.view == session::View::Analysis)
    if (auto refusal = session::omittedFromSolidView(e)) {
      err << formatDiagnostic(*refusal);
      diagnostics.error(refusal->code, refusal->range, refusal->message);
      return failed(m, out, diagnostics);
    }
  bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO);
  auto meshed = session::meshForJob(job, e, terminal ? mesh::ProgressFn(drawProgress) : mesh::ProgressFn());
  if (terminal) std::fputs("\n", stderr);
  reportWarnings(meshed.warnings, err);
  if (auto old = reportOld(m, meshed, out, err)) return *old;
  const auto& result = meshed.result;
  if (!result.mesh) {
    reportFailure(m.file, *result.failure, err);
    return failed(m, out, diagnostics, errorJson(*result.failure));
  }
  if (auto problem = writeOutputs(m, job, result, err)) return writeFailed(m, *problem, out, err);
  if (std::string warning = refinementWarning(result); !warning.empty()) err << "featc: warning: " << warning << "\n";
  if (m.json) {
    out << jsonDocument(m, result, meshed.remeshedFrom);
  } else {
    out << meshSummary(m.file, result);
    if (meshed.remeshedFrom) out << remeshSummary(result.remesh) << "  from " << *meshed.remeshedFrom << "\n";
    out << "wrote " << m.output << "\n";
  }
  return kExitOk;
}

}  // namespace

int runMesh(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return meshCommand(parseMeshArgs(args), out, err);
}

}  // namespace featc::cli
