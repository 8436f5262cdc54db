// The feature difference: each feature's cells of both models, mapped into
// its aligned frame, overlaid with the General Fuse; the history says which
// version every piece comes from, and the flags of those sources classify it.
#include "kernel/difference.hpp"

#include <algorithm>
#include <cmath>

namespace featc::kernel {

namespace {

constexpr double kRelativeTolerance = 1e-9;

Rotation transposed(const Rotation& r) {
  Rotation t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = r[j][i];
  return t;
}

Frame inverse(const Frame& frame) {
  Frame result{transposed(frame.rotation), {0, 0, 0}};
  Vec3 back = result.directionToWorld(frame.origin);
  for (int i = 0; i < 3; ++i) result.origin[i] = -back[i];
  return result;
}

// first after second: x -> first(second(x)).
Frame composed(const Frame& first, const Frame& second) {
  return Frame{multiply(first.rotation, second.rotation), first.toWorld(second.origin)};
}

Vec3 referencePoint(const Feature& feature, Alignment alignment) {
  if (alignment == Alignment::Origin) return {0, 0, 0};
  auto e = feature.extent();
  if (feature.shape() == Shape::Cylinder) return {0, 0, e[2] / 2};
  return {e[0] / 2, e[1] / 2, e[2] / 2};
}

bool nearlyEqual(double a, double b, double scale) {
  return std::abs(a - b) <= kRelativeTolerance * std::max({1.0, scale, std::abs(a), std::abs(b)});
}

bool boxesMeet(const Box3& a, const Box3& b, double slack) {
  for (int i = 0; i < 3; ++i)
    if (a.max[i] + slack < b.min[i] || b.max[i] + slack < a.min[i]) return false;
  return true;
}

double modelScale(const Model& model, const Placement& placement) {
  double scale = 1;
  for (std::size_t i = 0; i < model.features.size(); ++i) {
    Box3 box = worldBox(model.features[i], placement.frames[i]);
    for (int a = 0; a < 3; ++a)
      scale = std::max({scale, std::abs(box.min[a]), std::abs(box.max[a])});
  }
  return scale;
}

// What decides a feature's cells: every feature whose box meets its box (itself
// included), in declaration order, with its shape and its frame relative to
// the feature's.
struct Neighbour {
  const Feature* feature;
  Frame relative;
};

std::vector<Neighbour> surroundings(const Model& model, const Placement& placement, FeatureId id,
                                    double slack) {
  Box3 box = worldBox(model.feature(id), placement.frame(id));
  Frame toLocal = inverse(placement.frame(id));
  std::vector<Neighbour> result;
  for (std::size_t g = 0; g < model.features.size(); ++g)
    if (boxesMeet(box, worldBox(model.features[g], placement.frames[g]), slack))
      result.push_back({&model.features[g], composed(toLocal, placement.frames[g])});
  return result;
}

bool sameShape(const Feature& a, const Feature& b, double scale) {
  if (a.kind != b.kind || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!nearlyEqual(a.args[i].value, b.args[i].value, scale)) return false;
  return true;
}

// Cells of one model in a feature's aligned frame, with each entity's
// interpretation in that model; empty for entities that a clipping box made.
struct Version {
  CellComplex complex;
  PerDimension<std::optional<bool>> flags;
};

Version versionOf(const CellularModel& cellular, const Model& model, const Placement& placement,
                  FeatureId id, Alignment alignment) {
  Frame map = inverse(alignedToWorld(model.feature(id), placement.frame(id), alignment));
  Extracted extracted = extractCells(cellular.complex, cellular.cellsOf(id), map);
  Version version{extracted.complex, {}};
  for (Dimension d : kDimensions)
    for (std::size_t source : extracted.source[index(d)])
      version.flags[index(d)].push_back(d == Dimension::Cell
                                            ? cellular.nature[source] == Nature::Additive
                                            : bool(cellular.boundary[index(d)][source]));
  return version;
}

// Every entity of one version, classified as present in that model only (or,
// with both, as persistent-identical).
DifferencePart partOf(const Version& version, bool inOriginal, bool inModified) {
  DifferencePart part{version.complex, {}, inOriginal && inModified};
  for (Dimension d : kDimensions)
    for (const auto& flag : version.flags[index(d)])
      part.classes[index(d)].push_back({inOriginal ? flag : std::nullopt,
                                        inModified ? flag : std::nullopt});
  return part;
}

DifferencePart overlay(const Version& original, const Version& modified) {
  FuseResult fused = generalFuse({original.complex, modified.complex});
  DifferencePart part{fused.complex, {}, false};
  for (Dimension d : kDimensions)
    for (const auto& origins : fused.origins[index(d)]) {
      Classification c;
      for (const auto& origin : origins) {
        const Version& from = origin.argument == 0 ? original : modified;
        (origin.argument == 0 ? c.original : c.modified) = from.flags[index(d)][origin.entity];
      }
      part.classes[index(d)].push_back(c);
    }
  return part;
}

// The cells of `version` inside and outside `box`, split where the box cuts them.
struct Clipped {
  Version inside, outside;
};

Version piecesOf(const Version& version, const FuseResult& fused,
                 const std::vector<std::size_t>& cells) {
  Extracted extracted = extractCells(fused.complex, cells, Frame{});
  Version pieces{extracted.complex, {}};
  for (Dimension d : kDimensions)
    for (std::size_t source : extracted.source[index(d)]) {
      std::optional<bool> flag;
      for (const auto& origin : fused.origins[index(d)][source])
        if (origin.argument == 0) flag = version.flags[index(d)][origin.entity];
      pieces.flags[index(d)].push_back(flag);
    }
  return pieces;
}

Clipped clipped(const Version& version, const Box3& box) {
  Feature block;
  block.kind = FeatureKind::Block;
  for (int a = 0; a < 3; ++a)
    block.args.push_back({std::string(argumentNames(FeatureKind::Block)[a]), nullptr, {},
                          box.max[a] - box.min[a]});
  FuseResult fused = generalFuse({version.complex, featureComplex(block, Frame{kIdentity, box.min})});
  std::vector<std::size_t> inside, outside;
  const auto& origins = fused.origins[index(Dimension::Cell)];
  for (std::size_t c = 0; c < origins.size(); ++c) {
    bool inVersion = false, inBox = false;
    for (const auto& origin : origins[c]) (origin.argument == 0 ? inVersion : inBox) = true;
    if (inVersion) (inBox ? inside : outside).push_back(c);
  }
  return {piecesOf(version, fused, inside), piecesOf(version, fused, outside)};
}

bool sameNeighbour(const Neighbour& a, const Neighbour& b, double scale) {
  if (a.feature->name != b.feature->name || !sameShape(*a.feature, *b.feature, scale)) return false;
  if (a.relative.rotation != b.relative.rotation) return false;
  for (int k = 0; k < 3; ++k)
    if (!nearlyEqual(a.relative.origin[k], b.relative.origin[k], scale)) return false;
  return true;
}

bool sameSurroundings(const std::vector<Neighbour>& a, const std::vector<Neighbour>& b,
                      double scale) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [&](auto& x, auto& y) {
           return sameNeighbour(x, y, scale);
         });
}

void include(std::optional<Box3>& box, const Box3& more) {
  if (!box) {
    box = more;
    return;
  }
  for (int a = 0; a < 3; ++a) {
    box->min[a] = std::min(box->min[a], more.min[a]);
    box->max[a] = std::max(box->max[a], more.max[a]);
  }
}

// The neighbours of `from` that `to` does not have alike.
std::vector<const Neighbour*> unmatched(const std::vector<Neighbour>& from,
                                        const std::vector<Neighbour>& to, double scale) {
  std::vector<const Neighbour*> result;
  for (const auto& n : from)
    if (std::none_of(to.begin(), to.end(), [&](const Neighbour& m) { return sameNeighbour(n, m, scale); }))
      result.push_back(&n);
  return result;
}

std::vector<std::string> matchedNames(const std::vector<Neighbour>& from,
                                      const std::vector<Neighbour>& to, double scale) {
  std::vector<std::string> names;
  for (const auto& n : from)
    if (std::any_of(to.begin(), to.end(), [&](const Neighbour& m) { return sameNeighbour(n, m, scale); }))
      names.push_back(n.feature->name);
  return names;
}

// A box in the feature's aligned frame around every neighbour that differs
// between the two surroundings, with a margin; empty when the neighbours that
// stayed changed their order (which may change natures anywhere).
std::optional<Box3> changedRegion(const std::vector<Neighbour>& before,
                                  const std::vector<Neighbour>& after, const Vec3& reference,
                                  double scale) {
  if (matchedNames(before, after, scale) != matchedNames(after, before, scale)) return std::nullopt;
  std::optional<Box3> region;
  for (const auto* list : {&before, &after})
    for (const Neighbour* n : unmatched(*list, list == &before ? after : before, scale)) {
      Frame aligned = n->relative;
      for (int a = 0; a < 3; ++a) aligned.origin[a] -= reference[a];
      include(region, worldBox(*n->feature, aligned));
    }
  if (!region) return std::nullopt;
  double diagonal = 0;
  for (int a = 0; a < 3; ++a) diagonal = std::max(diagonal, region->max[a] - region->min[a]);
  double margin = 0.01 * diagonal + kRelativeTolerance * scale;
  for (int a = 0; a < 3; ++a) {
    region->min[a] -= margin;
    region->max[a] += margin;
  }
  return region;
}

double volumeOf(const Box3& box) {
  double v = 1;
  for (int a = 0; a < 3; ++a) v *= std::max(0.0, box.max[a] - box.min[a]);
  return v;
}

// Clipping pays when the region is a small part of the feature's box.
bool worthClipping(const Box3& region, const Box3& feature) {
  constexpr double kLargestShare = 0.25;
  return volumeOf(region) < kLargestShare * volumeOf(feature);
}

// One model; `cellular` is its whole cellular model, or null to build one
// near each feature as it is needed.
struct Side {
  const Model& model;
  const Placement& placement;
  const CellularModel* cellular;
};

// The feature's cells in its aligned frame, exact inside `box` (aligned
// frame): from the whole cellular model, or from one of only the features
// whose boxes meet `box`, which is all that decides the cells there.
Version versionIn(const Side& side, FeatureId id, const Box3& box, Alignment alignment,
                  double slack) {
  if (side.cellular) return versionOf(*side.cellular, side.model, side.placement, id, alignment);
  Box3 world = worldBox(box, alignedToWorld(side.model.feature(id), side.placement.frame(id), alignment));
  std::vector<FeatureId> near;
  for (std::uint32_t g = 0; g < side.model.features.size(); ++g)
    if (g == id.v || boxesMeet(world, worldBox(side.model.features[g], side.placement.frames[g]), slack))
      near.push_back(FeatureId{g});
  CellularResult local = buildCellularModel(side.model, side.placement, near);
  if (!local.model) throw GeometryError(local.diagnostics.all().front().message);
  return versionOf(*local.model, side.model, side.placement, id, alignment);
}

// The feature's own box in its aligned frame.
Box3 alignedBox(const Feature& feature, Alignment alignment) {
  Vec3 reference = referencePoint(feature, alignment);
  return worldBox(feature, Frame{kIdentity, {-reference[0], -reference[1], -reference[2]}});
}

FeatureDifference featureDifference(const std::string& name, const Side& original,
                                    const Side& modified, const DifferenceOptions& options,
                                    double scale) {
  FeatureDifference difference;
  difference.name = name;
  difference.original = original.model.findFeature(name);
  difference.modified = modified.model.findFeature(name);
  double slack = kRelativeTolerance * scale;
  auto version = [&](const Side& side, FeatureId id, const Box3& box) {
    return versionIn(side, id, box, options.alignment, slack);
  };
  auto whole = [&](const Side& side, FeatureId id) {
    return version(side, id, alignedBox(side.model.feature(id), options.alignment));
  };
  if (!difference.original || !difference.modified) {
    bool inOriginal = difference.original.has_value();
    Version only = inOriginal ? whole(original, *difference.original)
                              : whole(modified, *difference.modified);
    difference.parts = {partOf(only, inOriginal, !inOriginal)};
    return difference;
  }
  const Feature& before = original.model.feature(*difference.original);
  const Feature& after = modified.model.feature(*difference.modified);
  auto aroundBefore = surroundings(original.model, original.placement, *difference.original, slack);
  auto aroundAfter = surroundings(modified.model, modified.placement, *difference.modified, slack);
  bool sameFeature = sameShape(before, after, scale);
  difference.unchanged = !options.overlayUnchanged && sameFeature &&
                         sameSurroundings(aroundBefore, aroundAfter, scale);
  if (difference.unchanged) {
    difference.parts = {partOf(whole(modified, *difference.modified), true, true)};
    return difference;
  }
  Box3 featureBox = alignedBox(after, options.alignment);
  std::optional<Box3> region;
  if (options.clipToChanges && sameFeature)
    region = changedRegion(aroundBefore, aroundAfter, referencePoint(after, options.alignment), scale);
  if (region && !worthClipping(*region, featureBox)) region.reset();
  if (!region) {
    difference.parts = {overlay(whole(original, *difference.original),
                                whole(modified, *difference.modified))};
    return difference;
  }
  Clipped inOriginal = clipped(version(original, *difference.original, *region), *region);
  Clipped inModified = clipped(whole(modified, *difference.modified), *region);
  difference.parts = {overlay(inOriginal.inside, inModified.inside),
                      partOf(inModified.outside, true, true)};
  return difference;
}

std::vector<std::string> featureNames(const Model& original, const Model& modified) {
  std::vector<std::string> names;
  for (const auto& f : modified.features) names.push_back(f.name);
  for (const auto& f : original.features)
    if (!modified.findFeature(f.name)) names.push_back(f.name);
  return names;
}

// Where a difference's failure is reported: at the feature in the modified
// model, or in the original for a removed one.
SourceRange rangeOf(const FeatureDifference& d, const Model& original, const Model& modified) {
  if (d.modified) return modified.feature(*d.modified).nameRange;
  if (d.original) return original.feature(*d.original).nameRange;
  return {};
}

}  // namespace

std::string_view changeName(Change change) {
  switch (change) {
    case Change::PersistentIdentical: return "persistent_identical";
    case Change::PersistentDifferent: return "persistent_different";
    case Change::New: return "new";
    case Change::Old: return "old";
  }
  return "?";
}

std::optional<Change> Classification::change() const {
  if (original && modified)
    return *original == *modified ? Change::PersistentIdentical : Change::PersistentDifferent;
  if (modified) return Change::New;
  if (original) return Change::Old;
  return std::nullopt;
}

int Classification::row() const {
  auto c = change();
  if (!c) return -1;
  // Tables 5.1 and 5.2 list each change twice: additive/boundary first,
  // except persistent-different, whose first row is "modified to" the other.
  switch (*c) {
    case Change::PersistentIdentical: return *original ? 0 : 1;
    case Change::PersistentDifferent: return *modified ? 2 : 3;
    case Change::New: return *modified ? 4 : 5;
    case Change::Old: return *original ? 6 : 7;
  }
  return -1;
}

std::string classificationName(Dimension d, const Classification& c) {
  bool cell = d == Dimension::Cell;
  std::string yes = cell ? "additive" : "boundary", no = cell ? "subtractive" : "non-boundary";
  switch (c.row()) {
    case 0: return "persistent-identical: " + yes;
    case 1: return "persistent-identical: " + no;
    case 2: return "persistent-different: modified to " + yes;
    case 3: return "persistent-different: modified to " + no;
    case 4: return "new: " + yes;
    case 5: return "new: " + no;
    case 6: return "old: " + yes;
    case 7: return "old: " + no;
  }
  return "overlay only";
}

namespace {

// Sums `measure` of the entities of `d` whose classification passes `keep`.
template <class Keep>
double summed(const FeatureDifference& f, Dimension d, Keep keep) {
  double sum = 0;
  for (const auto& part : f.parts)
    for (std::size_t i = 0; i < part.classes[index(d)].size(); ++i)
      if (keep(part.classes[index(d)][i])) sum += part.complex.measure(d, i);
  return sum;
}

template <class Keep>
std::size_t counted(const FeatureDifference& f, Dimension d, Keep keep) {
  std::size_t n = 0;
  for (const auto& part : f.parts)
    n += std::count_if(part.classes[index(d)].begin(), part.classes[index(d)].end(), keep);
  return n;
}

}  // namespace

double FeatureDifference::total(Dimension d, Change change) const {
  return summed(*this, d, [&](const Classification& c) { return c.change() == change; });
}

double FeatureDifference::total(Dimension d, const Classification& c) const {
  return summed(*this, d, [&](const Classification& e) { return e == c; });
}

std::size_t FeatureDifference::count(Dimension d, Change change) const {
  return counted(*this, d, [&](const Classification& c) { return c.change() == change; });
}

std::size_t FeatureDifference::count(Dimension d, const Classification& c) const {
  return counted(*this, d, [&](const Classification& e) { return e == c; });
}

const FeatureDifference* DifferenceModel::find(std::string_view name) const {
  for (const auto& f : features)
    if (f.name == name) return &f;
  return nullptr;
}

Frame alignedToWorld(const Feature& feature, const Frame& frame, Alignment alignment) {
  Vec3 reference = referencePoint(feature, alignment);
  return Frame{frame.rotation, frame.toWorld(reference)};
}

DifferenceResult computeDifference(const Model& original, const Placement& originalPlacement,
                                   const Model& modified, const Placement& modifiedPlacement,
                                   const DifferenceOptions& options) {
  DifferenceResult result;
  CellularResult after = buildCellularModel(modified, modifiedPlacement);
  result.diagnostics.append(after.diagnostics);
  if (result.diagnostics.hasErrors()) return result;

  DifferenceModel difference;
  difference.alignment = options.alignment;
  difference.modified = std::move(*after.model);
  Side originalSide{original, originalPlacement, nullptr};
  Side modifiedSide{modified, modifiedPlacement, &difference.modified};
  double scale = std::max(modelScale(original, originalPlacement),
                          modelScale(modified, modifiedPlacement));
  for (const auto& name : featureNames(original, modified)) {
    try {
      difference.features.push_back(
          featureDifference(name, originalSide, modifiedSide, options, scale));
    } catch (const GeometryError& error) {
      FeatureDifference failed;
      failed.original = original.findFeature(name);
      failed.modified = modified.findFeature(name);
      result.diagnostics.error("geometry", rangeOf(failed, original, modified),
                               "the difference of feature '" + name +
                                   "' could not be built: " + error.what());
    }
  }
  if (!result.diagnostics.hasErrors()) result.difference = std::move(difference);
  return result;
}

}  // namespace featc::kernel
