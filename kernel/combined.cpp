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

// The differences that need their geometry in the combined model: the rest
// coincide with their cells of the modified model.
std::vector<std::size_t> changedInModified(const DifferenceModel& difference) {
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < difference.features.size(); ++i)
    if (difference.features[i].modified && !difference.features[i].unchanged) changed.push_back(i);
  return changed;
}

CellComplex placedDifference(const FeatureDifference& d, const Model& modified,
                             const Placement& placement, Alignment alignment) {
  std::vector<std::size_t> cells(d.complex.count(Dimension::Cell));
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = c;
  Frame map = alignedToWorld(modified.feature(*d.modified), placement.frame(*d.modified), alignment);
  return extractCells(d.complex, cells, map).complex;
}

// One cell of the fuse: the modified model's cell it lies in (if any) gives
// its owners and nature; each changed difference it lies in gives that
// feature's view; unchanged owners see it persistent-identical.
CombinedCell combinedCell(const DifferenceModel& difference, const std::vector<std::size_t>& changed,
                          const std::map<FeatureId, std::size_t>& differenceOf,
                          const std::vector<EntityOrigin>& origins, double volume) {
  CombinedCell cell;
  cell.volume = volume;
  std::map<std::size_t, Classification> views;
  for (const auto& origin : origins) {
    if (origin.argument == 0) continue;
    const FeatureDifference& d = difference.features[changed[origin.argument - 1]];
    views[changed[origin.argument - 1]] = d.classes[index(Dimension::Cell)][origin.entity];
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
  std::vector<std::size_t> changed = changedInModified(difference);
  std::vector<CellComplex> arguments{difference.modified.complex};
  for (std::size_t i : changed) {
    try {
      arguments.push_back(placedDifference(difference.features[i], modified, modifiedPlacement,
                                           difference.alignment));
    } catch (const GeometryError& error) {
      result.diagnostics.error("geometry", modified.feature(*difference.features[i].modified).nameRange,
                               "the difference of feature '" + difference.features[i].name +
                                   "' could not be placed: " + error.what());
      return result;
    }
  }
  FuseResult fused;
  try {
    // With nothing changed the modified cellular model is the combined model.
    fused = changed.empty() ? FuseResult{difference.modified.complex, {}} : generalFuse(arguments);
  } catch (const GeometryError& error) {
    SourceRange at = modified.features.empty() ? SourceRange{} : modified.features[0].nameRange;
    result.diagnostics.error("geometry", at,
                             std::string("the combined model could not be built: ") + error.what());
    return result;
  }
  if (changed.empty()) {
    auto& origins = fused.origins[index(Dimension::Cell)];
    for (std::uint32_t c = 0; c < fused.complex.count(Dimension::Cell); ++c)
      origins.push_back({EntityOrigin{0, c}});
  }
  combined.complex = fused.complex;
  const auto& origins = fused.origins[index(Dimension::Cell)];
  for (std::size_t c = 0; c < origins.size(); ++c) {
    combined.cells.push_back(combinedCell(difference, changed, differenceOf, origins[c],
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
