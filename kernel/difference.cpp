// The feature difference: each feature's cells of both models, mapped into
// its aligned frame, overlaid with the General Fuse; the history says which
// version every piece comes from, and the flags of those sources classify it.
#include "kernel/difference.hpp"

#include <algorithm>
#include <cmath>

namespace featc::kernel {

namespace {

constexpr double kRelativeTolerance = 1e-9;

Rotation multiplied(const Rotation& a, const Rotation& b) {
  Rotation r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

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
  return Frame{multiplied(first.rotation, second.rotation), first.toWorld(second.origin)};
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

bool sameSurroundings(const std::vector<Neighbour>& a, const std::vector<Neighbour>& b,
                      double scale) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].feature->name != b[i].feature->name) return false;
    if (!sameShape(*a[i].feature, *b[i].feature, scale)) return false;
    if (a[i].relative.rotation != b[i].relative.rotation) return false;
    for (int k = 0; k < 3; ++k)
      if (!nearlyEqual(a[i].relative.origin[k], b[i].relative.origin[k], scale)) return false;
  }
  return true;
}

// The feature's cells of one model in its aligned frame, with each entity's
// interpretation in that model.
struct Version {
  CellComplex complex;
  PerDimension<bool> flags;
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
// for an unchanged feature, in both alike).
PerDimension<Classification> classesOf(const Version& version, bool inOriginal, bool inModified) {
  PerDimension<Classification> classes;
  for (Dimension d : kDimensions)
    for (bool flag : version.flags[index(d)])
      classes[index(d)].push_back({inOriginal ? std::optional(flag) : std::nullopt,
                                   inModified ? std::optional(flag) : std::nullopt});
  return classes;
}

void overlay(FeatureDifference& difference, const Version& original, const Version& modified) {
  FuseResult fused = generalFuse({original.complex, modified.complex});
  difference.complex = fused.complex;
  for (Dimension d : kDimensions)
    for (const auto& origins : fused.origins[index(d)]) {
      Classification c;
      for (const auto& origin : origins) {
        const Version& from = origin.argument == 0 ? original : modified;
        (origin.argument == 0 ? c.original : c.modified) = from.flags[index(d)][origin.entity];
      }
      difference.classes[index(d)].push_back(c);
    }
}

struct Side {
  const Model& model;
  const Placement& placement;
  const CellularModel& cellular;
};

FeatureDifference featureDifference(const std::string& name, const Side& original,
                                    const Side& modified, const DifferenceOptions& options,
                                    double scale) {
  FeatureDifference difference;
  difference.name = name;
  difference.original = original.model.findFeature(name);
  difference.modified = modified.model.findFeature(name);
  auto version = [&](const Side& side, FeatureId id) {
    return versionOf(side.cellular, side.model, side.placement, id, options.alignment);
  };
  if (!difference.original || !difference.modified) {
    bool inOriginal = difference.original.has_value();
    Version only = inOriginal ? version(original, *difference.original)
                              : version(modified, *difference.modified);
    difference.complex = only.complex;
    difference.classes = classesOf(only, inOriginal, !inOriginal);
    return difference;
  }
  double slack = kRelativeTolerance * scale;
  difference.unchanged =
      !options.overlayUnchanged &&
      sameShape(original.model.feature(*difference.original),
                modified.model.feature(*difference.modified), scale) &&
      sameSurroundings(surroundings(original.model, original.placement, *difference.original, slack),
                       surroundings(modified.model, modified.placement, *difference.modified, slack),
                       scale);
  Version after = version(modified, *difference.modified);
  if (difference.unchanged) {
    difference.complex = after.complex;
    difference.classes = classesOf(after, true, true);
    return difference;
  }
  overlay(difference, version(original, *difference.original), after);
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

double FeatureDifference::total(Dimension d, Change change) const {
  double sum = 0;
  for (std::size_t i = 0; i < classes[index(d)].size(); ++i)
    if (classes[index(d)][i].change() == change) sum += complex.measure(d, i);
  return sum;
}

double FeatureDifference::total(Dimension d, const Classification& c) const {
  double sum = 0;
  for (std::size_t i = 0; i < classes[index(d)].size(); ++i)
    if (classes[index(d)][i] == c) sum += complex.measure(d, i);
  return sum;
}

std::size_t FeatureDifference::count(Dimension d, Change change) const {
  return std::count_if(classes[index(d)].begin(), classes[index(d)].end(),
                       [&](const Classification& c) { return c.change() == change; });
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
  CellularResult before = buildCellularModel(original, originalPlacement);
  CellularResult after = buildCellularModel(modified, modifiedPlacement);
  result.diagnostics.append(before.diagnostics);
  result.diagnostics.append(after.diagnostics);
  if (result.diagnostics.hasErrors()) return result;

  DifferenceModel difference;
  difference.alignment = options.alignment;
  difference.original = std::move(*before.model);
  difference.modified = std::move(*after.model);
  Side originalSide{original, originalPlacement, difference.original};
  Side modifiedSide{modified, modifiedPlacement, difference.modified};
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
