#include "cli/commands.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/mesh_report.hpp"
#include "cli/json.hpp"
#include "cli/report.hpp"
#include "session/solving.hpp"

namespace featc::cli {

namespace {

std::string solverExecutable() {
  const char* chosen = std::getenv("FEATC_CCX");
  return chosen && *chosen ? chosen : "ccx";
}

nlohmann::ordered_json resultsJson(const std::vector<solve::FeatureResult>& results) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& r : results)
    list.push_back({{"feature", r.feature},
                    {"max_displacement", jsonNumber(r.maxDisplacement)},
                    {"max_von_mises", jsonNumber(r.maxVonMises)}});
  return list;
}

std::string resultsTable(const std::vector<solve::FeatureResult>& results) {
  std::size_t width = 7;
  for (const auto& r : results) width = std::max(width, r.feature.size());
  std::ostringstream out;
  out << std::left << std::setw(static_cast<int>(width) + 2) << "feature" << std::setw(20) << "max displacement"
      << "max von Mises\n";
  for (const auto& r : results) {
    out << std::setw(static_cast<int>(width) + 2) << r.feature << std::setprecision(6) << std::setw(20)
        << r.maxDisplacement << r.maxVonMises << "\n";
  }
  return out.str();
}

}  // namespace

int meshAnalysisAndSolve(session::Evaluation& e, const SolveArgs& args, std::ostream& out, std::ostream& err) {
  session::SolveRequest request{args.deck ? std::filesystem::path(*args.deck) : session::defaultDeckPath(e), {},
                                args.solve, solverExecutable()};
  request.vtu = args.vtu ? std::filesystem::path(*args.vtu) : std::filesystem::path(request.deck).replace_extension(".vtu");
  session::SolveOutcome o = session::meshAndSolve(e, request);
  nlohmann::ordered_json doc;
  if (args.json) doc = nlohmann::ordered_json::parse(jsonReport(e, session::View::Analysis));
  Diagnostics diagnostics = session::diagnosticsOf(e, session::View::Analysis);
  // The failure in words, and with --json in the document.
  auto failed = [&](const nlohmann::ordered_json& error, const std::string& words) {
    err << words;
    if (args.json) {
      doc["diagnostics"] = diagnosticsJson(diagnostics);
      if (!error.is_null()) doc["error"] = error;
      out << doc.dump(2) << "\n";
    }
    return kExitScriptError;
  };
  if (o.refusal) {
    diagnostics.error(o.refusal->code, o.refusal->range, o.refusal->message);
    return failed(nullptr, formatDiagnostic(*o.refusal));
  }
  if (o.missing.hasErrors()) {
    diagnostics.append(o.missing);
    return failed(nullptr, formatDiagnostics(o.missing));
  }
  if (!o.mesh.mesh)
    return failed(errorJson(*o.mesh.failure), "featc: error: the analysis view of '" + e.source->path +
                                                 "' could not be meshed: " + failureText(*o.mesh.failure) + "\n");
  if (o.deckDiagnostics.hasErrors()) {
    diagnostics.append(o.deckDiagnostics);
    return failed(nullptr, formatDiagnostics(o.deckDiagnostics));
  }
  err << formatDiagnostics(o.deckDiagnostics);
  if (o.deckWriteProblem) return failed(errorJson("write-failed", *o.deckWriteProblem), "featc: " + *o.deckWriteProblem + "\n");
  const solve::QuadraticMesh& q = *o.quadratic;
  std::string deck = request.deck.string();
  if (args.json) {
    doc["mesh"] = {{"nodes", q.cornerCount},          {"deck_nodes", q.points.size()},
                   {"tets", q.tets.size()},           {"triangles", q.triangles.size()},
                   {"segments", q.segments.size()},
                   {"time_s", jsonNumber(o.mesh.stats.seconds)}, {"deck", deck}};
  } else {
    out << "mesh: " << q.cornerCount << " nodes (" << q.points.size() << " with edge middles), " << q.tets.size()
        << " C3D10 tets, " << q.triangles.size() << " S6 shells, " << q.segments.size() << " B32R beams in "
        << std::setprecision(3) << o.mesh.stats.seconds << " s\nwrote " << deck << "\n";
  }
  if (!o.run) {
    if (args.json) out << doc.dump(2) << "\n";
    return kExitOk;
  }
  const solve::CalculixRun& run = *o.run;
  if (!run.ok)
    return failed(errorJson("solver-failed", run.message),
                  "featc: error: the solver failed: " + run.message + "\n  the deck (with the mesh) is kept: " +
                      deck + "; the solver's output: " + run.log.string() + "\n");
  if (o.frdProblem) return failed(errorJson("results-unreadable", *o.frdProblem), "featc: error: " + *o.frdProblem + "\n");
  if (o.vtuProblem) return failed(errorJson("write-failed", *o.vtuProblem), "featc: " + *o.vtuProblem + "\n");
  if (args.json) {
    doc["solve"] = {{"solver", request.executable},
                    {"time_s", jsonNumber(run.seconds)},
                    {"frd", run.frd.string()},
                    {"vtu", request.vtu.string()}};
    doc["results"] = resultsJson(o.results);
    out << doc.dump(2) << "\n";
  } else {
    out << "solved with " << request.executable << " in " << std::setprecision(3) << run.seconds << " s: "
        << run.frd.string() << "\n"
        << resultsTable(o.results) << "wrote " << request.vtu.string() << "\n";
  }
  return kExitOk;
}

}  // namespace featc::cli
