// An editing session over one script (LANGUAGE.md 5.3): the only place
// besides the command line that keeps state — the script, the edits made to
// it, their undo and redo history with each state's mesh, and both views
// derived from them. Every operation returns what it did as data; the REPL
// (cli/repl.cpp) words it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "base/diagnostics.hpp"
#include "mesh/cache.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"

namespace featc::session {

// The significant digits of a value an edit writes into the script: what a
// person would type, and well inside the precision edits are solved to.
// What shows an edited value uses them too, so that it reads as saved.
constexpr int kEditDigits = 12;

// An analysis edit's solution: the design value it set, and how it was found.
struct AnalysisSolution {
  std::string designTarget;  // the parameter or feature argument changed
  double designValue = 0;
  bool exact = false;        // solved exactly, else by nlopt
  int evaluations = 0;       // derivations of the views it took
};

// What an edit did, or why it changed nothing: `problem` (may be empty)
// followed by the edited script's `diagnostics`.
struct EditOutcome {
  bool applied = false;
  std::string problem;
  Diagnostics diagnostics;
  std::optional<AnalysisSolution> solution;  // an applied analysis edit's
};

// A feature argument's value in the analysis view: its adjusted extent, or
// for a dimension the view drops (a plate's thickness) the design value,
// which the analysis keeps as an input.
struct AnalysisValue {
  double value = 0;
  bool dropped = false;
  friend bool operator==(const AnalysisValue&, const AnalysisValue&) = default;
};

// A value the edits since loading (or the last save) changed: a parameter's,
// or a feature argument's in both views.
struct Change {
  std::string name;  // "t", or "rail.height"
  bool parameter = false;
  double designBefore = 0, designAfter = 0;
  // Feature arguments of states that both have an analysis view.
  std::optional<AnalysisValue> analysisBefore, analysisAfter;
};

// An edited value that undo or redo changed: its expression before and
// after the step (the script's own where no edit held it).
struct Step {
  std::string target;
  std::string from, to;
};

// The script on disk is not the text the session read: another editor
// changed it, and saving over it would lose that change. Named by the first
// line that differs, as each text has it (none past a text's end).
struct SaveConflict {
  std::string path;
  std::size_t line = 0;  // 1-based
  std::optional<std::string> readLine, diskLine;
};

struct SaveOutcome {
  std::optional<std::string> problem;    // the file could not be written
  std::optional<SaveConflict> conflict;  // refused, nothing written
  bool saved() const { return !problem && !conflict; }
};

// An edit that reload did not re-apply to the script read again, and why.
struct UnappliedEdit {
  enum class Reason {
    Gone,           // the script has no such parameter or argument now
    ChangedOnDisk,  // the other editor changed the same expression: theirs is kept
    Errors,         // with the script read again, the edit gives errors
  };
  std::string target, expression;
  Reason reason = Reason::Gone;
  std::string now;          // ChangedOnDisk: the script's expression now
  Diagnostics diagnostics;  // Errors: the errors it gives
};

struct ReloadOutcome {
  bool reloaded = false;
  // Not reloaded, the session unchanged: why (the file cannot be read, or
  // has syntax errors, which `diagnostics` holds).
  std::string problem;
  Diagnostics diagnostics;
  std::vector<std::string> reapplied;  // the edits' targets
  std::vector<UnappliedEdit> unapplied;
};

// What a mesh or remesh did, or why it made none.
struct MeshOutcome {
  bool applied = false;
  std::optional<mesh::MeshFailure> failure;  // the mesher's
  std::optional<Diagnostic> refusal;         // the view cannot be meshed (a limitation of the model)
  std::string problem;                       // any other reason (a format, a file that cannot be written)
  // Applied: the mesh, of the design or an analysis view of solids (tets),
  // or of an analysis view with plates or beams (mixed).
  std::optional<mesh::RemeshResult> tets;
  std::optional<mesh::MixedRemeshResult> mixed;
  // remeshCurrent's: the kept mesh brought up to date after an edit.
  bool afterEdit = false;
  // A remesh from the kept mesh; false for the first mesh and after an edit
  // moved the analysis view to the other mesher.
  bool remeshed = false;
  double fullSeconds = 0;            // how long the last mesh from scratch took
  std::optional<std::string> wrote;  // the output written
  std::optional<std::string> cacheWarning;  // the cache beside it could not be written
  // Stopped by the interruption (setInterruption): nothing was meshed and
  // the kept mesh is as it was.
  bool cancelled = false;
};

class Session {
 public:
  // Evaluates the script. A script with errors in its model (a bad
  // dimension, an unknown face, a cycle of parameters) opens too, so that
  // edits can repair it; one with syntax errors does not (`parsed()`): the
  // edits replace the script's expressions, which takes a parsed script.
  explicit Session(std::shared_ptr<const SourceFile> source);

  bool parsed() const { return original_.parsed; }
  // Both views derived without errors.
  bool loaded() const { return current_.analysed; }
  // Whether the current state has `view`: the design view once the model is
  // placed, the analysis view once it is derived too.
  bool hasView(View view) const { return view == View::Design ? current_.placed : current_.analysed; }
  const Evaluation& current() const { return current_; }
  // The current evaluation with the BRep of `view` built (show, export), of
  // a state that has the view.
  Evaluation& withShape(View view);

  // set NAME = EXPR | set FEATURE.ARG = EXPR. An edit that leaves errors is
  // made only in a state that has errors already (a script opened with
  // them), whose remaining errors the outcome's diagnostics then hold.
  EditOutcome setDesign(const std::string& target, const std::string& expression);
  // set analysis FEATURE.ARG = VALUE [via NAME], in a state with an analysis view.
  EditOutcome setAnalysis(const std::string& target, double value, const std::optional<std::string>& via);

  // The edited values each step changed; none when there is nothing to undo or redo.
  std::optional<std::vector<Step>> undo();
  std::optional<std::vector<Step>> redo();

  std::vector<Change> changes() const;
  bool hasUnsavedEdits() const { return !edits_.empty(); }
  // What `set` can edit: the script's parameters and FEATURE.ARG names.
  std::vector<std::string> editTargets() const;

  // Writes the edited values into the script text, keeping everything else
  // of it (comments, layout), through a temporary file renamed into place.
  // Saving over the script itself makes the saved text the new start; it is
  // refused when another editor changed the file since the session read it,
  // unless `force`d.
  SaveOutcome save(const std::optional<std::string>& path, bool force = false);
  // Reads the script again and re-applies the edits that still apply: their
  // target is still there, with the expression the session read (the other
  // editor's change wins), and they give no errors. The reloaded text is
  // the new start, with an empty history; the kept mesh stays, to remesh.
  ReloadOutcome reload();

  // Meshes the current design, or its analysis view, from scratch and keeps
  // the mesh (written to `output` when given, with the cache `featc mesh`
  // remeshes from); once a mesh is kept, remeshCurrent brings it up to date
  // after an edit. An analysis view with plates or beams is meshed by the
  // mixed mesher, one of solids only as the design.
  MeshOutcome meshCurrent(const MeshRequest& request, const std::optional<std::string>& output,
                          View view = View::Design);
  bool hasMesh() const { return mesh_.has_value(); }
  // Called after every iteration of VTM's loop while the design (or an
  // analysis view of solids) is meshed or remeshed; the mixed mesher reports
  // none.
  void setProgress(mesh::ProgressFn progress) { progress_ = std::move(progress); }
  // Asked after every such iteration: true stops the mesh or remesh, which
  // then makes nothing (MeshOutcome::cancelled). The mixed mesher's plates
  // and beams are meshed without a stop.
  void setInterruption(std::function<bool()> interrupted) { interrupted_ = std::move(interrupted); }
  // Remeshes the kept mesh to the current design; on failure the kept mesh
  // stays, and remains what the next remesh starts from.
  MeshOutcome remeshCurrent();

 private:
  using Edits = std::map<std::string, std::string>;  // target -> expression text

  std::optional<Evaluation> evaluateWith(const Edits& edits, EditOutcome& outcome) const;
  std::vector<Step> stepsTo(const Edits& edits) const;
  std::string scriptExpression(const std::string& target) const;
  std::optional<SaveConflict> conflictOnDisk() const;
  bool savesOverScript(const std::string& path) const;
  void restartFrom(std::shared_ptr<const SourceFile> source);
  mesh::ProgressFn iterationCallback() const;
  // Why `view` cannot be meshed: the current state does not have it.
  std::optional<std::string> viewErrors(View view) const;
  EditOutcome commit(Edits edits, Evaluation evaluation, EditOutcome outcome);
  std::optional<std::string> designTargetFor(const std::string& target, const std::optional<std::string>& via,
                                             std::string& problem) const;
  std::string editedText() const;
  MeshOutcome meshDesignView(const MeshRequest& request, const std::optional<std::string>& output, bool analysis);
  MeshOutcome meshMixedView(const MeshRequest& request, const std::optional<std::string>& output);
  // previous: the kept mesh to remesh from; null: from scratch, when an edit
  // moved the analysis view to the other mesher (its last plate or beam
  // became a solid, or a solid a plate).
  MeshOutcome remeshKept();
  MeshOutcome remeshDesign(const MeshedDesign* previous);
  MeshOutcome remeshMixed(const MeshedAnalysis* previous);
  // Keep a result's mesh as the one to remesh from, and write it to the
  // kept output (recorded in `outcome`); false when it could not be written.
  bool keep(const mesh::RemeshResult& result, MeshOutcome& outcome);
  bool keep(MeshedAnalysis meshed, MeshOutcome& outcome);
  template <class Mesh>
  bool writeKept(const Mesh& mesh, mesh::CachedMesh cached, MeshOutcome& outcome) const;

  // What a remesh starts from: a mesh of the design (VTM) or of an analysis
  // view with plates or beams (the mixed mesher), with the model it was
  // made of; none for a history state whose mesh was forgotten.
  using Remeshable =
      std::variant<std::monostate, std::shared_ptr<const MeshedDesign>, std::shared_ptr<const MeshedAnalysis>>;
  struct KeptMesh {
    Remeshable from;
    mesh::MeshOptions options;            // of a design mesh
    mesh::MixedMeshOptions mixedOptions;  // of an analysis view's
    std::optional<std::string> output;    // rewritten after every remesh, with its cache
    std::string cacheSettings;            // the cache's: those of `featc mesh` with the same flags
    double fullSeconds = 0;               // how long the last mesh from scratch took
    bool analysis = false;                // of the analysis view: both options are set
  };
  // A state of the history: its edits, and the mesh kept when it was left,
  // which undo and redo remesh from: a state's own mesh comes back as it
  // was, without a remesh (nothing changed).
  struct State {
    Edits edits;
    Remeshable mesh;
  };
  State leave() const;
  std::optional<std::vector<Step>> stepInto(std::vector<State>& from, std::vector<State>& to);
  void enter(State state, Evaluation evaluation);
  void forgetOldMeshes();

  std::shared_ptr<const SourceFile> source_;
  grammar::Script script_;
  Evaluation original_, current_;
  Edits edits_;
  std::vector<State> undo_, redo_;
  std::optional<KeptMesh> mesh_;
  mesh::ProgressFn progress_;
  std::function<bool()> interrupted_;
};

}  // namespace featc::session
