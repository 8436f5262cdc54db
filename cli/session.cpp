#include "cli/session.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/number.hpp"
#include "cli/report.hpp"
#include "grammar/parse.hpp"
#include "kernel/expression.hpp"
#include "mesh/writers.hpp"
#include "views/inverse_edit.hpp"

namespace featc::cli {

namespace {

grammar::ExprPtr parseEditExpression(const std::string& target, const std::string& text,
                                     std::string& problem) {
  auto source = std::make_shared<const SourceFile>(SourceFile{"set " + target, text});
  auto parsed = grammar::parseExpression(source);
  if (parsed.diagnostics.hasErrors()) problem = formatDiagnostics(parsed.diagnostics);
  return parsed.expr;
}

void collectParams(const grammar::Expr& e, std::set<std::string>& names) {
  if (e.kind == grammar::Expr::Kind::Param) names.insert(e.name);
  for (const auto& arg : e.args) collectParams(*arg, names);
}

// Twelve significant digits: what a person would type, and well inside the
// precision the edits are solved to.
std::string formatEditValue(double v) { return formatNumber(v, 12); }

std::size_t offsetOf(const SourceFile& file, SourceLoc loc) {
  std::size_t offset = 0;
  for (std::uint32_t line = 1; line < loc.line; ++line) offset = file.text.find('\n', offset) + 1;
  return offset + loc.col - 1;
}

std::string featureChanges(const Evaluation& before, const Evaluation& after, std::uint32_t i) {
  const auto& was = before.model.features[i];
  const auto& is = after.model.features[i];
  auto wasAnalysis = views::analysisDims(was, before.analysis.features[i]);
  auto isAnalysis = views::analysisDims(is, after.analysis.features[i]);
  std::string text;
  for (std::size_t a = 0; a < is.args.size(); ++a) {
    double d0 = was.args[a].value, d1 = is.args[a].value;
    double a0 = wasAnalysis[a].second, a1 = isAnalysis[a].second;
    if (d0 == d1 && a0 == a1) continue;
    text += "  " + is.name + "." + is.args[a].name + ": design " + formatNumber(d0) +
            " -> " + formatNumber(d1) + ", analysis " + formatNumber(a0) + " -> " +
            formatNumber(a1) + "\n";
  }
  return text;
}

}  // namespace

Session::Session(std::shared_ptr<const SourceFile> source)
    : source_(source), original_(evaluateScript(source, {.overrides = {}, .buildGeometry = false})) {
  script_ = original_.script;
  current_ = original_;
}

Evaluation& Session::withShape(View view) {
  viewShape(current_, view);
  return current_;
}

std::optional<Evaluation> Session::evaluateWith(const Edits& edits, std::string& problem) const {
  std::vector<kernel::Override> overrides;
  for (const auto& [target, text] : edits) {
    auto expr = parseEditExpression(target, text, problem);
    if (!expr) return std::nullopt;
    overrides.push_back({target, expr});
  }
  auto e = evaluateParsed(script_, {.overrides = overrides, .buildGeometry = false});
  if (e.diagnostics.hasErrors()) {
    problem = formatDiagnostics(e.diagnostics);
    return std::nullopt;
  }
  return e;
}

EditOutcome Session::commit(Edits edits, Evaluation evaluation, std::string message) {
  undo_.push_back(leave());
  redo_.clear();
  forgetOldMeshes();
  edits_ = std::move(edits);
  current_ = std::move(evaluation);
  return {true, std::move(message)};
}

Session::State Session::leave() const { return {edits_, mesh_ ? mesh_->from : Remeshable{}}; }

void Session::enter(State state, Evaluation evaluation) {
  edits_ = std::move(state.edits);
  current_ = std::move(evaluation);
  if (mesh_ && !std::holds_alternative<std::monostate>(state.mesh)) mesh_->from = std::move(state.mesh);
}

// A mesh of 100,000 nodes takes some 15 MB: the history keeps the meshes of
// its last kMeshedStates states; undoing further remeshes.
void Session::forgetOldMeshes() {
  constexpr std::size_t kMeshedStates = 16;
  for (std::size_t i = 0; i + kMeshedStates < undo_.size(); ++i) undo_[i].mesh = {};
}

EditOutcome Session::setDesign(const std::string& target, const std::string& expression) {
  if (!kernel::findOverrideTarget(script_, target))
    return {false, "no parameter or feature argument '" + target + "' in " + source_->path};
  std::string problem;
  if (!parseEditExpression(target, expression, problem)) return {false, problem};
  Edits edits = edits_;
  edits[target] = expression;
  auto e = evaluateWith(edits, problem);
  if (!e) return {false, "the edit was not made:\n" + problem};
  return commit(std::move(edits), std::move(*e), target + " = " + expression);
}

// The design value an analysis edit changes: `via NAME`, the feature
// argument itself when it is a plain number, or the only model parameter its
// formula references.
std::optional<std::string> Session::designTargetFor(const std::string& target,
                                                    const std::optional<std::string>& via,
                                                    std::string& problem) const {
  if (via) {
    if (!current_.model.findParam(*via)) {
      problem = "'" + *via + "' is not a model parameter";
      return std::nullopt;
    }
    return via;
  }
  grammar::ExprPtr edited;
  if (auto it = edits_.find(target); it != edits_.end())
    edited = parseEditExpression(target, it->second, problem);
  const grammar::Expr* expr = edited ? edited.get() : kernel::findOverrideTarget(script_, target);
  if (expr->kind == grammar::Expr::Kind::Number) return target;
  std::set<std::string> params;
  collectParams(*expr, params);
  if (params.size() == 1) return *params.begin();
  std::string candidates;
  for (const auto& p : params) candidates += (candidates.empty() ? "" : ", ") + p;
  problem = params.empty()
                ? "'" + target + "' is a formula without model parameters; edit what it refers to"
                : "'" + target + "' depends on " + candidates + ": say which with 'via NAME'";
  return std::nullopt;
}

EditOutcome Session::setAnalysis(const std::string& target, double value,
                                 const std::optional<std::string>& via) {
  auto dot = target.find('.');
  auto feature = dot == std::string::npos ? std::nullopt
                                          : current_.model.findFeature(target.substr(0, dot));
  if (!feature || !kernel::findOverrideTarget(script_, target))
    return {false, "no feature argument '" + target + "' in " + source_->path};
  std::string arg = target.substr(dot + 1);
  std::string problem;
  auto design = designTargetFor(target, via, problem);
  if (!design) return {false, "the edit was not made: " + problem};

  double start = design->find('.') == std::string::npos
                     ? current_.model.params[current_.model.findParam(*design)->v].value
                     : current_.model.feature(*feature).arg(arg);
  views::InverseProblem inverse{
      [&](double x) -> std::optional<double> {
        Edits trial = edits_;
        trial[*design] = formatEditValue(x);
        std::string ignored;
        auto e = evaluateWith(trial, ignored);
        if (!e) return std::nullopt;
        return views::analysisValue(e->model.feature(*feature), e->analysis.feature(*feature), arg);
      },
      start, value};
  auto solution = views::solveInverse(inverse);
  if (!solution.x) return {false, "the edit was not made: " + solution.failure};

  Edits edits = edits_;
  edits[*design] = formatEditValue(*solution.x);
  auto e = evaluateWith(edits, problem);
  if (!e) return {false, "the edit was not made:\n" + problem};
  const char* method = solution.method == views::InverseSolution::Method::Exact ? "exact" : "nlopt";
  return commit(std::move(edits), std::move(*e),
                "analysis " + target + " = " + formatNumber(value) + " by " + *design +
                    " = " + formatEditValue(*solution.x) + " (" + method + ", " +
                    std::to_string(solution.evaluations) + " derivations)");
}

bool Session::undo() {
  if (undo_.empty()) return false;
  std::string problem;
  auto e = evaluateWith(undo_.back().edits, problem);
  if (!e) return false;  // every state in the history was valid when made
  redo_.push_back(leave());
  State state = std::move(undo_.back());
  undo_.pop_back();
  enter(std::move(state), std::move(*e));
  return true;
}

bool Session::redo() {
  if (redo_.empty()) return false;
  std::string problem;
  auto e = evaluateWith(redo_.back().edits, problem);
  if (!e) return false;
  undo_.push_back(leave());
  State state = std::move(redo_.back());
  redo_.pop_back();
  enter(std::move(state), std::move(*e));
  return true;
}

std::string Session::changes() const {
  std::string text;
  for (std::size_t p = 0; p < current_.model.params.size(); ++p) {
    double was = original_.model.params[p].value, is = current_.model.params[p].value;
    if (was != is)
      text += "  param " + current_.model.params[p].name + ": " + formatNumber(was) +
              " -> " + formatNumber(is) + "\n";
  }
  for (std::uint32_t f = 0; f < current_.model.features.size(); ++f)
    text += featureChanges(original_, current_, f);
  return text.empty() ? "no changes\n" : text;
}

std::string Session::editedText() const {
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::string>>> replacements;
  for (const auto& [target, text] : edits_) {
    const grammar::Expr* expr = kernel::findOverrideTarget(script_, target);
    std::size_t begin = offsetOf(*source_, expr->range.begin);
    std::size_t end = offsetOf(*source_, expr->range.end) + 1;
    replacements.push_back({begin, {end, text}});
  }
  std::sort(replacements.rbegin(), replacements.rend());
  std::string result = source_->text;
  for (const auto& [begin, rest] : replacements)
    result.replace(begin, rest.first - begin, rest.second);
  return result;
}

std::optional<std::string> Session::save(const std::optional<std::string>& path) {
  std::string target = path.value_or(source_->path);
  std::string text = editedText();
  if (auto problem = writeAtomically(target, [&](std::ostream& out) { out << text; })) return problem;
  if (target != source_->path) return std::nullopt;
  // The saved script is the new start: its text holds the edits now. The
  // kept mesh is the mesh of the same design, so edits go on remeshing it.
  Session reloaded(std::make_shared<const SourceFile>(SourceFile{source_->path, text}));
  reloaded.mesh_ = std::move(mesh_);
  reloaded.progress_ = std::move(progress_);
  *this = std::move(reloaded);
  return std::nullopt;
}

namespace {

std::string failureMessage(const std::string& error, const std::string& hint) {
  return error + (hint.empty() ? "" : "\n  hint: " + hint);
}

// The options of the analysis view's other mesher, for an edit that moves
// the view to it: the same spacing, iterations and seed.
mesh::MixedMeshOptions mixedOptionsOf(const mesh::MeshOptions& vtm) {
  mesh::MixedMeshOptions o;
  o.size = vtm.size;  // unset for graded sizing: then the node count
  o.nodes = vtm.vtm.nodes;
  o.iterations = vtm.vtm.iterations;
  o.seed = vtm.vtm.seed;
  return o;
}

mesh::MeshOptions designOptionsOf(const mesh::MixedMeshOptions& mixed) {
  mesh::MeshOptions o;
  o.size = mixed.size;
  o.vtm.nodes = mixed.nodes;
  o.vtm.iterations = mixed.iterations;
  o.vtm.seed = mixed.seed;
  return o;
}

}  // namespace

std::optional<std::string> Session::keep(const mesh::RemeshResult& result, std::string& report) {
  mesh_->from = std::make_shared<const MeshedDesign>(keepMesh(current_, result));
  if (!mesh_->output) return std::nullopt;
  return writeKept(*result.mesh, *result.mesh, report);
}

std::optional<std::string> Session::keep(MeshedAnalysis meshed, std::string& report) {
  auto kept = std::make_shared<const MeshedAnalysis>(std::move(meshed));
  mesh_->from = kept;
  if (!mesh_->output) return std::nullopt;
  return writeKept(*kept->result.mesh, static_cast<const mesh::MixedMeshResult&>(kept->result), report);
}

// Beside the mesh, the cache that `featc mesh` of the same output remeshes
// from, as after `featc mesh` itself: of the session's script with its
// edits. Failing to write it is a warning, as there.
template <class Mesh>
std::optional<std::string> Session::writeKept(const Mesh& mesh, mesh::CachedMesh cached, std::string& report) const {
  const std::string& output = *mesh_->output;
  if (auto problem = mesh::writeMesh(mesh, output, *mesh::meshFormatFor(output))) return problem;
  report += "wrote " + output + "\n";
  mesh::MeshCache cache{source_->path, editedText(), mesh_->cacheSettings, std::move(cached)};
  if (auto problem = mesh::writeMeshCache(cache, mesh::meshCachePath(output)))
    report += "warning: " + *problem + " (the next featc mesh of " + output + " meshes from scratch)\n";
  return std::nullopt;
}

EditOutcome Session::meshCurrent(const MeshRequest& request, const std::optional<std::string>& output, View view) {
  if (output && !mesh::meshFormatFor(*output))
    return {false, "unknown mesh format of '" + *output + "' (use .msh, .vtu or .mesh)"};
  bool mixed = view == View::Analysis && hasPlatesOrBeams(current_);
  if (view == View::Analysis && !mixed)
    if (auto problem = omittedFromSolidView(current_)) return {false, *problem};
  EditOutcome outcome =
      mixed ? meshMixedView(request, output) : meshDesignView(request, output, view == View::Analysis);
  if (!outcome.applied) return outcome;
  // The history's meshes were made with other options, or by another mesh.
  for (std::vector<State>* history : {&undo_, &redo_})
    for (State& state : *history) state.mesh = {};
  return outcome;
}

// Edits remesh at the new mesh's density, as the thesis remeshes: a node
// count asked for holds for this design, and an edit that changes the
// volume (or area) by more than some 16 % would otherwise mesh from scratch.
EditOutcome Session::meshDesignView(const MeshRequest& request, const std::optional<std::string>& output,
                                    bool analysis) {
  auto options = meshOptions(request, current_.abstraction.settings);
  auto result = meshDesign(current_, options, nullptr, progress_);
  if (!result.mesh) return {false, failureMessage(result.error, result.hint)};
  if (!options.vtm.graded) options.size = result.stats.spacing;
  View view = analysis ? View::Analysis : View::Design;
  mesh_ = KeptMesh{{}, options, mixedOptionsOf(options), output, cacheSettings(view, request), result.stats.seconds,
                   analysis};  // keep() fills in the mesh
  std::string message = meshSummary(current_.source->path, result);
  if (auto problem = keep(result, message)) return {false, *problem};
  return {true, message};
}

EditOutcome Session::meshMixedView(const MeshRequest& request, const std::optional<std::string>& output) {
  if (request.graded)
    return {false, "--graded applies to tet meshes; the analysis view of '" + current_.source->path +
                       "' has plates or beams"};
  auto options = analysisMeshOptions(current_, request.nodes, request.size, request.iterations, request.seed);
  MeshedAnalysis meshed = meshAnalysisToRemesh(current_, options);
  if (!meshed.result.mesh) return {false, failureMessage(meshed.result.error, meshed.result.hint)};
  options.size = meshed.result.stats.spacing;  // edits remesh at this density, as meshDesignView's
  mesh_ = KeptMesh{{}, designOptionsOf(options), options, output, cacheSettings(View::Analysis, request),
                   meshed.result.stats.seconds, true};  // keep() fills in the mesh
  std::string message = mixedMeshSummary(current_.source->path, meshed.result);
  if (auto problem = keep(std::move(meshed), message)) return {false, *problem};
  return {true, message};
}

EditOutcome Session::remeshCurrent() {
  auto* analysis = std::get_if<std::shared_ptr<const MeshedAnalysis>>(&mesh_->from);
  auto* design = std::get_if<std::shared_ptr<const MeshedDesign>>(&mesh_->from);
  if (mesh_->analysis && hasPlatesOrBeams(current_)) return remeshMixed(analysis ? analysis->get() : nullptr);
  if (mesh_->analysis)
    if (auto problem = omittedFromSolidView(current_)) return {false, "the remesh failed: " + *problem};
  return remeshDesign(design ? design->get() : nullptr);
}

EditOutcome Session::remeshDesign(const MeshedDesign* previous) {
  auto result = meshDesign(current_, mesh_->options, previous, progress_);
  if (!result.mesh) return {false, "the remesh failed: " + failureMessage(result.error, result.hint)};
  std::ostringstream message;
  message.precision(4);
  const mesh::QualityReport& q = result.quality;
  if (previous) message << remeshSummary(result.remesh);
  else message << "meshed from scratch (the analysis view has no plates or beams now) in " << result.stats.seconds << " s\n";
  if (!previous || result.remesh.full) mesh_->fullSeconds = result.stats.seconds;
  message << "  " << result.mesh->points.size() << " nodes, " << result.mesh->tets.size()
          << " tets, q min " << q.qMin << " mean " << q.qMean << "; the last full mesh took " << mesh_->fullSeconds
          << " s\n";
  std::string report = message.str();
  if (auto problem = keep(result, report)) return {false, *problem};
  return {true, report};
}

EditOutcome Session::remeshMixed(const MeshedAnalysis* previous) {
  MeshedAnalysis meshed = previous ? remeshAnalysis(current_, *previous, mesh_->mixedOptions)
                                   : meshAnalysisToRemesh(current_, mesh_->mixedOptions);
  const mesh::MixedRemeshResult& r = meshed.result;
  if (!r.mesh) return {false, "the remesh failed: " + failureMessage(r.error, r.hint)};
  std::ostringstream message;
  message.precision(4);
  if (previous) message << remeshSummary(r.remesh);
  else message << "meshed from scratch (the analysis view has plates or beams now) in " << r.stats.seconds << " s\n";
  if (!previous || r.remesh.full) mesh_->fullSeconds = r.stats.seconds;
  message << "  " << r.mesh->points.size() << " nodes, " << r.mesh->tets.size()
          << " tets, " << r.mesh->triangles.size() << " triangles, " << r.mesh->segments.size()
          << " segments, triangle q min " << r.stats.triangleQMin << " mean " << r.stats.triangleQMean
          << "; the last full mesh took " << mesh_->fullSeconds << " s\n";
  std::string report = message.str();
  if (auto problem = keep(std::move(meshed), report)) return {false, *problem};
  return {true, report};
}

}  // namespace featc::cli
