// The mesher of a design solid, stage by stage: boundary triangulation,
// domain, node distribution, VTM optimisation, extraction, boundary check,
// flips, attributes and quality (thesis chapter 4). The public entry point
// of featc_mesh.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"
#include "mesh/extract.hpp"
#include "mesh/improve.hpp"
#include "mesh/quality.hpp"
#include "mesh/types.hpp"
#include "mesh/vtm.hpp"

namespace featc::mesh {

struct MeshOptions {
  VtmOptions vtm;
  std::optional<double> size;  // node spacing h, model units; replaces vtm.nodes when set
  double deflection = 0.02;    // boundary triangulation chord tolerance, fraction of h
  double angularDeflection = 0.25;  // boundary triangulation angle tolerance, radians
  ExtractionOptions extraction;
  // Flips for every tet below 0.7, not only the worst below 0.1: each still
  // must raise the worst q of the tets it replaces; measured on simple,
  // tool1 and the bed at 15,000 nodes it raised q min, the 1st percentile
  // and the mean (0.830 -> 0.850 on simple), 0.7 as much as 1.0 at a
  // quarter of the time.
  FlipOptions flips{0.7};
  MoveOptions moves;
  // Boundary check (thesis 4.4): a boundary triangle of the mesh whose
  // centroid lies farther than boundaryDistance·h from the model boundary, or
  // whose normal deviates more than boundaryAngle degrees from the model's
  // there, means the boundary was not recovered.
  double boundaryDistance = 0.3;
  double boundaryAngle = 60;
  // A design face whose angle at a model corner is below this many degrees
  // (a cusp) is refused before meshing.
  double minFaceAngle = 12;
};

// The mesh with its named per-element attributes.
struct TetMesh {
  std::vector<Vec3> points;
  std::vector<NodeKind> nodeKind;         // per point
  // Per point: fixed in the optimisation (a corner; a reused node when
  // remeshing, which the improvement may still move in a tet below q 0.3).
  std::vector<bool> nodeFixed;
  std::vector<std::uint32_t> nodeEntity;  // per point: design face (Face) or curve index (Edge)
  std::vector<Tet> tets;                  // positively oriented
  std::vector<std::uint32_t> tetFeature;  // per tet: the owning feature (kernel FeatureId value)
  std::vector<Triangle> boundaryTriangles;   // outward
  std::vector<std::uint32_t> triangleFace;   // per boundary triangle: design face id
  std::vector<std::string> featureNames;     // indexed by feature
  std::uint32_t faceCount = 0;               // design faces
  // The node spacing h it was meshed at: a remesh keeps its previous mesh's,
  // so that a chain of edits keeps the density asked for at first.
  double spacing = 0;

  // Hash of the points' bits and the connectivity: same seed, same value.
  std::uint64_t fingerprint() const;
};

struct StageStats {
  std::string name;
  double seconds = 0;
  std::size_t count = 0;  // what the stage produced (see `what`)
  std::string what;
};

struct MeshStats {
  double modelVolume = 0;  // of the design solid
  double spacing = 0;      // node spacing h used
  std::size_t requestedNodes = 0;
  std::size_t faceSamples = 0, edgeSamples = 0, corners = 0;
  std::size_t splits = 0;
  std::vector<StageStats> stages;
  std::vector<IterationStats> iterations;
  ExtractionStats extraction;
  FlipStats flips;
  MoveStats moves;
  double seconds = 0;  // all stages
};

struct MeshResult {
  std::optional<TetMesh> mesh;  // empty on failure
  std::string error;            // what failed, naming the design face where it can
  std::string hint;             // what the user can do about it
  MeshStats stats;
  QualityReport quality;
};

MeshResult meshSolid(const kernel::Solid& solid, const kernel::Model& model,
                     const kernel::Placement& placement, const MeshOptions& options,
                     const ProgressFn& progress = {});

}  // namespace featc::mesh
