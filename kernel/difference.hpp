// The feature difference (thesis 5.3-5.4) and the combined modified model
// (thesis 6.2). Features correspond by name. Each feature's difference is the
// overlay of its part of both cellular models, aligned in the feature's own
// frame on a reference point (its local origin, or its centre: thesis
// Figure 5.10), with every cell, face, edge and vertex classified as in
// Tables 5.1 and 5.2.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/cellular.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"

namespace featc::kernel {

enum class Change { PersistentIdentical, PersistentDifferent, New, Old };
// "persistent_identical", "persistent_different", "new", "old"
std::string_view changeName(Change change);

// An entity's interpretation in each model: for a cell whether it is
// additive, for a face, edge or vertex whether it lies on the model boundary.
// Absent where the entity is not in that model.
struct Classification {
  std::optional<bool> original, modified;

  // Empty for edges and vertices that only the overlay of the two versions
  // created: they are entities of neither model.
  std::optional<Change> change() const;
  // The row of Table 5.1 (cells) or 5.2 (others), 0..7 in the thesis's order,
  // or -1 when change() is empty.
  int row() const;
  friend bool operator==(const Classification&, const Classification&) = default;
};

// The thesis's words: "persistent-different: modified to boundary".
std::string classificationName(Dimension d, const Classification& c);

enum class Alignment {
  Origin,  // the feature's local origin: a box's corner, a cylinder's bottom centre
  Centre,  // the centre of the feature's local bounding box
};

struct DifferenceOptions {
  Alignment alignment = Alignment::Origin;
  // Overlay every feature. By default a feature whose shape and surroundings
  // (every feature whose box meets its box, their shapes, relative frames and
  // order) are the same in both models is recorded persistent-identical
  // without an overlay, as the thesis suggests (5.4).
  bool overlayUnchanged = false;
  // Overlay a feature whose own shape is the same only inside a box around
  // the features near it that changed; outside it every entity is
  // persistent-identical by construction. Much cheaper for a large feature
  // that many others touch; false overlays the whole feature.
  bool clipToChanges = true;
};

// A piece of a feature difference: a complex in the feature's aligned frame
// (local coordinates minus the reference point) and the classification of
// each of its entities.
struct DifferencePart {
  CellComplex complex;
  PerDimension<Classification> classes;  // per entity of `complex`
  // Every entity is persistent-identical and lies as in the modified model:
  // the combined model needs no geometry of it.
  bool identical = false;
};

struct FeatureDifference {
  std::string name;
  std::optional<FeatureId> original, modified;  // absent: not in that model
  bool unchanged = false;  // recorded persistent-identical without an overlay
  // One part; or, when only some features near this one changed, the overlay
  // inside a box around them and the identical rest outside it. The faces,
  // edges and vertices of that box are entities of neither model and stay
  // unclassified.
  std::vector<DifferencePart> parts;

  // Summed volume, area or length of the entities of `d` with `change`, or
  // with exactly the classification `c`.
  double total(Dimension d, Change change) const;
  double total(Dimension d, const Classification& c) const;
  std::size_t count(Dimension d, Change change) const;
  std::size_t count(Dimension d, const Classification& c) const;
};

struct DifferenceModel {
  Alignment alignment = Alignment::Origin;
  // The modified model's cellular model, which the combined model refines.
  // The original's is built only near the features that changed (see
  // docs/difference.md); buildCellularModel gives it whole.
  CellularModel modified;
  // The modified model's features in declaration order, then those only the
  // original has.
  std::vector<FeatureDifference> features;

  const FeatureDifference* find(std::string_view name) const;
};

struct DifferenceResult {
  std::optional<DifferenceModel> difference;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

DifferenceResult computeDifference(const Model& original, const Placement& originalPlacement,
                                   const Model& modified, const Placement& modifiedPlacement,
                                   const DifferenceOptions& options = {});

// The map from a feature's aligned frame to the world of the model that
// places the feature by `frame`.
Frame alignedToWorld(const Feature& feature, const Frame& frame, Alignment alignment);

// One feature's view of a cell of the combined model.
struct Perspective {
  std::size_t difference = 0;  // index into DifferenceModel::features
  Classification classification;
};

struct CombinedCell {
  double volume = 0;
  bool material = false;  // an additive cell of the modified model
  bool copy = false;      // material, and persistent-identical additive to some feature
  std::vector<FeatureId> owners;  // in the modified model
  std::vector<Perspective> perspectives;
};

// The combined modified model (thesis 6.2): the feature differences placed by
// the modified model's frames. Features only the original has are left out:
// they have no frame there and no material to cover.
struct CombinedModel {
  CellComplex complex;
  std::vector<CombinedCell> cells;  // per cell of `complex`
  std::vector<std::size_t> copycells, newcells;
  double copyVolume = 0, newVolume = 0;
  // Per DifferenceModel::features entry: its persistent-identical additive
  // volume, the order in which thesis 6.4 copies mesh nodes (the remesher
  // counts the same volume in the original's nodes: mesh/detail/feature_map).
  std::vector<double> persistentAdditive;
};

struct CombinedResult {
  std::optional<CombinedModel> combined;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

CombinedResult combineModified(const DifferenceModel& difference, const Model& modified,
                               const Placement& modifiedPlacement);

// Writes the difference as a VTK XML unstructured grid (ASCII) through a
// temporary file renamed into place: every feature's cells (their boundary
// triangles), faces (triangles), edges (segments) and vertices, placed by the
// modified model's frames (the original's for removed features), with cell
// data `classification` (Table 5.1/5.2 row), `change` (Change), `dimension`
// and `feature` (index into DifferenceModel::features). An error message on
// failure.
std::optional<std::string> writeDifferenceVtu(const DifferenceModel& difference,
                                              const Model& original,
                                              const Placement& originalPlacement,
                                              const Model& modified,
                                              const Placement& modifiedPlacement,
                                              const std::string& path);

}  // namespace featc::kernel
