#include "session/session.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/number.hpp"
#include "grammar/parse.hpp"
#include "kernel/expression.hpp"
#include "mesh/writers.hpp"
#include "views/inverse_edit.hpp"

namespace featc::session {

namespace {

// The expression of an edit; null with its syntax errors in `diagnostics`.
grammar::ExprPtr parseEditExpression(const std::string& target, const std::string& text,
                                     Diagnostics& diagnostics) {
  auto source = std::make_shared<const SourceFile>(SourceFile{"set " + target, text});
  auto parsed = grammar::parseExpression(source);
  if (parsed.diagnostics.hasErrors()) diagnostics = parsed.diagnostics;
  return parsed.expr;
}

EditOutcome rejected(std::string problem) { return {false, std::move(problem), {}, std::nullopt}; }

// The script with `edits` as overrides; none when an edit does not parse,
// with its syntax errors in `diagnostics`.
std::optional<Evaluation> evaluateEdits(const grammar::Script& script, const std::map<std::string, std::string>& edits,
                                        Diagnostics& diagnostics) {
  std::vector<kernel::Override> overrides;
  for (const auto& [target, text] : edits) {
    auto expr = parseEditExpression(target, text, diagnostics);
    if (!expr) return std::nullopt;
    overrides.push_back({target, expr});
  }
  return evaluateParsed(script, {.overrides = overrides, .buildGeometry = false});
}

void collectParams(const grammar::Expr& e, std::set<std::string>& names) {
  if (e.kind == grammar::Expr::Kind::Param) names.insert(e.name);
  for (const auto& arg : e.args) collectParams(*arg, names);
}

std::string formatEditValue(double v) { return formatNumber(v, kEditDigits); }

std::size_t offsetOf(const SourceFile& file, SourceLoc loc) {
  std::size_t offset = 0;
  for (std::uint32_t line = 1; line < loc.line; ++line) offset = file.text.find('\n', offset) + 1;
  return offset + loc.col - 1;
}

// Where an expression's text lies in its script: [begin, end).
std::pair<std::size_t, std::size_t> extentOf(const SourceFile& file, const grammar::Expr& expr) {
  return {offsetOf(file, expr.range.begin), offsetOf(file, expr.range.end) + 1};
}

std::string expressionText(const SourceFile& file, const grammar::Expr& expr) {
  auto [begin, end] = extentOf(file, expr);
  return file.text.substr(begin, end - begin);
}

// The analysis view's value of feature `f`'s argument `a`; analysisDims
// gives a dropped dimension as 0.
AnalysisValue analysisValueOf(const Evaluation& e, std::uint32_t f, std::size_t a) {
  const kernel::Feature& feature = e.model.features[f];
  double value = views::analysisDims(feature, e.analysis.features[f])[a].second;
  return value == 0 ? AnalysisValue{feature.args[a].value, true} : AnalysisValue{value, false};
}

// The arguments of feature f that the edits changed, in either view (in
// the analysis view when both states have one).
void featureChanges(const Evaluation& before, const Evaluation& after, std::uint32_t f, std::vector<Change>& out) {
  const auto& is = after.model.features[f];
  bool analysed = before.analysed && after.analysed;
  for (std::size_t a = 0; a < is.args.size(); ++a) {
    Change change{is.name + "." + is.args[a].name, false, before.model.features[f].args[a].value, is.args[a].value};
    if (analysed) {
      change.analysisBefore = analysisValueOf(before, f, a);
      change.analysisAfter = analysisValueOf(after, f, a);
    }
    if (change.designBefore != change.designAfter || change.analysisBefore != change.analysisAfter)
      out.push_back(std::move(change));
  }
}

// The script's text when it can be read; none for a missing file.
std::optional<std::string> textOnDisk(const std::string& path) {
  std::string ignored;
  auto source = readScriptFile(path, ignored);
  if (!source) return std::nullopt;
  return (*source)->text;
}

std::optional<std::string> editOf(const std::map<std::string, std::string>& edits, const std::string& target) {
  auto it = edits.find(target);
  if (it == edits.end()) return std::nullopt;
  return it->second;
}

struct MeshCancelled {};

MeshOutcome refusedBecause(std::string problem) {
  MeshOutcome outcome;
  outcome.problem = std::move(problem);
  return outcome;
}

MeshOutcome cancelledOutcome() {
  MeshOutcome outcome;
  outcome.cancelled = true;
  return outcome;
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

// The script with `edits`; none when an edit does not parse, or when it
// leaves errors in a state that had none, which `outcome` then holds. In a
// state with errors (a script opened with them, repaired one edit at a
// time) the edit is made, and `outcome` holds the errors left.
std::optional<Evaluation> Session::evaluateWith(const Edits& edits, EditOutcome& outcome) const {
  auto e = evaluateEdits(script_, edits, outcome.diagnostics);
  if (!e || e->analysed) return e;
  outcome.diagnostics = diagnosticsOf(*e, View::Analysis);
  if (!current_.analysed) return e;
  outcome.problem = "the edit was not made:";
  return std::nullopt;
}

EditOutcome Session::commit(Edits edits, Evaluation evaluation, EditOutcome outcome) {
  undo_.push_back(leave());
  redo_.clear();
  forgetOldMeshes();
  edits_ = std::move(edits);
  current_ = std::move(evaluation);
  outcome.applied = true;
  return outcome;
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
    return rejected("no parameter or feature argument '" + target + "' in " + source_->path);
  EditOutcome outcome;
  if (!parseEditExpression(target, expression, outcome.diagnostics)) return outcome;
  Edits edits = edits_;
  edits[target] = expression;
  auto e = evaluateWith(edits, outcome);
  if (!e) return outcome;
  return commit(std::move(edits), std::move(*e), std::move(outcome));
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
  Diagnostics ignored;  // a kept edit parsed when it was made
  if (auto it = edits_.find(target); it != edits_.end()) edited = parseEditExpression(target, it->second, ignored);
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
  if (!current_.analysed)
    return rejected("the edit was not made: the analysis view cannot be derived, the script has errors");
  auto dot = target.find('.');
  auto feature = dot == std::string::npos ? std::nullopt
                                          : current_.model.findFeature(target.substr(0, dot));
  if (!feature || !kernel::findOverrideTarget(script_, target))
    return rejected("no feature argument '" + target + "' in " + source_->path);
  std::string arg = target.substr(dot + 1);
  std::string problem;
  auto design = designTargetFor(target, via, problem);
  if (!design) return rejected("the edit was not made: " + problem);

  double start = design->find('.') == std::string::npos
                     ? current_.model.params[current_.model.findParam(*design)->v].value
                     : current_.model.feature(*feature).arg(arg);
  views::InverseProblem inverse{
      [&](double x) -> std::optional<double> {
        Edits trial = edits_;
        trial[*design] = formatEditValue(x);
        EditOutcome ignored;
        auto e = evaluateWith(trial, ignored);
        if (!e) return std::nullopt;
        return views::analysisValue(e->model.feature(*feature), e->analysis.feature(*feature), arg);
      },
      start, value};
  auto solution = views::solveInverse(inverse);
  if (!solution.x) return rejected("the edit was not made: " + solution.failure);

  Edits edits = edits_;
  edits[*design] = formatEditValue(*solution.x);
  EditOutcome outcome;
  auto e = evaluateWith(edits, outcome);
  if (!e) return outcome;
  outcome.solution = AnalysisSolution{*design, *solution.x, solution.method == views::InverseSolution::Method::Exact,
                                      solution.evaluations};
  return commit(std::move(edits), std::move(*e), std::move(outcome));
}

// The edited values that differ between the current edits and `edits`.
std::vector<Step> Session::stepsTo(const Edits& edits) const {
  std::set<std::string> targets;
  for (const Edits* each : {&edits_, &edits})
    for (const auto& [target, text] : *each) targets.insert(target);
  std::vector<Step> steps;
  for (const auto& target : targets) {
    auto from = editOf(edits_, target), to = editOf(edits, target);
    if (from != to)
      steps.push_back({target, from.value_or(scriptExpression(target)), to.value_or(scriptExpression(target))});
  }
  return steps;
}

// Each state in the history parsed when it was made, and is entered as it
// was, errors and all: undo goes back to a script opened with errors too.
std::optional<std::vector<Step>> Session::undo() { return stepInto(undo_, redo_); }

std::optional<std::vector<Step>> Session::redo() { return stepInto(redo_, undo_); }

// Enters the last state of `from`, keeping the current one in `to`.
std::optional<std::vector<Step>> Session::stepInto(std::vector<State>& from, std::vector<State>& to) {
  if (from.empty()) return std::nullopt;
  Diagnostics ignored;
  auto e = evaluateEdits(script_, from.back().edits, ignored);
  if (!e) return std::nullopt;
  auto steps = stepsTo(from.back().edits);
  to.push_back(leave());
  State state = std::move(from.back());
  from.pop_back();
  enter(std::move(state), std::move(*e));
  return steps;
}

std::vector<std::string> Session::editTargets() const {
  std::vector<std::string> targets;
  for (const auto& statement : script_.statements) {
    if (auto* p = std::get_if<grammar::ParamStmt>(&statement)) targets.push_back(p->name.text);
    if (auto* f = std::get_if<grammar::FeatureStmt>(&statement))
      for (const auto& a : f->args) targets.push_back(f->name.text + "." + a.name.text);
  }
  return targets;
}

std::vector<Change> Session::changes() const {
  std::vector<Change> changes;
  for (std::size_t p = 0; p < current_.model.params.size(); ++p) {
    double was = original_.model.params[p].value, is = current_.model.params[p].value;
    if (was != is) changes.push_back({current_.model.params[p].name, true, was, is});
  }
  for (std::uint32_t f = 0; f < current_.model.features.size(); ++f) featureChanges(original_, current_, f, changes);
  return changes;
}

std::string Session::scriptExpression(const std::string& target) const {
  return expressionText(*source_, *kernel::findOverrideTarget(script_, target));
}

std::string Session::editedText() const {
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::string>>> replacements;
  for (const auto& [target, text] : edits_) {
    auto [begin, end] = extentOf(*source_, *kernel::findOverrideTarget(script_, target));
    replacements.push_back({begin, {end, text}});
  }
  std::sort(replacements.rbegin(), replacements.rend());
  std::string result = source_->text;
  for (const auto& [begin, rest] : replacements)
    result.replace(begin, rest.first - begin, rest.second);
  return result;
}

bool Session::savesOverScript(const std::string& path) const {
  std::error_code ignored;  // a file that does not exist is not the script
  return path == source_->path || std::filesystem::equivalent(path, source_->path, ignored);
}

// The script on disk against the text the session read. A file removed
// since holds nothing that saving would lose.
std::optional<SaveConflict> Session::conflictOnDisk() const {
  auto disk = textOnDisk(source_->path);
  if (!disk || *disk == source_->text) return std::nullopt;
  std::istringstream read(source_->text), onDisk(*disk);
  SaveConflict conflict{source_->path};
  for (;;) {
    ++conflict.line;
    std::string a, b;
    bool hasA = static_cast<bool>(std::getline(read, a)), hasB = static_cast<bool>(std::getline(onDisk, b));
    if (hasA && hasB && a == b) continue;
    if (hasA) conflict.readLine = a;
    if (hasB) conflict.diskLine = b;
    return conflict;
  }
}

// `source` becomes the new start: no edits, an empty history. The kept mesh
// stays, so that the next edit (or the remesh after a reload) remeshes it.
void Session::restartFrom(std::shared_ptr<const SourceFile> source) {
  Session restarted(std::move(source));
  restarted.mesh_ = std::move(mesh_);
  restarted.progress_ = std::move(progress_);
  restarted.interrupted_ = std::move(interrupted_);
  *this = std::move(restarted);
}

SaveOutcome Session::save(const std::optional<std::string>& path, bool force) {
  std::string target = path.value_or(source_->path);
  bool overScript = savesOverScript(target);
  if (overScript && !force)
    if (auto conflict = conflictOnDisk()) return {std::nullopt, std::move(conflict)};
  std::string text = editedText();
  if (auto problem = writeAtomically(target, [&](std::ostream& out) { out << text; })) return {problem, {}};
  // Saved over the script, its text holds the edits now.
  if (overScript) restartFrom(std::make_shared<const SourceFile>(SourceFile{source_->path, text}));
  return {};
}

ReloadOutcome Session::reload() {
  ReloadOutcome outcome;
  auto source = readScriptFile(source_->path, outcome.problem);
  if (!source) return outcome;
  Evaluation fresh = evaluateScript(*source, {.overrides = {}, .buildGeometry = false});
  if (!fresh.parsed) {
    outcome.problem = "'" + source_->path + "' has syntax errors now; the session is as it was";
    outcome.diagnostics = diagnosticsOf(fresh, View::Analysis);
    return outcome;
  }
  Edits kept;
  for (const auto& [target, text] : edits_) {
    const grammar::Expr* there = kernel::findOverrideTarget(fresh.script, target);
    if (!there) {
      outcome.unapplied.push_back({target, text, UnappliedEdit::Reason::Gone});
      continue;
    }
    if (std::string now = expressionText(**source, *there); now != scriptExpression(target)) {
      outcome.unapplied.push_back({target, text, UnappliedEdit::Reason::ChangedOnDisk, now});
      continue;
    }
    Edits trial = kept;
    trial[target] = text;
    UnappliedEdit unapplied{target, text, UnappliedEdit::Reason::Errors};
    auto e = evaluateEdits(fresh.script, trial, unapplied.diagnostics);
    if (!e || (!e->analysed && fresh.analysed)) {
      if (e) unapplied.diagnostics = diagnosticsOf(*e, View::Analysis);
      outcome.unapplied.push_back(std::move(unapplied));
      continue;
    }
    kept = std::move(trial);
    fresh = std::move(*e);
    outcome.reapplied.push_back(target);
  }
  restartFrom(*source);
  edits_ = std::move(kept);
  current_ = std::move(fresh);
  outcome.reloaded = true;
  outcome.diagnostics = diagnosticsOf(current_, View::Analysis);
  return outcome;
}

namespace {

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

bool Session::keep(const mesh::RemeshResult& result, MeshOutcome& outcome) {
  mesh_->from = std::make_shared<const MeshedDesign>(keepMesh(current_, result));
  if (!mesh_->output) return true;
  return writeKept(*result.mesh, *result.mesh, outcome);
}

bool Session::keep(MeshedAnalysis meshed, MeshOutcome& outcome) {
  auto kept = std::make_shared<const MeshedAnalysis>(std::move(meshed));
  mesh_->from = kept;
  if (!mesh_->output) return true;
  return writeKept(*kept->result.mesh, static_cast<const mesh::MixedMeshResult&>(kept->result), outcome);
}

// Beside the mesh, the cache that `featc mesh` of the same output remeshes
// from, as after `featc mesh` itself: of the session's script with its
// edits. Failing to write it is a warning, as there.
template <class Mesh>
bool Session::writeKept(const Mesh& mesh, mesh::CachedMesh cached, MeshOutcome& outcome) const {
  const std::string& output = *mesh_->output;
  if (auto problem = mesh::writeMesh(mesh, output, *mesh::meshFormatFor(output))) {
    outcome.problem = *problem;
    return false;
  }
  outcome.wrote = output;
  mesh::MeshCache cache{source_->path, editedText(), mesh_->cacheSettings, std::move(cached)};
  if (auto problem = mesh::writeMeshCache(cache, mesh::meshCachePath(output))) outcome.cacheWarning = *problem;
  return true;
}

// The meshers call it after every VTM iteration: it draws the progress,
// then stops the mesh when the interruption asks, by unwinding out of it.
// The meshers keep nothing beyond a call, so nothing is left half made.
mesh::ProgressFn Session::iterationCallback() const {
  if (!interrupted_) return progress_;
  return [this](const mesh::IterationStats& stats) {
    if (progress_) progress_(stats);
    if (interrupted_()) throw MeshCancelled{};
  };
}

std::optional<std::string> Session::viewErrors(View view) const {
  if (hasView(view)) return std::nullopt;
  return std::string("the ") + (view == View::Design ? "design" : "analysis") + " view of '" + source_->path +
         "' cannot be derived: the script has errors";
}

MeshOutcome Session::meshCurrent(const MeshRequest& request, const std::optional<std::string>& output, View view) {
  if (output && !mesh::meshFormatFor(*output))
    return refusedBecause("unknown mesh format of '" + *output + "' (use .msh, .vtu or .mesh)");
  if (auto errors = viewErrors(view)) return refusedBecause(*errors);
  bool mixed = view == View::Analysis && hasPlatesOrBeams(current_);
  if (view == View::Analysis && !mixed)
    if (auto refusal = omittedFromSolidView(current_)) {
      MeshOutcome outcome;
      outcome.refusal = std::move(refusal);
      return outcome;
    }
  MeshOutcome outcome;
  try {
    outcome = mixed ? meshMixedView(request, output) : meshDesignView(request, output, view == View::Analysis);
  } catch (const MeshCancelled&) {
    return cancelledOutcome();
  }
  if (!outcome.applied) return outcome;
  // The history's meshes were made with other options, or by another mesh.
  for (std::vector<State>* history : {&undo_, &redo_})
    for (State& state : *history) state.mesh = {};
  return outcome;
}

// Edits remesh at the new mesh's density, as the thesis remeshes: a node
// count asked for holds for this design, and an edit that changes the
// volume (or area) by more than some 16 % would otherwise mesh from scratch
// (docs/decisions/0030).
MeshOutcome Session::meshDesignView(const MeshRequest& request, const std::optional<std::string>& output,
                                    bool analysis) {
  auto options = meshOptions(request, current_.abstraction.settings);
  MeshOutcome outcome;
  auto result = meshDesign(current_, options, nullptr, iterationCallback());
  if (!result.mesh) {
    outcome.failure = std::move(result.failure);
    return outcome;
  }
  options.size = result.stats.spacing;  // the field's largest spacing: remeshes keep it
  View view = analysis ? View::Analysis : View::Design;
  mesh_ = KeptMesh{{}, options, mixedOptionsOf(options), output, cacheSettings(view, request), result.stats.seconds,
                   analysis};  // keep() fills in the mesh
  outcome.fullSeconds = result.stats.seconds;
  outcome.applied = keep(result, outcome);
  outcome.tets = std::move(result);
  return outcome;
}

MeshOutcome Session::meshMixedView(const MeshRequest& request, const std::optional<std::string>& output) {
  auto options = mixedMeshOptions(request, current_.abstraction.settings);
  MeshedAnalysis meshed = meshAnalysisToRemesh(current_, options);
  MeshOutcome outcome;
  if (!meshed.result.mesh) {
    outcome.failure = std::move(meshed.result.failure);
    return outcome;
  }
  options.size = meshed.result.stats.spacing;  // edits remesh at this density, as meshDesignView's
  mesh_ = KeptMesh{{}, designOptionsOf(options), options, output, cacheSettings(View::Analysis, request),
                   meshed.result.stats.seconds, true};  // keep() fills in the mesh
  outcome.fullSeconds = meshed.result.stats.seconds;
  outcome.mixed = meshed.result;
  outcome.applied = keep(std::move(meshed), outcome);
  return outcome;
}

MeshOutcome Session::remeshCurrent() {
  MeshOutcome outcome;
  if (!mesh_) outcome = refusedBecause("there is no mesh to remesh: mesh the view first");
  else if (auto errors = viewErrors(mesh_->analysis ? View::Analysis : View::Design)) outcome = refusedBecause(*errors);
  else {
    try {
      outcome = remeshKept();
    } catch (const MeshCancelled&) {
      outcome = cancelledOutcome();
    }
  }
  outcome.afterEdit = true;
  return outcome;
}

MeshOutcome Session::remeshKept() {
  auto* analysis = std::get_if<std::shared_ptr<const MeshedAnalysis>>(&mesh_->from);
  auto* design = std::get_if<std::shared_ptr<const MeshedDesign>>(&mesh_->from);
  if (mesh_->analysis && hasPlatesOrBeams(current_)) return remeshMixed(analysis ? analysis->get() : nullptr);
  if (mesh_->analysis)
    if (auto refusal = omittedFromSolidView(current_)) {
      MeshOutcome outcome;
      outcome.refusal = std::move(refusal);
      return outcome;
    }
  return remeshDesign(design ? design->get() : nullptr);
}

MeshOutcome Session::remeshDesign(const MeshedDesign* previous) {
  MeshOutcome outcome;
  // The kept spacing and seed; the local sizes of the script as it is now
  // (an edit of a parameter may change them).
  mesh_->options.localSizes = meshOptions({}, current_.abstraction.settings).localSizes;
  auto result = meshDesign(current_, mesh_->options, previous, iterationCallback());
  if (!result.mesh) {
    outcome.failure = std::move(result.failure);
    return outcome;
  }
  if (!previous || result.remesh.fromScratch) mesh_->fullSeconds = result.stats.seconds;
  outcome.remeshed = previous != nullptr;
  outcome.fullSeconds = mesh_->fullSeconds;
  outcome.applied = keep(result, outcome);
  outcome.tets = std::move(result);
  return outcome;
}

MeshOutcome Session::remeshMixed(const MeshedAnalysis* previous) {
  MeshedAnalysis meshed = previous ? remeshAnalysis(current_, *previous, mesh_->mixedOptions)
                                   : meshAnalysisToRemesh(current_, mesh_->mixedOptions);
  MeshOutcome outcome;
  if (!meshed.result.mesh) {
    outcome.failure = std::move(meshed.result.failure);
    return outcome;
  }
  if (!previous || meshed.result.remesh.fromScratch) mesh_->fullSeconds = meshed.result.stats.seconds;
  outcome.remeshed = previous != nullptr;
  outcome.fullSeconds = mesh_->fullSeconds;
  outcome.mixed = meshed.result;
  outcome.applied = keep(std::move(meshed), outcome);
  return outcome;
}

}  // namespace featc::session
