// The cellular model of a whole model (thesis 5.2): owners from the General
// Fuse history, natures from the last-declared owner, boundary from the
// natures on either side.
#include "kernel/cellular.hpp"

#include <algorithm>

namespace featc::kernel {

namespace {

std::vector<std::vector<FeatureId>> cellOwners(const FuseResult& fused,
                                               const std::vector<FeatureId>& features) {
  std::vector<std::vector<FeatureId>> owners;
  for (const auto& origins : fused.origins[index(Dimension::Cell)]) {
    std::vector<FeatureId> cell;
    for (const auto& origin : origins) cell.push_back(features[origin.argument]);
    std::sort(cell.begin(), cell.end());
    cell.erase(std::unique(cell.begin(), cell.end()), cell.end());
    owners.push_back(std::move(cell));
  }
  return owners;
}

// Outside every cell is void, like a subtractive cell.
bool isBoundaryFace(const CellularModel& cellular, std::size_t face) {
  const auto& cells = cellular.complex.cellsOfFace(face);
  auto material = [&](std::size_t k) {
    return k < cells.size() && cellular.nature[cells[k]] == Nature::Additive;
  };
  if (cells.size() < 2) return material(0);
  return material(0) != material(1);
}

void fillBoundary(CellularModel& cellular) {
  const CellComplex& complex = cellular.complex;
  auto& faces = cellular.boundary[index(Dimension::Face)];
  for (std::size_t f = 0; f < complex.count(Dimension::Face); ++f)
    faces.push_back(isBoundaryFace(cellular, f));
  for (Dimension d : {Dimension::Vertex, Dimension::Edge}) {
    auto& flags = cellular.boundary[index(d)];
    for (std::size_t i = 0; i < complex.count(d); ++i) {
      const auto& around = complex.facesAround(d, i);
      flags.push_back(std::any_of(around.begin(), around.end(),
                                  [&](std::size_t f) { return faces[f]; }));
    }
  }
}

}  // namespace

std::vector<std::size_t> CellularModel::cellsOf(FeatureId feature) const {
  std::vector<std::size_t> cells;
  for (std::size_t c = 0; c < owners.size(); ++c)
    if (std::binary_search(owners[c].begin(), owners[c].end(), feature)) cells.push_back(c);
  return cells;
}

CellularResult buildCellularModel(const Model& model, const Placement& placement) {
  std::vector<FeatureId> all;
  for (std::uint32_t i = 0; i < model.features.size(); ++i) all.push_back(FeatureId{i});
  return buildCellularModel(model, placement, all);
}

CellularResult buildCellularModel(const Model& model, const Placement& placement,
                                  const std::vector<FeatureId>& features) {
  CellularResult result;
  std::vector<CellComplex> extents;
  for (FeatureId id : features) {
    const Feature& feature = model.feature(id);
    try {
      extents.push_back(featureComplex(feature, placement.frame(id)));
    } catch (const GeometryError& error) {
      result.diagnostics.error("geometry", feature.nameRange,
                               "feature '" + feature.name + "' could not be built: " + error.what());
    }
  }
  if (result.diagnostics.hasErrors()) return result;
  try {
    FuseResult fused = generalFuse(extents);
    CellularModel cellular;
    cellular.complex = fused.complex;
    cellular.owners = cellOwners(fused, features);
    for (const auto& owners : cellular.owners)
      cellular.nature.push_back(owners.empty() ? Nature::Subtractive
                                               : model.feature(owners.back()).nature());
    fillBoundary(cellular);
    result.model = std::move(cellular);
  } catch (const GeometryError& error) {
    SourceRange at = features.empty() ? SourceRange{} : model.feature(features[0]).nameRange;
    result.diagnostics.error("geometry", at,
                             std::string("the cellular model could not be built: ") + error.what());
  }
  return result;
}

}  // namespace featc::kernel
