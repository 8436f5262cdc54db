// The bed (examples/bed.feat) solved twice with CalculiX at the same element
// size (its `mesh size`, or SIZE): its analysis view (five plates, S6 shells) and
// its 3D design view (the same boards kept solid, VTM tets, C3D10). Both
// carry the script's supports and loads (the bed's: the head and foot boards
// held along their bottom edges or faces, 0.002 N/mm² on the base). Prints nodes, mesh
// time, solve time and the largest displacement of each, and their ratios.
//
//   cmake --build build --target bench_solve && build/bench/bench_solve [BED.feat [SIZE]]
//
// VTM needs elements no larger than the 20 mm boards to recover their faces:
// the bed's own size 25 fails in 3D; the figures in docs/solve.md are at 20.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "base/atomic_file.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"
#include "session/solve_problem.hpp"
#include "solve/deck.hpp"
#include "solve/results.hpp"
#include "solve/run.hpp"

#include "build_info.hpp"  // generated: the commit it is built from

namespace {

using namespace featc;

struct Figures {
  std::size_t cornerNodes = 0, nodes = 0, elements = 0;
  double meshSeconds = 0, solveSeconds = 0, maxDisplacement = 0;
};

Figures meshAndSolve(const std::string& name, const std::string& text, const std::filesystem::path& dir) {
  auto source = std::make_shared<const SourceFile>(SourceFile{name + ".feat", text});
  auto e = session::evaluateScript(source, {.overrides = {}, .buildGeometry = false});
  if (!e.analysed) throw std::runtime_error(formatDiagnostics(session::diagnosticsOf(e, session::View::Analysis)));
  mesh::MixedMeshOptions defaults;
  auto start = std::chrono::steady_clock::now();
  auto meshed = session::meshAnalysis(e, session::mixedMeshOptions({.iterations = defaults.iterations, .seed = defaults.seed}, e.abstraction.settings));
  Figures f;
  f.meshSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!meshed.mesh) throw std::runtime_error(name + ": " + meshed.failure->message);
  auto quadratic = solve::quadraticMesh(*meshed.mesh);
  auto deck = solve::calculixDeck(session::problemOf(e), quadratic);
  if (!deck.deck) throw std::runtime_error(formatDiagnostics(deck.diagnostics));
  std::filesystem::path inp = dir / (name + ".inp");
  if (auto problem = writeAtomically(inp.string(), [&](std::ostream& out) { out << deck.deck->text; })) throw std::runtime_error(*problem);
  auto run = solve::runCalculix(inp);
  if (!run.ok) throw std::runtime_error(name + ": " + run.message);
  std::string error;
  auto frd = solve::readFrd(run.frd.string(), error);
  if (!frd) throw std::runtime_error(error);
  for (const auto& r : solve::featureResults(*frd, deck.deck->elementFeature, deck.deck->featureNames))
    f.maxDisplacement = std::max(f.maxDisplacement, r.maxDisplacement);
  f.cornerNodes = meshed.mesh->points.size();
  f.nodes = quadratic.points.size();
  f.elements = quadratic.elementCount();
  f.solveSeconds = run.seconds;
  return f;
}

void print(const char* view, const Figures& f) {
  std::printf("%-22s %12zu %14zu %10zu %10.2f %10.2f %12.4f\n", view, f.cornerNodes, f.nodes, f.elements,
              f.meshSeconds, f.solveSeconds, f.maxDisplacement);
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("bench_solve, built from %s\n\n", kBuiltFrom);
  std::string path = argc > 1 ? argv[1] : std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  // The design view: the same script with no board abstracted to a plate.
  std::string script = text.str();
  if (argc > 2) script = std::regex_replace(script, std::regex(R"(mesh size [^;]+;)"), "mesh size " + std::string(argv[2]) + ";");
  std::string analysis = script;
  std::string design = std::regex_replace(analysis, std::regex(R"(plate \w+;)"), "");
  auto dir = std::filesystem::temp_directory_path() / ("bench_solve_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  try {
    Figures plates = meshAndSolve("bed_analysis", analysis, dir);
    Figures solids = meshAndSolve("bed_design", design, dir);
    std::printf("%-22s %12s %14s %10s %10s %10s %12s\n", "view", "mesh nodes", "deck nodes", "elements",
                "mesh s", "solve s", "max |u| mm");
    print("analysis (S6 shells)", plates);
    print("design 3D (C3D10)", solids);
    std::printf("ratio design/analysis: mesh nodes %.1f, deck nodes %.1f, mesh time %.1f, solve time %.1f\n",
                double(solids.cornerNodes) / double(plates.cornerNodes), double(solids.nodes) / double(plates.nodes),
                solids.meshSeconds / plates.meshSeconds, solids.solveSeconds / plates.solveSeconds);
    std::printf("decks and results in %s\n", dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
