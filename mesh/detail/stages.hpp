// The stages of meshSolid that remeshSolid (mesh/remesh.cpp) shares: the node
// target, the boundary and domain, and everything after the optimisation
// (extraction, boundary check, improvement, attributes, quality).
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/detail/vtm.hpp"
#include "mesh/domain.hpp"
#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"

namespace featc::mesh {

// Records each stage's time and count in MeshStats::stages.
class StageTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StageTimer(MeshStats& stats) : stats_(stats) {}
  void done(Stage stage, std::size_t count, std::string what) {
    auto now = Clock::now();
    stats_.stages.push_back({stage, std::chrono::duration<double>(now - last_).count(), count, std::move(what)});
    last_ = now;
  }
  double total() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  MeshStats& stats_;
  Clock::time_point start_ = Clock::now(), last_ = start_;
};

// The local sizes a mesh made with `options` follows and records: none
// for uniform sizing.
inline std::vector<LocalSize> localSizesOf(const MeshOptions& options) {
  return options.vtm.graded ? options.localSizes : std::vector<LocalSize>{};
}

// A value for a message, to three significant digits.
std::string number(double value);

// The node count `options` asks for over result.stats.modelVolume; empty
// with result.failure set when it is not a valid one.
std::optional<std::size_t> nodeTarget(const MeshOptions& options, MeshResult& result);

// What the stages mesh: the domain, sampled for its sizing field, and the
// node count (the one asked for, or with a graded field what the field asks).
struct MeshDomain {
  Domain domain;
  SizingField sizing;
  std::optional<GradedCells> cells;  // a graded field's distribution cells
  std::size_t nodes = 0;
};

// The boundary triangulation at result.stats.spacing, the checks before
// optimisation (cusps, too fine for the spacing; failures name the feature
// there), the domain and, with options.vtm.graded, its sizing field. Empty
// with result.failure set on failure.
std::optional<MeshDomain> domainStage(const DomainSource& solid, std::size_t nodes, const MeshOptions& options,
                                      MeshResult& result, StageTimer& timer);

// meshSolid after its domain stage: distribution, optimisation and
// finishStages on what domainStage built.
void meshOnDomain(const MeshDomain& domain, const MeshOptions& options, const ProgressFn& progress,
                  MeshResult& result, StageTimer& timer);

// Extraction, boundary check, improvement, attributes and quality of the
// optimised nodes into result.mesh and result.quality; false with
// result.failure set on failure.
bool finishStages(const MeshDomain& domain, const OptimisedNodes& optimised, const MeshOptions& options,
                  MeshResult& result, StageTimer& timer);

// What a remesh reused of the previous mesh (thesis 6.8), for
// finishSplicedStages: see SpliceInput (mesh/detail/splice.hpp). Indices
// of the optimised nodes.
struct ReusedConnectivity {
  const TetMesh& previous;
  std::vector<Tet> mapped;                // per previous tet
  std::vector<std::uint32_t> previousOf;  // per node
  // Per node: its layer counted from the changed nodes (0: not reused, or
  // a node of a previous tet that cannot be kept) in steps of about a mesh
  // edge, up to the given layer; SIZE_MAX beyond. Counted for each zone
  // tried, as most splices need only the first.
  std::function<std::vector<std::size_t>(std::size_t layers)> layers;
};

// The zones finishSplicedStages tries, in layers: the Delaunay
// triangulation over the nodes within `zone`, new tets within `core`
// (docs/decisions/0011); then the whole mesh.
struct SpliceZone {
  std::size_t zone, core;
};
inline constexpr std::array<SpliceZone, 2> kSpliceZones{{{2, 1}, {8, 6}}};

// finishStages for a remesh: the previous tets are kept where their nodes
// were reused and the Delaunay tets near the new and moved nodes agree with
// them; only the new tets are extracted, and only the boundary triangles
// near them checked and the tets around them improved. When the new tets
// reach the edge of the zone, finishStages on the whole mesh.
bool finishSplicedStages(const MeshDomain& domain, const OptimisedNodes& optimised, const ReusedConnectivity& reused,
                         const MeshOptions& options, RemeshResult& result, StageTimer& timer);

}  // namespace featc::mesh
