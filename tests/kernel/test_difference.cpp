// The feature difference (thesis 5.3-5.4) on the thesis's examples, rebuilt
// as .feat pairs in tests/diff_cases, and the combined modified model (6.2).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "tests/kernel/diff_cases.hpp"
#include "kernel/difference.hpp"

using namespace featc;
using namespace featc::kernel;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRelative = 1e-6;

// The interpretations of Tables 5.1 and 5.2 (true: additive / boundary).
const Classification kIdenticalYes{true, true};
const Classification kIdenticalNo{false, false};
const Classification kToYes{false, true};
const Classification kToNo{true, false};
const Classification kNewYes{std::nullopt, true};
const Classification kNewNo{std::nullopt, false};
const Classification kOldYes{true, std::nullopt};
const Classification kOldNo{false, std::nullopt};

struct Pair {
  test::Built original, modified;
  DifferenceModel difference;
};

Pair differenceOf(const std::string& original, const std::string& modified,
                  DifferenceOptions options = {}) {
  Pair pair{test::caseModel(original), test::caseModel(modified), {}};
  auto result = computeDifference(pair.original.model, pair.original.placement,
                                  pair.modified.model, pair.modified.placement, options);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  pair.difference = std::move(*result.difference);
  return pair;
}

Pair caseDifference(const std::string& name, DifferenceOptions options = {}) {
  return differenceOf(name + "_original.feat", name + "_modified.feat", options);
}

const FeatureDifference& feature(const Pair& pair, const std::string& name) {
  const FeatureDifference* found = pair.difference.find(name);
  REQUIRE(found != nullptr);
  return *found;
}

// No entity is persistent-different, new or old (a clipping box's own faces
// may stay unclassified).
bool allPersistentIdentical(const FeatureDifference& d) {
  for (Dimension dim : kDimensions)
    if (d.count(dim, Change::PersistentDifferent) + d.count(dim, Change::New) +
            d.count(dim, Change::Old) != 0)
      return false;
  return d.count(Dimension::Cell, Change::PersistentIdentical) > 0;
}

// Every entity of every part is classified persistent-identical.
bool everyEntityPersistentIdentical(const FeatureDifference& d) {
  for (const auto& part : d.parts)
    for (Dimension dim : kDimensions)
      for (const auto& c : part.classes[index(dim)])
        if (c.change() != Change::PersistentIdentical) return false;
  return true;
}

double volume(const FeatureDifference& d, const Classification& c) {
  return d.total(Dimension::Cell, c);
}
double area(const FeatureDifference& d, const Classification& c) {
  return d.total(Dimension::Face, c);
}

std::size_t countOf(const FeatureDifference& d, Dimension dim, const Classification& c) {
  return d.count(dim, c);
}

CombinedModel combinedOf(const Pair& pair) {
  auto result = combineModified(pair.difference, pair.modified.model, pair.modified.placement);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  return *result.combined;
}

}  // namespace

TEST_CASE("Figure 5.7: a relocated feature is persistent-identical to itself", "[kernel]") {
  Pair pair = caseDifference("fig5_7");
  const auto& f2 = feature(pair, "F2");
  CHECK(allPersistentIdentical(f2));
  CHECK(volume(f2, kIdenticalYes) == Approx(4000).epsilon(kRelative));

  // F1 keeps its volume; where F2 stood its top became boundary, where F2
  // stands now it became non-boundary, and the footprints' rims are old and new.
  const auto& f1 = feature(pair, "F1");
  CHECK(volume(f1, kIdenticalYes) == Approx(120000).epsilon(kRelative));
  CHECK(f1.total(Dimension::Cell, Change::PersistentDifferent) == 0);
  CHECK(area(f1, kToYes) == Approx(400).epsilon(kRelative));
  CHECK(area(f1, kToNo) == Approx(400).epsilon(kRelative));
  CHECK(area(f1, kIdenticalYes) == Approx(18400 - 800).epsilon(kRelative));
  CHECK(f1.total(Dimension::Edge, kOldYes) == Approx(80).epsilon(kRelative));
  CHECK(f1.total(Dimension::Edge, kNewYes) == Approx(80).epsilon(kRelative));
  CHECK(countOf(f1, Dimension::Vertex, kOldYes) == 4);
  CHECK(countOf(f1, Dimension::Vertex, kNewYes) == 4);
}

TEST_CASE("Figure 5.8: an added feature is new, its footprint non-boundary", "[kernel]") {
  Pair pair = caseDifference("fig5_8");
  const auto& f3 = feature(pair, "F3");
  CHECK_FALSE(f3.original);
  CHECK(volume(f3, kNewYes) == Approx(4000).epsilon(kRelative));
  CHECK(f3.total(Dimension::Cell, Change::New) == Approx(4000).epsilon(kRelative));
  CHECK(allPersistentIdentical(feature(pair, "F2")));
  const auto& f1 = feature(pair, "F1");
  CHECK(volume(f1, kIdenticalYes) == Approx(120000).epsilon(kRelative));
  CHECK(area(f1, kToNo) == Approx(400).epsilon(kRelative));
  CHECK(area(f1, kToYes) == 0);
}

TEST_CASE("Figure 5.8 reversed: a removed feature is old, the difference symmetric", "[kernel]") {
  Pair forward = caseDifference("fig5_8");
  Pair reverse = differenceOf("fig5_8_modified.feat", "fig5_8_original.feat");
  const auto& f3 = feature(reverse, "F3");
  CHECK_FALSE(f3.modified);
  CHECK(volume(f3, kOldYes) == Approx(4000).epsilon(kRelative));
  CHECK(area(feature(reverse, "F1"), kToYes) == Approx(400).epsilon(kRelative));
  // Every measure of every classification mirrors: new <-> old, to boundary <-> to non-boundary.
  const std::vector<std::optional<bool>> states{std::nullopt, false, true};
  for (const auto& f : forward.difference.features)
    for (Dimension d : kDimensions)
      for (auto a : states)
        for (auto b : states) {
          CAPTURE(f.name, index(d), a.value_or(2), b.value_or(2));
          CHECK(f.total(d, Classification{a, b}) ==
                Approx(feature(reverse, f.name).total(d, Classification{b, a})).epsilon(kRelative));
        }
}

TEST_CASE("Figure 5.9: a reshaped feature overlays its two versions", "[kernel]") {
  Pair pair = caseDifference("fig5_9");
  const auto& f2 = feature(pair, "F2");  // 20 x 20 x 10 became 30 x 10 x 10
  CHECK(volume(f2, kIdenticalYes) == Approx(2000).epsilon(kRelative));
  CHECK(volume(f2, kOldYes) == Approx(2000).epsilon(kRelative));
  CHECK(volume(f2, kNewYes) == Approx(1000).epsilon(kRelative));
  // Aligned on the local origin, the corner edge's two vertices coincide.
  CHECK(countOf(f2, Dimension::Vertex, kIdenticalYes) == 2);
  const auto& f1 = feature(pair, "F1");
  CHECK(area(f1, kIdenticalNo) == Approx(200).epsilon(kRelative));
  CHECK(area(f1, kToYes) == Approx(200).epsilon(kRelative));
  CHECK(area(f1, kToNo) == Approx(100).epsilon(kRelative));
}

TEST_CASE("Figure 5.10: aligning on the feature centre overlays it differently", "[kernel]") {
  auto persistentBox = [](const FeatureDifference& d) {
    for (const auto& part : d.parts)
      for (std::size_t c = 0; c < part.complex.count(Dimension::Cell); ++c)
        if (part.classes[index(Dimension::Cell)][c] == kIdenticalYes) return part.complex.cellBox(c);
    FAIL("no persistent-identical cell");
    return Box3{};
  };
  Pair origin = caseDifference("fig5_9");
  Pair centre = caseDifference("fig5_9", {.alignment = Alignment::Centre});
  const auto& f2 = feature(centre, "F2");
  CHECK(volume(f2, kIdenticalYes) == Approx(2000).epsilon(kRelative));
  CHECK(volume(f2, kOldYes) == Approx(2000).epsilon(kRelative));
  CHECK(volume(f2, kNewYes) == Approx(1000).epsilon(kRelative));
  CHECK(countOf(f2, Dimension::Vertex, kIdenticalYes) == 0);
  Box3 atOrigin = persistentBox(feature(origin, "F2"));
  Box3 atCentre = persistentBox(f2);
  CHECK(atOrigin.min[0] == Approx(0).margin(1e-6));
  CHECK(atOrigin.max[1] == Approx(10).margin(1e-6));
  CHECK(atCentre.min[0] == Approx(-10).margin(1e-6));
  CHECK(atCentre.min[1] == Approx(-5).margin(1e-6));
}

TEST_CASE("Figure 5.11: relocation and reshaping with a subtractive feature", "[kernel]") {
  Pair pair = caseDifference("fig5_11");
  const auto& f2 = feature(pair, "F2");
  CHECK(volume(f2, kIdenticalYes) == Approx(4000 - 375 * kPi).epsilon(kRelative));
  CHECK(volume(f2, kToYes) == Approx(125 * kPi).epsilon(kRelative));  // the hole left
  CHECK(volume(f2, kToNo) == Approx(250 * kPi).epsilon(kRelative));   // the hole came
  CHECK(volume(f2, kNewYes) == Approx(2000).epsilon(kRelative));
  CHECK(f2.total(Dimension::Cell, Change::Old) == 0);
  CHECK(volume(f2, kIdenticalNo) == 0);

  const auto& f3 = feature(pair, "F3");
  CHECK(volume(f3, kIdenticalNo) == Approx(750 * kPi).epsilon(kRelative));
  CHECK(area(f3, kIdenticalYes) == Approx(250 * kPi).epsilon(kRelative));
  CHECK(area(f3, kToYes) == Approx(50 * kPi).epsilon(kRelative));  // now all in F2
  CHECK(area(f3, kIdenticalNo) == Approx(75 * kPi).epsilon(kRelative));
  CHECK(area(f3, kOldNo) == Approx(100).epsilon(kRelative));  // F2's old wall across it

  const auto& f1 = feature(pair, "F1");
  CHECK(volume(f1, kIdenticalYes) == Approx(120000 - 500 * kPi).epsilon(kRelative));
  CHECK(volume(f1, kIdenticalNo) == Approx(500 * kPi).epsilon(kRelative));
  CHECK(area(f1, kIdenticalYes) == Approx(17600 + 175 * kPi).epsilon(kRelative));
  CHECK(area(f1, kIdenticalNo) == Approx(200 + 37.5 * kPi).epsilon(kRelative));
  CHECK(area(f1, kToYes) == Approx(200).epsilon(kRelative));
  CHECK(area(f1, kToNo) == Approx(400 - 12.5 * kPi).epsilon(kRelative));
}

TEST_CASE("Figure 5.11: copycells and newcells of the combined modified model", "[kernel]") {
  Pair pair = caseDifference("fig5_11");
  CombinedModel combined = combinedOf(pair);
  CHECK(combined.copyVolume == Approx(124000 - 875 * kPi).epsilon(kRelative));
  CHECK(combined.newVolume == Approx(2000 + 125 * kPi).epsilon(kRelative));
  REQUIRE(combined.persistentAdditive.size() == 3);
  CHECK(combined.persistentAdditive[0] == Approx(120000 - 500 * kPi).epsilon(kRelative));
  CHECK(combined.persistentAdditive[1] == Approx(4000 - 375 * kPi).epsilon(kRelative));
  CHECK(combined.persistentAdditive[2] == 0);
  for (std::size_t c : combined.newcells) {
    const CombinedCell& cell = combined.cells[c];
    CHECK(cell.owners == std::vector<FeatureId>{FeatureId{1}});
    REQUIRE(cell.perspectives.size() == 1);
    CHECK(cell.perspectives[0].classification.change() != Change::PersistentIdentical);
  }
}

TEST_CASE("Figure 5.12: block, through hole and a moved rib", "[kernel]") {
  Pair pair = caseDifference("fig5_12");
  const auto& base = feature(pair, "base");
  CHECK(volume(base, kIdenticalYes) == Approx(120000 - 1280 * kPi).epsilon(kRelative));
  CHECK(volume(base, kIdenticalNo) == Approx(1280 * kPi).epsilon(kRelative));
  CHECK(base.total(Dimension::Cell, Change::PersistentDifferent) == 0);
  CHECK(area(base, kToYes) == Approx(240).epsilon(kRelative));
  CHECK(area(base, kToNo) == Approx(240).epsilon(kRelative));
  const auto& rib = feature(pair, "rib");
  CHECK_FALSE(rib.unchanged);
  CHECK(allPersistentIdentical(rib));
  CHECK(volume(rib, kIdenticalYes) == Approx(6000).epsilon(kRelative));
  const auto& bore = feature(pair, "bore");
  CHECK(bore.unchanged);  // nothing near it moved
  CHECK(allPersistentIdentical(bore));
  CHECK(volume(bore, kIdenticalNo) == Approx(1280 * kPi).epsilon(kRelative));

  CombinedModel combined = combinedOf(pair);
  CHECK(combined.newcells.empty());
  CHECK(combined.copyVolume == Approx(126000 - 1280 * kPi).epsilon(kRelative));
}

TEST_CASE("identical models are persistent-identical everywhere", "[kernel]") {
  for (const char* file : {"fig5_11_original.feat", "fig5_12_modified.feat",
                           "translated_original.feat"}) {
    CAPTURE(file);
    Pair overlaid = differenceOf(file, file, {.overlayUnchanged = true});
    Pair skipped = differenceOf(file, file);
    for (const auto& f : overlaid.difference.features) {
      CAPTURE(f.name);
      CHECK_FALSE(f.unchanged);
      CHECK(everyEntityPersistentIdentical(f));
      const auto& quick = feature(skipped, f.name);
      CHECK(quick.unchanged);
      for (Dimension d : kDimensions)
        CHECK(quick.total(d, Change::PersistentIdentical) ==
              Approx(f.total(d, Change::PersistentIdentical)).epsilon(kRelative));
    }
    CombinedModel combined = combinedOf(overlaid);
    CHECK(combined.newVolume == 0);
  }
}

TEST_CASE("one feature translated takes exactly its old and new places away", "[kernel]") {
  Pair pair = caseDifference("translated");
  // The hole (radius 4) cuts 20 of the base and 25 of the rib at each place.
  const double inBase = 16 * kPi * 20, inRib = 16 * kPi * 25;
  const auto& base = feature(pair, "base");
  CHECK(volume(base, kIdenticalYes) == Approx(120000 - 2 * inBase).epsilon(kRelative));
  CHECK(volume(base, kToYes) == Approx(inBase).epsilon(kRelative));
  CHECK(volume(base, kToNo) == Approx(inBase).epsilon(kRelative));
  const auto& rib = feature(pair, "rib");
  CHECK(volume(rib, kIdenticalYes) == Approx(25000 - 2 * inRib).epsilon(kRelative));
  CHECK(volume(rib, kToYes) == Approx(inRib).epsilon(kRelative));
  CHECK(volume(rib, kToNo) == Approx(inRib).epsilon(kRelative));
  const auto& boss = feature(pair, "boss");
  CHECK(boss.unchanged);
  CHECK(volume(boss, kIdenticalYes) == Approx(1000 * kPi).epsilon(kRelative));
  CHECK(volume(feature(pair, "bore"), kIdenticalNo) == Approx(16 * kPi * 45).epsilon(kRelative));

  // Where the hole was is material again but persistent to no one: newcells.
  CombinedModel combined = combinedOf(pair);
  CHECK(combined.newVolume == Approx(inBase + inRib).epsilon(kRelative));
  CHECK(combined.copyVolume ==
        Approx(120000 - inBase + 25000 - inRib + 1000 * kPi - inBase - inRib).epsilon(kRelative));
}

TEST_CASE("classification names follow Tables 5.1 and 5.2", "[kernel]") {
  CHECK(classificationName(Dimension::Cell, kToNo) == "persistent-different: modified to subtractive");
  CHECK(classificationName(Dimension::Face, kToYes) == "persistent-different: modified to boundary");
  CHECK(classificationName(Dimension::Edge, kOldNo) == "old: non-boundary");
  CHECK(kNewNo.row() == 5);
  CHECK(Classification{}.row() == -1);
  CHECK(changeName(Change::PersistentIdentical) == "persistent_identical");
}

TEST_CASE("the difference VTU file holds every classified entity", "[kernel]") {
  Pair pair = caseDifference("fig5_7");
  auto path = std::filesystem::temp_directory_path() /
              ("featc-diff-" + std::to_string(::getpid()) + ".vtu");
  auto written = writeDifferenceVtu(pair.difference, pair.original.model, pair.original.placement,
                                    pair.modified.model, pair.modified.placement, path.string());
  REQUIRE_FALSE(written);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  CHECK(text.find("<VTKFile type=\"UnstructuredGrid\"") != std::string::npos);
  CHECK(text.find("Name=\"classification\"") != std::string::npos);
  CHECK(text.find("Name=\"feature\"") != std::string::npos);
  auto missing = writeDifferenceVtu(pair.difference, pair.original.model, pair.original.placement,
                                    pair.modified.model, pair.modified.placement,
                                    "/nonexistent-dir/x.vtu");
  REQUIRE(missing);
  CHECK(missing->find("cannot write '/nonexistent-dir/x.vtu'") == 0);
}

TEST_CASE("overlaying only around what changed gives the full overlay's measures", "[kernel]") {
  for (const char* name : {"fig5_7", "fig5_11", "translated"}) {
    CAPTURE(name);
    Pair clipped = caseDifference(name);
    Pair full = caseDifference(name, {.clipToChanges = false});
    const std::vector<std::optional<bool>> states{std::nullopt, false, true};
    for (const auto& f : full.difference.features) {
      CAPTURE(f.name);
      CHECK(f.parts.size() == 1);
      for (Dimension d : {Dimension::Face, Dimension::Cell})
        for (auto a : states)
          for (auto b : states) {
            Classification c{a, b};
            if (c.change())
              CHECK(feature(clipped, f.name).total(d, c) == Approx(f.total(d, c)).epsilon(kRelative).margin(1e-9));
          }
    }
    CombinedModel a = combinedOf(clipped), b = combinedOf(full);
    CHECK(a.copyVolume == Approx(b.copyVolume).epsilon(kRelative));
    CHECK(a.newVolume == Approx(b.newVolume).epsilon(kRelative).margin(1e-9));
  }
  // F2 moved over a small part of F1: F1 is overlaid only around F2's two places.
  CHECK(feature(caseDifference("fig5_7"), "F1").parts.size() == 2);
}
