// The mesh cache `featc mesh` keeps beside its output (docs/session.md):
// the mesh with the script text it was made from and the settings it was
// made with. Meshing an edited script to the same output remeshes from it;
// `--from OLD.feat` remeshes from OLD's mesh (the cache's when it was made
// from OLD's exact text, else OLD meshed from scratch first). A cache that
// cannot be used is a warning, never an error.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "mesh/cache.hpp"
#include "session/evaluation.hpp"
#include "session/meshing.hpp"

namespace featc::session {

// Where a mesh is made and what it may start from.
struct MeshJob {
  std::shared_ptr<const SourceFile> script;
  View view = View::Design;
  MeshRequest request;
  std::string output;
  std::shared_ptr<const SourceFile> from;  // --from OLD.feat; null: the cache beside the output
  bool fromScratch = false;                // --full: ignore the cache
};

// A mesh made for a job (a tet mesh's RemeshResult, a mixed mesh's
// MixedRemeshResult), with what it was remeshed from.
template <class Result>
struct JobMesh {
  Result result;
  std::optional<std::string> remeshedFrom;  // OLD.feat or the cache's path; none: from scratch
  Diagnostics oldDiagnostics;               // --from OLD's
  // OLD's script had errors, or its mesh from scratch failed (`oldFailure`):
  // nothing else was done.
  bool oldFailed = false;
  std::optional<mesh::MeshFailure> oldFailure;
  std::vector<std::string> warnings;  // a cache that could not be used
};
using TetMeshed = JobMesh<mesh::RemeshResult>;
using MixedMeshed = JobMesh<mesh::MixedRemeshResult>;

// The design (or an analysis view of solids) of `evaluation`, the job's
// script evaluated with its BRep, meshed or remeshed as the job says, and
// the cache written beside the job's output once the mesh file is.
TetMeshed meshForJob(const MeshJob& job, Evaluation& evaluation, const mesh::ProgressFn& progress = {});
// The same for an analysis view with plates or beams.
MixedMeshed mixedMeshForJob(const MeshJob& job, Evaluation& evaluation);

// The cache beside the job's output holding `mesh`; a warning when it cannot be written.
std::optional<std::string> writeJobCache(const MeshJob& job, mesh::CachedMesh mesh);

}  // namespace featc::session
