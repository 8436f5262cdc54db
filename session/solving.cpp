#include "session/solving.hpp"

#include "base/atomic_file.hpp"
#include "session/meshing.hpp"
#include "session/solve_problem.hpp"

namespace featc::session {

namespace fs = std::filesystem;

fs::path defaultDeckPath(const Evaluation& e) {
  fs::path script(e.source->path);
  std::string stem = script.stem().string();
  return script.parent_path() / (stem + ".ccx") / (stem + ".inp");
}

Diagnostics missingForSolve(const Evaluation& e) { return solve::missingForSolve(problemOf(e)); }

SolveOutcome meshAndSolve(Evaluation& e, const SolveRequest& request) {
  SolveOutcome o;
  if (!hasPlatesOrBeams(e) && (o.refusal = omittedFromSolidView(e))) return o;
  o.missing = missingForSolve(e);
  if (o.missing.hasErrors()) return o;
  o.mesh = meshAnalysis(e, mixedMeshOptions({}, e.abstraction.settings));
  if (!o.mesh.mesh) return o;
  o.quadratic = solve::quadraticMesh(*o.mesh.mesh);
  solve::DeckResult deck = solve::calculixDeck(problemOf(e), *o.quadratic);
  o.deckDiagnostics = std::move(deck.diagnostics);
  if (!deck.deck) return o;
  std::error_code ignored;  // a directory that cannot be made fails the write, which says so
  if (!request.deck.parent_path().empty()) fs::create_directories(request.deck.parent_path(), ignored);
  o.deckWriteProblem =
      writeAtomically(request.deck.string(), [&](std::ostream& out) { out << deck.deck->text; });
  if (o.deckWriteProblem || !request.solve) return o;

  fs::remove(request.vtu, ignored);  // an earlier solve's results, which this one replaces
  o.run = solve::runCalculix(request.deck, request.executable);
  if (!o.run->ok) return o;
  std::string problem;
  auto frd = solve::readFrd(o.run->frd.string(), problem);
  if (!frd) {
    o.frdProblem = problem;
    return o;
  }
  o.results = solve::featureResults(*frd, deck.deck->elementFeature, deck.deck->featureNames);
  o.vtuProblem = solve::writeResultsVtu(*frd, deck.deck->elementFeature, request.vtu.string());
  return o;
}

}  // namespace featc::session
