#include "cli/solve_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/mesh_report.hpp"
#include "cli/json_number.hpp"
#include "cli/report.hpp"
#include "base/atomic_file.hpp"
#include "session/meshing.hpp"
#include "session/solve_problem.hpp"
#include "solve/deck.hpp"
#include "solve/results.hpp"
#include "solve/run.hpp"

namespace featc::cli {

namespace {

namespace fs = std::filesystem;

struct Outputs {
  fs::path deck, vtu;
};

// Default: a directory STEM.ccx beside the script holding the deck, what
// ccx writes beside it, and the VTU.
Outputs outputsFor(const session::Evaluation& e, const SolveArgs& args) {
  fs::path script(e.source->path);
  std::string stem = script.stem().string();
  Outputs o;
  o.deck = args.deck ? fs::path(*args.deck) : script.parent_path() / (stem + ".ccx") / (stem + ".inp");
  o.vtu = args.vtu ? fs::path(*args.vtu) : fs::path(o.deck).replace_extension(".vtu");
  return o;
}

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
  Outputs paths = outputsFor(e, args);
  // The script's `mesh size` or `mesh nodes`, with the mesher's defaults.
  auto meshed = session::meshAnalysis(e, session::mixedMeshOptions({}, e.abstraction.settings));
  if (!meshed.mesh) {
    err << "featc: error: the analysis view of '" << e.source->path
        << "' could not be meshed: " << failureText(*meshed.failure) << "\n";
    return kExitScriptError;
  }
  solve::QuadraticMesh q = solve::quadraticMesh(*meshed.mesh);
  solve::DeckResult deck = solve::calculixDeck(session::problemOf(e), q);
  if (!deck.deck) {
    err << formatDiagnostics(deck.diagnostics);
    return kExitScriptError;
  }
  std::error_code code;
  if (!paths.deck.parent_path().empty()) fs::create_directories(paths.deck.parent_path(), code);
  if (auto problem = writeAtomically(paths.deck.string(), [&](std::ostream& out) { out << deck.deck->text; })) {
    err << "featc: " << *problem << "\n";
    return kExitScriptError;
  }
  nlohmann::ordered_json doc;
  if (args.json) {
    doc = nlohmann::ordered_json::parse(jsonReport(e, session::View::Analysis));
    doc["mesh"] = {{"nodes", q.cornerCount},          {"deck_nodes", q.points.size()},
                   {"tets", q.tets.size()},           {"triangles", q.triangles.size()},
                   {"segments", q.segments.size()},
                   {"time_s", jsonNumber(meshed.stats.seconds)}, {"deck", paths.deck.string()}};
  } else {
    out << "mesh: " << q.cornerCount << " nodes (" << q.points.size() << " with edge middles), " << q.tets.size()
        << " C3D10 tets, " << q.triangles.size()
        << " S6 shells, " << q.segments.size() << " B32R beams in " << std::setprecision(3) << meshed.stats.seconds
        << " s\nwrote " << paths.deck.string() << "\n";
  }
  if (!args.solve) {
    if (args.json) out << doc.dump(2) << "\n";
    return kExitOk;
  }

  std::string executable = solverExecutable();
  solve::CalculixRun run = solve::runCalculix(paths.deck, executable);
  if (!run.ok) {
    err << "featc: error: the solver failed: " << run.message << "\n"
        << "  the deck (with the mesh) is kept: " << paths.deck.string() << "; the solver's output: "
        << run.log.string() << "\n";
    return kExitScriptError;
  }
  std::string problem;
  auto frd = solve::readFrd(run.frd.string(), problem);
  if (!frd) {
    err << "featc: error: " << problem << "\n";
    return kExitScriptError;
  }
  auto results = solve::featureResults(*frd, deck.deck->elementFeature, deck.deck->featureNames);
  if (auto failed = solve::writeResultsVtu(*frd, deck.deck->elementFeature, paths.vtu.string())) {
    err << "featc: " << *failed << "\n";
    return kExitScriptError;
  }
  if (args.json) {
    doc["solve"] = {{"solver", executable},
                    {"time_s", jsonNumber(run.seconds)},
                    {"frd", run.frd.string()},
                    {"vtu", paths.vtu.string()}};
    doc["results"] = resultsJson(results);
    out << doc.dump(2) << "\n";
  } else {
    out << "solved with " << executable << " in " << std::setprecision(3) << run.seconds << " s: "
        << run.frd.string() << "\n"
        << resultsTable(results) << "wrote " << paths.vtu.string() << "\n";
  }
  return kExitOk;
}

}  // namespace featc::cli
