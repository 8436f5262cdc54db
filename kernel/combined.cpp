// The combined modified model (thesis 6.2): the modified cellular model fused
// with the changed features' differences placed by their modified frames, so
// that every cell knows how each feature covering it relates to the original.
#include <algorithm>
#include <map>

#include "kernel/difference.hpp"

namespace featc::kernel {

namespace {

bool isPersistentAdditive(const Classification& c) {
  return c.original.value_or(false) && c.modified.value_or(false);
}

// A part of a feature difference that the combined model needs the geometry
// of: the others coincide with their cells of the modified model.
struct PlacedPart {
  std::size_t difference;
  const DifferencePart* part;
};

std::vector<PlacedPart> partsToPlace(const DifferenceModel& difference) {
  std::vector<PlacedPart> placed;
  for (std::size_t i = 0; i < difference.features.size(); ++i) {
    const FeatureDifference& d = difference.features[i];
    if (!d.modified) continue;
    for (const auto& part : d.parts)
      if (!part.identical) placed.push_back({i, &part});
  }
  return placed;
}

CellComplex placedPart(const DifferencePart& part, const Feature& feature, const Frame& frame,
                       Alignment alignment) {
  std::vector<std::size_t> cells(part.complex.count(Dimension::Cell));
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = c;
  return extractCells(part.complex, cells, alignedToWorld(feature, frame, alignment)).complex;
}

// One cell of the fuse: the modified model's cell it lies in (if any) gives
// its owners and nature; each placed part it lies in gives that feature's
// view; owners without one see it persistent-identical.
CombinedCell combinedCell(const DifferenceModel& difference, const std::vector<PlacedPart>& placed,
                          const std::map<FeatureId, std::size_t>& differenceOf,
                          const std::vector<EntityOrigin>& origins, double volume) {
  CombinedCell cell;
  cell.volume = volume;
  std::map<std::size_t, Classification> views;
  for (const auto& origin : origins) {
    if (origin.argument == 0) continue;
    const PlacedPart& p = placed[origin.argument - 1];
    views[p.difference] = p.part->classes[index(Dimension::Cell)][origin.entity];
  }
  auto inModified = std::find_if(origins.begin(), origins.end(),
                                 [](const EntityOrigin& o) { return o.argument == 0; });
  if (inModified != origins.end()) {
    const CellularModel& cellular = difference.modified;
    cell.owners = cellular.owners[inModified->entity];
    cell.material = cellular.nature[inModified->entity] == Nature::Additive;
    for (FeatureId owner : cell.owners) {
      std::size_t d = differenceOf.at(owner);
      if (!views.count(d)) views[d] = Classification{cell.material, cell.material};
    }
  }
  for (const auto& [d, classification] : views) cell.perspectives.push_back({d, classification});
  cell.copy = cell.material &&
              std::any_of(cell.perspectives.begin(), cell.perspectives.end(),
                          [](const Perspective& p) { return isPersistentAdditive(p.classification); });
  return cell;
}

}  // namespace

CombinedResult combineModified(const DifferenceModel& difference, const Model& modified,
                               const Placement& modifiedPlacement) {
  CombinedResult result;
  CombinedModel combined;
  std::map<FeatureId, std::size_t> differenceOf;
  for (std::size_t i = 0; i < difference.features.size(); ++i) {
    const FeatureDifference& d = difference.features[i];
    combined.persistentAdditive.push_back(d.total(Dimension::Cell, Classification{true, true}));
    if (d.modified) differenceOf[*d.modified] = i;
  }
  std::vector<PlacedPart> placed = partsToPlace(difference);
  std::vector<CellComplex> arguments{difference.modified.complex};
  for (const PlacedPart& p : placed) {
    const Feature& feature = modified.feature(*difference.features[p.difference].modified);
    try {
      arguments.push_back(placedPart(*p.part, feature,
                                     modifiedPlacement.frame(*difference.features[p.difference].modified),
                                     difference.alignment));
    } catch (const GeometryError& error) {
      result.diagnostics.error("geometry", feature.nameRange,
                               "the difference of feature '" + feature.name +
                                   "' could not be placed: " + error.what());
      return result;
    }
  }
  FuseResult fused;
  try {
    // With nothing placed this is the modified cellular model itself.
    fused = generalFuse(arguments);
  } catch (const GeometryError& error) {
    SourceRange at = modified.features.empty() ? SourceRange{} : modified.features[0].nameRange;
    result.diagnostics.error("geometry", at,
                             std::string("the combined model could not be built: ") + error.what());
    return result;
  }
  combined.complex = fused.complex;
  const auto& origins = fused.origins[index(Dimension::Cell)];
  for (std::size_t c = 0; c < origins.size(); ++c) {
    combined.cells.push_back(combinedCell(difference, placed, differenceOf, origins[c],
                                          fused.complex.measure(Dimension::Cell, c)));
    const CombinedCell& cell = combined.cells.back();
    if (!cell.material) continue;
    (cell.copy ? combined.copycells : combined.newcells).push_back(c);
    (cell.copy ? combined.copyVolume : combined.newVolume) += cell.volume;
  }
  result.combined = std::move(combined);
  return result;
}

}  // namespace featc::kernel
