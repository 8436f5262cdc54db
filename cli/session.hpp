// An editing session over one script (LANGUAGE.md 5.3): the only place
// besides the command line that keeps state — the script, the edits made to
// it, their undo and redo history, and both views derived from them.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cli/analysis_mesh.hpp"
#include "cli/meshing.hpp"
#include "cli/pipeline.hpp"
#include "mesh/cache.hpp"

namespace featc::cli {

// What an edit did, or why it changed nothing.
struct EditOutcome {
  bool applied = false;
  std::string message;
};

class Session {
 public:
  // Evaluates the script; `loaded()` tells whether it had no errors.
  explicit Session(std::shared_ptr<const SourceFile> source);

  bool loaded() const { return current_.analysed; }
  const Evaluation& current() const { return current_; }
  // The current evaluation with the BRep of `view` built (show, export).
  Evaluation& withShape(View view);

  // set NAME = EXPR | set FEATURE.ARG = EXPR
  EditOutcome setDesign(const std::string& target, const std::string& expression);
  // set analysis FEATURE.ARG = VALUE [via NAME]
  EditOutcome setAnalysis(const std::string& target, double value,
                          const std::optional<std::string>& via);

  bool undo();
  bool redo();

  // What the edits since loading (or the last save) changed in both views.
  std::string changes() const;
  bool hasUnsavedEdits() const { return !edits_.empty(); }

  // Writes the edited values into the script text, keeping everything else
  // of it (comments, layout), through a temporary file renamed into place.
  // Saving over the script itself makes the saved text the new start.
  std::optional<std::string> save(const std::optional<std::string>& path);

  // Meshes the current design, or its analysis view, from scratch and keeps
  // the mesh (written to `output` when given); once a mesh is kept,
  // remeshCurrent brings it up to date after an edit (issue 6). An analysis
  // view with plates or beams is meshed by the mixed mesher, one of solids
  // only as the design. The message is the report, or why it failed.
  EditOutcome meshCurrent(const MeshRequest& request, const std::optional<std::string>& output,
                          View view = View::Design);
  bool hasMesh() const { return mesh_.has_value(); }
  // Called after every iteration of VTM's loop while the design (or an
  // analysis view of solids) is meshed or remeshed; the mixed mesher reports
  // none.
  void setProgress(mesh::ProgressFn progress) { progress_ = std::move(progress); }
  // Remeshes the kept mesh to the current design; on failure the kept mesh
  // stays, and remains what the next remesh starts from.
  EditOutcome remeshCurrent();

 private:
  using Edits = std::map<std::string, std::string>;  // target -> expression text

  std::optional<Evaluation> evaluateWith(const Edits& edits, std::string& problem) const;
  EditOutcome commit(Edits edits, Evaluation evaluation, std::string message);
  std::optional<std::string> designTargetFor(const std::string& target,
                                             const std::optional<std::string>& via,
                                             std::string& problem) const;
  std::string editedText() const;
  EditOutcome meshDesignView(const MeshRequest& request, const std::optional<std::string>& output, bool analysis);
  EditOutcome meshMixedView(const MeshRequest& request, const std::optional<std::string>& output);
  // previous: the kept mesh to remesh from; null: from scratch, when an edit
  // moved the analysis view to the other mesher (its last plate or beam
  // became a solid, or a solid a plate).
  EditOutcome remeshDesign(const MeshedDesign* previous);
  EditOutcome remeshMixed(const MeshedAnalysis* previous);
  // Keep a result's mesh as the one to remesh from, and write it to the
  // kept output: an error when it could not be written, else "wrote OUT"
  // added to `report`.
  std::optional<std::string> keep(const mesh::RemeshResult& result, std::string& report);
  std::optional<std::string> keep(MeshedAnalysis meshed, std::string& report);
  template <class Mesh>
  std::optional<std::string> writeKept(const Mesh& mesh, mesh::CachedMesh cached, std::string& report) const;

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
  void enter(State state, Evaluation evaluation);
  void forgetOldMeshes();

  std::shared_ptr<const SourceFile> source_;
  grammar::Script script_;
  Evaluation original_, current_;
  Edits edits_;
  std::vector<State> undo_, redo_;
  std::optional<KeptMesh> mesh_;
  mesh::ProgressFn progress_;
};

}  // namespace featc::cli
