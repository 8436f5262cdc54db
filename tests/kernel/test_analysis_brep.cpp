// The analysis view's BRep: mid-surface faces, mid-line edges and solids,
// cut by later holes and fused so that their junctions are shared.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

// OCCT only reads exported files back, to check the topology our API does
// not expose (wires, which vertices are shared) and what the files keep.
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include "kernel/analysis_brep.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace featc;
using namespace featc::kernel;
using Dimension = AnalysisPiece::Dimension;

namespace {

constexpr double kPi = std::numbers::pi;

std::shared_ptr<const SourceFile> testSource() {
  static auto source = std::make_shared<const SourceFile>(
      SourceFile{"analysis.feat", "plate head(width = 1, length = 1, thickness = 1);\n"});
  return source;
}

// A feature as the model would build it; its name range is line 1 from
// column 7, as in testSource(). The analysis pieces carry the geometry, so
// the arguments are left out.
Feature feature(std::string name, FeatureKind kind) {
  Feature f;
  f.kind = kind;
  auto length = static_cast<std::uint32_t>(name.size());
  f.nameRange = SourceRange{testSource(), {1, 7}, {1, 6 + length}};
  f.name = std::move(name);
  return f;
}

Frame at(double x, double y, double z) { return Frame{kIdentity, {x, y, z}}; }

Box3 box(Vec3 min, Vec3 max) { return Box3{min, max}; }

// Features, their frames and their analysis pieces, in declaration order.
struct Analysis {
  Model model;
  Placement placement;
  std::vector<AnalysisPiece> pieces;

  Analysis& add(std::string name, FeatureKind kind, Frame frame, Dimension dimension, Box3 local) {
    FeatureId id{static_cast<std::uint32_t>(model.features.size())};
    model.features.push_back(feature(std::move(name), kind));
    placement.frames.push_back(frame);
    pieces.push_back(AnalysisPiece{id, dimension, local});
    return *this;
  }
};

Solid built(const Analysis& analysis) {
  SolidResult result = buildAnalysisBrep(analysis.model, analysis.placement, analysis.pieces);
  std::string messages;
  for (const auto& d : result.diagnostics.all()) messages += d.message + "\n";
  INFO(messages);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  REQUIRE(result.solid);
  return *result.solid;
}

// Each test's scratch directory.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("featc_test_analysis_brep") {}
};

TopoDS_Shape exportedThroughBrep(const Solid& shape) {
  TempDir dir;
  std::string path = dir.file("analysis.brep");
  REQUIRE_FALSE(exportSolid(shape, path, ExportFormat::Brep, Units::Mm));
  TopoDS_Shape read;
  BRep_Builder builder;
  REQUIRE(BRepTools::Read(read, path.c_str(), builder));
  return read;
}

TopoDS_Shape exportedThroughStep(const Solid& shape) {
  TempDir dir;
  std::string path = dir.file("analysis.step");
  REQUIRE_FALSE(exportSolid(shape, path, ExportFormat::Step, Units::Mm));
  STEPControl_Reader reader;  // initialises the translator's static parameters
  // Without it the reader gives each face of a non-manifold shell its own
  // edges. The parameter is global: the other tests' readers get it back.
  int manifoldDefault = Interface_Static::IVal("read.step.nonmanifold");
  Interface_Static::SetIVal("read.step.nonmanifold", 1);
  bool read = reader.ReadFile(path.c_str()) == IFSelect_RetDone && reader.TransferRoots() > 0;
  Interface_Static::SetIVal("read.step.nonmanifold", manifoldDefault);
  REQUIRE(read);
  return reader.OneShape();
}

int distinct(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return map.Extent();
}

TopTools_IndexedDataMapOfShapeListOfShape facesOfEdges(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  return edgeFaces;
}

// The counts of a shape read back from a file, as countTopology counts a Solid.
ShapeCounts countsOf(const TopoDS_Shape& shape) {
  ShapeCounts counts;
  counts.solids = distinct(shape, TopAbs_SOLID);
  counts.faces = distinct(shape, TopAbs_FACE);
  counts.edges = distinct(shape, TopAbs_EDGE);
  counts.vertices = distinct(shape, TopAbs_VERTEX);
  auto edgeFaces = facesOfEdges(shape);
  for (int e = 1; e <= edgeFaces.Extent(); ++e)
    if (edgeFaces.FindFromIndex(e).Extent() >= 2) ++counts.edgesSharedByFaces;
  return counts;
}

void requireSameCounts(const ShapeCounts& actual, const ShapeCounts& expected) {
  CHECK(actual.solids == expected.solids);
  CHECK(actual.faces == expected.faces);
  CHECK(actual.edges == expected.edges);
  CHECK(actual.vertices == expected.vertices);
  CHECK(actual.edgesSharedByFaces == expected.edgesSharedByFaces);
}

// The bed of LANGUAGE.md section 6 with its analysis boxes: five plates.
Analysis bed() {
  Analysis bed;
  bed.add("head", FeatureKind::Plate, at(0, 0, 0), Dimension::Face,
          box({10, 10, 0}, {890, 10, 450}));
  bed.add("rail_l", FeatureKind::Plate, at(0, 20, 150), Dimension::Face,
          box({10, -10, 10}, {10, 1970, 200}));
  bed.add("rail_r", FeatureKind::Plate, at(880, 20, 150), Dimension::Face,
          box({10, -10, 10}, {10, 1970, 200}));
  bed.add("foot", FeatureKind::Plate, at(0, 1980, 0), Dimension::Face,
          box({10, 10, 0}, {890, 10, 450}));
  bed.add("base", FeatureKind::Plate, at(20, 20, 150), Dimension::Face,
          box({-10, -10, 10}, {870, 1970, 10}));
  return bed;
}

// A 100 x 100 plate at its mid-surface z = 5.
Analysis& addPlate(Analysis& analysis) {
  return analysis.add("plate", FeatureKind::Plate, at(0, 0, 0), Dimension::Face,
                      box({0, 0, 5}, {100, 100, 5}));
}

// A hole of radius 10 through (50, 50), spanning z in [z0, z0 + height].
Analysis& addHole(Analysis& analysis, double z0, double height) {
  return analysis.add("bore", FeatureKind::Hole, at(50, 50, z0), Dimension::Solid,
                      box({-10, -10, 0}, {10, 10, height}));
}

}  // namespace

TEST_CASE("the bed's plates are split at their junctions and share them", "[kernel]") {
  Solid shape = built(bed());
  // World: head and foot at y = 10 and 1990 (x 10..890, z 0..450), rails at
  // x = 10 and 890 (y 10..1990, z 160..350), base at z = 160 (x 10..890,
  // y 10..1990). The base's edges along x lie inside the head and foot,
  // splitting each into a part below and a part above z = 160; the rails and
  // the base end on the others' edges and stay whole: 2 + 2 + 1 + 1 + 1 faces.
  // Shared edges: head/base and foot/base, x 10..890 (2, each bounding three
  // faces: the base and both parts of the board); rail/head and rail/foot,
  // z 160..350, on the boards' side edges (4); rail/base, y 10..1990 (2). No
  // junction line crosses another between its ends, so none is split: 8.
  ShapeCounts expected = countTopology(shape);
  CHECK(expected.solids == 0);
  CHECK(expected.faces == 7);
  CHECK(expected.edgesSharedByFaces == 8);
  double plates = 2 * 880.0 * 450 + 2 * 1980.0 * 190 + 880.0 * 1980;
  CHECK(shape.area() == Approx(plates).epsilon(1e-9));

  SECTION("a BREP export keeps the sharing") {
    requireSameCounts(countsOf(exportedThroughBrep(shape)), expected);
  }
  SECTION("a STEP export keeps the sharing") {
    requireSameCounts(countsOf(exportedThroughStep(shape)), expected);
  }
}

TEST_CASE("a hole declared after a plate and crossing it cuts it out", "[kernel]") {
  Analysis analysis;
  addHole(addPlate(analysis), 0, 10);
  Solid shape = built(analysis);
  CHECK(countTopology(shape).faces == 1);
  CHECK(shape.area() == Approx(100.0 * 100 - kPi * 10 * 10).epsilon(1e-9));
  // The plate is the only face: an outer wire and the hole's rim.
  TopoDS_Shape read = exportedThroughBrep(shape);
  CHECK(distinct(read, TopAbs_WIRE) == 2);
}

TEST_CASE("a hole cuts only a plate declared before it and reaching its mid-surface",
          "[kernel]") {
  Analysis analysis;
  SECTION("declared before the plate") { addPlate(addHole(analysis, 0, 10)); }
  SECTION("above the mid-surface") { addHole(addPlate(analysis), 6, 4); }
  Solid shape = built(analysis);
  CHECK(countTopology(shape).faces == 1);
  CHECK(shape.area() == Approx(100.0 * 100).epsilon(1e-12));
  CHECK(distinct(exportedThroughBrep(shape), TopAbs_WIRE) == 1);
}

TEST_CASE("a beam crossed by a hole declared after it is split in two", "[kernel]") {
  Analysis analysis;
  // A beam whose mid-line runs along x at y = 50, z = 5, through the hole.
  analysis.add("rail", FeatureKind::Beam, at(0, 45, 0), Dimension::Edge,
               box({0, 5, 5}, {100, 5, 5}));
  addHole(analysis, 0, 10);
  ShapeCounts counts = countTopology(built(analysis));
  CHECK(counts.edges == 2);
  CHECK(counts.vertices == 4);
}

TEST_CASE("a disc's analysis face is a circle at its mid-surface", "[kernel]") {
  Analysis analysis;
  analysis.add("lid", FeatureKind::Disc, at(0, 0, 0), Dimension::Face,
               box({-20, -20, 2}, {20, 20, 2}));
  Solid shape = built(analysis);
  CHECK(countTopology(shape).faces == 1);
  CHECK(shape.area() == Approx(kPi * 20 * 20).epsilon(1e-9));
}

TEST_CASE("a beam ending on a plate shares its end vertex with the plate", "[kernel]") {
  Analysis analysis;
  addPlate(analysis);
  // A 10 x 10 beam whose mid-line runs up from the plate's mid-surface at (50, 50).
  analysis.add("post", FeatureKind::Beam, at(45, 45, 5), Dimension::Edge,
               box({5, 5, 0}, {5, 5, 100}));
  TopoDS_Shape read = exportedThroughBrep(built(analysis));
  auto edgeFaces = facesOfEdges(read);
  TopTools_IndexedMapOfShape beamEnds;
  for (int e = 1; e <= edgeFaces.Extent(); ++e)
    if (edgeFaces.FindFromIndex(e).IsEmpty())
      TopExp::MapShapes(edgeFaces.FindKey(e), TopAbs_VERTEX, beamEnds);
  REQUIRE(beamEnds.Extent() == 2);
  TopExp_Explorer faces(read, TopAbs_FACE);
  REQUIRE(faces.More());
  TopTools_IndexedMapOfShape plateVertices;
  TopExp::MapShapes(faces.Current(), TopAbs_VERTEX, plateVertices);
  // The beam's foot becomes a vertex inside the plate, the same vertex.
  int shared = 0;
  for (int v = 1; v <= beamEnds.Extent(); ++v)
    if (plateVertices.Contains(beamEnds(v))) ++shared;
  CHECK(shared == 1);
}

TEST_CASE("a plate standing on a block shares its foot edge with the block", "[kernel]") {
  Analysis analysis;
  analysis.add("pedestal", FeatureKind::Block, at(0, 0, 0), Dimension::Solid,
               box({0, 0, 0}, {100, 100, 50}));
  // A wall at x = 50 standing on the block's top, y 0..100, z 50..150.
  analysis.add("wall", FeatureKind::Plate, at(45, 0, 50), Dimension::Face,
               box({5, 0, 0}, {5, 100, 100}));
  ShapeCounts counts = countTopology(built(analysis));
  // The wall's foot splits the block's top face in two and each of the top's
  // edges along x at x = 50: 6 + 1 block faces and the wall; the block's 12
  // edges become 14, each bounding two of its faces, and the foot edge bounds
  // both halves of the top and the wall: 15 shared.
  CHECK(counts.solids == 1);
  CHECK(counts.faces == 8);
  CHECK(counts.edgesSharedByFaces == 15);
}

TEST_CASE("an analysis piece that cannot be built is a geometry error at its feature",
          "[kernel]") {
  Analysis analysis;
  addPlate(analysis);
  analysis.add("rail", FeatureKind::Plate, at(0, 0, 0), Dimension::Face,
               box({0, 0, 0}, {10, 10, 10}));
  SolidResult result = buildAnalysisBrep(analysis.model, analysis.placement, analysis.pieces);
  REQUIRE(result.diagnostics.hasErrors());
  CHECK_FALSE(result.solid);
  const Diagnostic& error = result.diagnostics.all().front();
  CHECK(error.code == "geometry");
  CHECK(error.range.begin.col == 7);
  CHECK(error.message.find("'rail'") != std::string::npos);
}
