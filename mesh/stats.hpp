// What the mesher reports of a mesh it made: per stage its time and what it
// produced, per VTM iteration its nodes and quality, the extraction's and
// improvement's counts, and for a remesh what it reused of the previous mesh.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace featc::mesh {

// The stages of a mesh from scratch (boundary .. attributes) and the ones a
// remesh adds or replaces.
enum class Stage {
  Boundary,    // the boundary triangulated at the node spacing
  Domain,      // the control mesh and the boundary samples
  Distribute,  // the initial nodes
  Optimise,    // the VTM loop
  Extract,     // the tets of the Delaunay triangulation inside the model
  Check,       // the boundary check (thesis 4.4)
  Improve,     // flips and node moves (thesis 4.5)
  Attributes,  // each tet's feature, each boundary triangle's design face
  Unchanged,   // a remesh of an unchanged model: the previous mesh itself
  Copy,        // a remesh's copied and new nodes (thesis 6.4)
  Free,        // the nodes its local optimisation moves (thesis 6.6)
  Reuse,       // the previous tets whose nodes were reused
  Splice,      // the previous connectivity kept around the change (thesis 6.8)
};

// The stage's name in reports and in `featc mesh --json`: "boundary", "domain", ...
std::string_view toString(Stage stage);

struct StageStats {
  Stage stage = Stage::Boundary;
  double seconds = 0;
  std::size_t count = 0;  // what the stage produced (see `what`)
  std::string what;
};

struct IterationStats {
  int iteration = 0;
  std::size_t nodes = 0, boundaryNodes = 0, splits = 0;
  double qMin = 0, qMean = 0;  // over the Delaunay tets that have an interior node
  double seconds = 0;
};
// Called after every iteration of VTM's loop.
using ProgressFn = std::function<void(const IterationStats&)>;

struct ExtractionStats {
  std::size_t allBoundary = 0;      // tets with four boundary nodes
  std::size_t centroidOutside = 0;  // removed by rule 3
  std::size_t candidates = 0;       // rule 4: kept for the clean-up peeling
  std::size_t peeled = 0;           // removed by rule 5
  std::size_t faultPeeled = 0;      // removed after the boundary check
};

struct FlipStats {
  std::size_t flips23 = 0, flips32 = 0;
  std::size_t before = 0, after = 0;  // tets below target
};

struct MoveStats {
  std::size_t moved = 0;     // accepted trial moves of the nodes of bad tets
  std::size_t smoothed = 0;  // accepted eq. 4.1 moves
};

// Where the sizing field is finer than the spacing h: the finest spacing a
// design face needs and the geometry that needs it (a wall or gap thinner
// than h, a hole or a rod whose closed edge needs more nodes per turn, or a
// local size asked for).
struct Refinement {
  enum class Reason { Thin, Hole, Rod, Asked };  // Asked: a local size of the script
  std::uint32_t face = 0;
  double size = 0;  // model units
  Reason reason = Reason::Thin;
};

struct MeshStats {
  double modelVolume = 0;  // of the solid, model units³
  double spacing = 0;      // node spacing h used (the largest), model units
  std::size_t requestedNodes = 0;  // the nodes aimed at: the sizing field's count
  std::size_t uniformNodes = 0;    // what a uniform spacing h would take
  std::vector<Refinement> refinements;  // finest first; empty for a uniform field
  std::size_t faceSamples = 0, edgeSamples = 0, corners = 0;
  std::size_t splits = 0;
  std::vector<StageStats> stages;
  std::vector<IterationStats> iterations;
  ExtractionStats extraction;
  FlipStats flips;
  MoveStats moves;
  double seconds = 0;  // all stages
};

struct RemeshStats {
  std::size_t reused = 0;   // copied nodes kept fixed throughout
  std::size_t moved = 0;    // copied nodes freed, so moved by the optimisation
  std::size_t created = 0;  // new nodes (the newcells, splits; all of them from scratch)
  // The model was meshed from scratch and every node is new: the node
  // density asked for differs from the previous mesh's (or the boundary's
  // does), the previous mesh has nothing to copy
  // from, the change reaches nearly every node, the copied nodes could not
  // be meshed, or their mesh's worst element is too poor
  // (docs/session.md). `whyFromScratch` says which.
  bool fromScratch = false;
  std::string whyFromScratch;
  // Nothing changed: the previous mesh itself, every node reused.
  bool unchanged = false;
  // Copies dropped, and their place filled again, where a change of the
  // local sizes changed the density (thesis 6.8).
  std::size_t resized = 0;
  std::size_t activeSamples = 0, borderSamples = 0;  // boundary samples that pulled
  // Thesis 6.8: previous tets kept with their connectivity, and whether the
  // new tets stayed in the zone around the changes (else the whole mesh was
  // extracted and improved again).
  std::size_t keptTets = 0;
  bool spliced = false;
  double seconds = 0;  // the whole remesh, as MeshStats::seconds
};

struct MixedMeshStats {
  double spacing = 0;  // element size h used
  std::size_t faces = 0, freeEdges = 0, junctionEdges = 0;  // of the geometry; junction: used by 2+ faces
  // Triangle quality 4·√3·A / (l1² + l2² + l3²): 1 for the equilateral triangle.
  double triangleQMin = 0, triangleQMean = 0;
  double area = 0, modelArea = 0;      // of the triangles, of the faces (cut-outs subtracted)
  double length = 0, modelLength = 0;  // of the segments, of the beams' edges
  double seconds = 0;
};

}  // namespace featc::mesh
