// Design-view geometry: feature primitives in their frames, the booleans of
// last declared wins and the writers.
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

// OCCT only reads exported files back; the solids are checked through our API.
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>

#include "kernel/solid.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace featc;
using namespace featc::kernel;

namespace {

constexpr double kPi = std::numbers::pi;

std::shared_ptr<const SourceFile> testSource() {
  static auto source = std::make_shared<const SourceFile>(
      SourceFile{"solid.feat", "block pin(width = 0, length = 1, height = 1);\n"});
  return source;
}

// A feature as the model would build it, with evaluated arguments; its name
// range is line 1, from column 7, as in testSource().
Feature feature(std::string name, FeatureKind kind,
                std::vector<std::pair<std::string, double>> args) {
  Feature f;
  f.kind = kind;
  auto length = static_cast<std::uint32_t>(name.size());
  f.nameRange = SourceRange{testSource(), {1, 7}, {1, 6 + length}};
  f.name = std::move(name);
  for (auto& [argName, value] : args) f.args.push_back(FeatureArg{argName, nullptr, {}, value});
  return f;
}

Feature box(std::string name, FeatureKind kind, double width, double length, double height) {
  return feature(std::move(name), kind, {{"width", width}, {"length", length}, {"height", height}});
}
Feature block(std::string name, double width, double length, double height) {
  return box(std::move(name), FeatureKind::Block, width, length, height);
}
Feature slot(std::string name, double width, double length, double height) {
  return box(std::move(name), FeatureKind::Slot, width, length, height);
}
Feature cylinder(std::string name, FeatureKind kind, double radius, double height) {
  return feature(std::move(name), kind, {{"radius", radius}, {"height", height}});
}

Frame at(double x, double y, double z, Rotation rotation = kIdentity) {
  return Frame{rotation, {x, y, z}};
}

// A quarter turn about world z: local x -> world y, local y -> world -x.
constexpr Rotation kQuarterTurnZ{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
// Local z -> world x, local x -> world -z (a quarter turn about world y).
constexpr Rotation kQuarterTurnY{{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}};

// Features and their frames, in declaration order.
struct Design {
  Model model;
  Placement placement;

  Design& add(Feature f, Frame frame) {
    model.features.push_back(std::move(f));
    placement.frames.push_back(frame);
    return *this;
  }
};

Solid built(const Design& design) {
  SolidResult result = buildDesignSolid(design.model, design.placement);
  std::string messages;
  for (const auto& d : result.diagnostics.all()) messages += d.message + "\n";
  INFO(messages);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  REQUIRE(result.solid);
  return *result.solid;
}

Solid featureSolid(const Feature& f, const Frame& frame) {
  SolidResult result = makeFeatureSolid(f, frame);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  REQUIRE(result.solid);
  return *result.solid;
}

// Each test's scratch directory.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("featc_test_solid") {}
};

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TopoDS_Shape readBrep(const std::string& path) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  REQUIRE(BRepTools::Read(shape, path.c_str(), builder));
  return shape;
}

TopoDS_Shape readStep(const std::string& path) {
  STEPControl_Reader reader;
  REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
  REQUIRE(reader.TransferRoots() > 0);
  return reader.OneShape();
}

// The design as an OCCT shape, through a BREP export, to check what our API
// does not expose: validity and topology.
TopoDS_Shape exportedShape(const Solid& solid) {
  TempDir dir;
  std::string path = dir.file("design.brep");
  REQUIRE_FALSE(exportSolid(solid, path, ExportFormat::Brep, Units::Mm));
  return readBrep(path);
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  int n = 0;
  for (TopExp_Explorer e(shape, type); e.More(); e.Next()) ++n;
  return n;
}

double volumeOf(const TopoDS_Shape& shape) {
  GProp_GProps properties;
  BRepGProp::VolumeProperties(shape, properties);
  return properties.Mass();
}

struct StlMesh {
  std::uint32_t triangles = 0;
  Box3 bounds;
};

// Binary STL: an 80-byte header, a triangle count, then per triangle a
// normal, three vertices (float x, y, z each) and a 2-byte attribute.
StlMesh readBinaryStl(const std::string& path) {
  std::string bytes = fileText(path);
  REQUIRE(bytes.size() >= 84);
  StlMesh mesh;
  std::memcpy(&mesh.triangles, bytes.data() + 80, 4);
  REQUIRE(bytes.size() == 84 + 50 * std::size_t{mesh.triangles});
  mesh.bounds.min.fill(std::numeric_limits<double>::max());
  mesh.bounds.max.fill(std::numeric_limits<double>::lowest());
  for (std::uint32_t t = 0; t < mesh.triangles; ++t) {
    std::array<float, 9> vertices;
    std::memcpy(vertices.data(), bytes.data() + 84 + 50 * std::size_t{t} + 12, sizeof vertices);
    for (int v = 0; v < 3; ++v)
      for (int axis = 0; axis < 3; ++axis) {
        double c = vertices[3 * v + axis];
        mesh.bounds.min[axis] = std::min(mesh.bounds.min[axis], c);
        mesh.bounds.max[axis] = std::max(mesh.bounds.max[axis], c);
      }
  }
  return mesh;
}

void requireBounds(const Box3& actual, const Box3& expected) {
  for (int axis = 0; axis < 3; ++axis) {
    INFO("axis " << axis);
    CHECK(actual.min[axis] == Approx(expected.min[axis]).margin(1e-4));
    CHECK(actual.max[axis] == Approx(expected.max[axis]).margin(1e-4));
  }
}

Approx exactly(double value) { return Approx(value).epsilon(1e-9); }
Approx closely(double value) { return Approx(value).epsilon(1e-6); }

}  // namespace

TEST_CASE("a block's volume and area are exact", "[kernel]") {
  Solid solid = featureSolid(block("b", 2, 3, 4), at(0, 0, 0));
  CHECK_FALSE(solid.isEmpty());
  CHECK(solid.volume() == exactly(24));
  CHECK(solid.area() == exactly(2 * (2 * 3 + 2 * 4 + 3 * 4)));

  Solid moved = featureSolid(block("b", 2, 3, 4), at(100, -50, 7, kQuarterTurnZ));
  CHECK(moved.volume() == exactly(24));
  CHECK(moved.area() == exactly(52));
}

TEST_CASE("a plate's thickness is its height", "[kernel]") {
  Feature plate = feature("p", FeatureKind::Plate, {{"width", 10}, {"length", 20}, {"thickness", 2}});
  CHECK(featureSolid(plate, at(0, 0, 0)).volume() == exactly(400));
}

TEST_CASE("a cylinder stands on its bottom centre along +z", "[kernel]") {
  Solid solid = featureSolid(cylinder("c", FeatureKind::Cylinder, 2, 5), at(0, 0, 0));
  CHECK(solid.volume() == closely(kPi * 4 * 5));
  CHECK(solid.area() == closely(2 * kPi * 2 * 5 + 2 * kPi * 4));

  TempDir dir;
  REQUIRE_FALSE(exportSolid(solid, dir.file("c.stl"), ExportFormat::Stl, Units::Mm));
  Box3 bounds = readBinaryStl(dir.file("c.stl")).bounds;
  // The tessellation's vertices lie on the circle but need not reach its extremes.
  for (int axis = 0; axis < 2; ++axis) {
    CHECK(bounds.min[axis] == Approx(-2).margin(0.05));
    CHECK(bounds.max[axis] == Approx(2).margin(0.05));
  }
  CHECK(bounds.min[2] == Approx(0).margin(1e-6));
  CHECK(bounds.max[2] == Approx(5).margin(1e-6));
}

TEST_CASE("a rotated block lands where its frame puts it", "[kernel]") {
  // world = rotation * local + origin: x in [5-20, 5], y in [0, 10], z in [0, 30].
  Feature rotated = block("r", 10, 20, 30);
  Frame frame = at(5, 0, 0, kQuarterTurnZ);

  TempDir dir;
  REQUIRE_FALSE(exportSolid(featureSolid(rotated, frame), dir.file("r.stl"), ExportFormat::Stl, Units::Mm));
  Box3 bounds = readBinaryStl(dir.file("r.stl")).bounds;
  requireBounds(bounds, Box3{{-15, 0, 0}, {5, 10, 30}});
  requireBounds(bounds, worldBox(rotated, frame));  // the solid agrees with the placement

  SECTION("a slot filling exactly that box cuts all of it") {
    Design design;
    design.add(rotated, frame).add(slot("s", 20, 10, 30), at(-15, 0, 0));
    Solid solid = built(design);
    CHECK(solid.isEmpty());
    CHECK(solid.volume() == 0);
  }
  SECTION("a slot where the unrotated block would be cuts nothing") {
    Design design;
    design.add(rotated, frame).add(slot("s", 10, 20, 30), at(5, 0, 0));
    CHECK(built(design).volume() == exactly(6000));
  }
}

TEST_CASE("a hole through a block cuts it", "[kernel]") {
  double full = 10 * 10 * 10, bore = kPi * 2 * 2 * 10;
  Design design;
  design.add(block("b", 10, 10, 10), at(0, 0, 0));

  SECTION("flush with both faces") {
    design.add(cylinder("h", FeatureKind::Hole, 2, 10), at(5, 5, 0));
  }
  SECTION("sticking out of both faces") {
    design.add(cylinder("h", FeatureKind::Hole, 2, 12), at(5, 5, -1));
  }
  SECTION("along x, turned by its frame") {
    design.add(cylinder("h", FeatureKind::Hole, 2, 12), at(-1, 5, 5, kQuarterTurnY));
  }
  Solid solid = built(design);
  CHECK(solid.volume() == closely(full - bore));
  TopoDS_Shape shape = exportedShape(solid);
  CHECK(BRepCheck_Analyzer(shape).IsValid());
  CHECK(count(shape, TopAbs_SOLID) == 1);
}

TEST_CASE("a cylinder declared after the hole fills it again", "[kernel]") {
  Design design;
  design.add(block("b", 10, 10, 10), at(0, 0, 0))
      .add(cylinder("h", FeatureKind::Hole, 2, 10), at(5, 5, 0))
      .add(cylinder("pin", FeatureKind::Cylinder, 2, 10), at(5, 5, 0));
  Solid solid = built(design);
  CHECK(solid.volume() == closely(1000));
  CHECK(solid.area() == closely(600));  // no face left inside the material

  TopoDS_Shape shape = exportedShape(solid);
  CHECK(BRepCheck_Analyzer(shape).IsValid());
  CHECK(count(shape, TopAbs_SOLID) == 1);
  CHECK(count(shape, TopAbs_FACE) == 6);  // coplanar pieces merged back into the box's faces
}

TEST_CASE("overlapping features, cut and filled again, give the last declared's material with faces in name order",
          "[kernel]") {
  // Three blocks in a row, each overlapping the next; a hole through the
  // first overlap and a pin filling it again, a hole through the last block,
  // a slot in a corner.
  Design design;
  design.add(block("a", 10, 10, 10), at(0, 0, 0))
      .add(block("b", 10, 10, 10), at(5, 0, 0))
      .add(block("c", 10, 10, 10), at(10, 0, 0))
      .add(cylinder("h", FeatureKind::Hole, 1, 10), at(7.5, 5, 0))
      .add(cylinder("pin", FeatureKind::Cylinder, 1.5, 10), at(7.5, 5, 0))
      .add(cylinder("bore", FeatureKind::Hole, 1, 10), at(16, 5, 0))
      .add(slot("s", 2, 2, 2), at(18, 0, 8));
  Solid solid = built(design);
  CHECK(solid.volume() == closely(20 * 10 * 10 - kPi * 1 * 10 - 8));
  TopoDS_Shape shape = exportedShape(solid);
  CHECK(BRepCheck_Analyzer(shape).IsValid());
  CHECK(count(shape, TopAbs_SOLID) == 1);

  const auto& faces = solid.faces();
  REQUIRE(faces.size() == static_cast<std::size_t>(count(shape, TopAbs_FACE)));
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    INFO(faces[i].names.front() << " before " << faces[i + 1].names.front());
    REQUIRE_FALSE(faces[i].names.empty());
    REQUIRE_FALSE(faces[i + 1].names.empty());
    bool sameFeature = faces[i].features.front().v == faces[i + 1].features.front().v;
    CHECK(faces[i].features.front().v <= faces[i + 1].features.front().v);
    if (sameFeature) CHECK(faces[i].names < faces[i + 1].names);
  }
}

TEST_CASE("a hole declared before the block does not cut it", "[kernel]") {
  Design design;
  design.add(cylinder("h", FeatureKind::Hole, 2, 10), at(5, 5, 0))
      .add(block("b", 10, 10, 10), at(0, 0, 0));
  CHECK(built(design).volume() == closely(1000));
}

TEST_CASE("touching boards of the bed fuse into one solid", "[kernel]") {
  // The boards of LANGUAGE.md section 6, placed as its constraints place them.
  double head = 900 * 20 * 450, rail = 20 * 1960 * 200;
  Design design;
  design.add(block("head", 900, 20, 450), at(0, 0, 0))
      .add(block("rail_l", 20, 1960, 200), at(0, 20, 150));

  SECTION("the rail on the head") {
    Solid solid = built(design);
    CHECK(solid.volume() == exactly(head + rail));
    double contact = 20 * 200;
    double headArea = 2 * (900 * 20 + 900 * 450 + 20 * 450);
    double railArea = 2 * (20 * 1960 + 20 * 200 + 1960 * 200);
    CHECK(solid.area() == exactly(headArea + railArea - 2 * contact));
    TopoDS_Shape shape = exportedShape(solid);
    CHECK(BRepCheck_Analyzer(shape).IsValid());
    CHECK(count(shape, TopAbs_SOLID) == 1);
  }
  SECTION("the whole bed") {
    design.add(block("rail_r", 20, 1960, 200), at(880, 20, 150))
        .add(block("foot", 900, 20, 450), at(0, 1980, 0))
        .add(block("base", 860, 1960, 20), at(20, 20, 150));
    double base = 860 * 1960 * 20;
    Solid solid = built(design);
    CHECK(solid.volume() == exactly(2 * head + 2 * rail + base));
    TopoDS_Shape shape = exportedShape(solid);
    CHECK(BRepCheck_Analyzer(shape).IsValid());
    CHECK(count(shape, TopAbs_SOLID) == 1);
  }
}

TEST_CASE("everything cut away leaves no material", "[kernel]") {
  Design design;
  design.add(block("b", 10, 10, 10), at(0, 0, 0)).add(slot("s", 12, 12, 12), at(-1, -1, -1));
  Solid empty = built(design);
  CHECK(empty.isEmpty());
  CHECK(empty.volume() == 0);
  CHECK(empty.area() == 0);

  SECTION("an additive feature declared afterwards starts afresh") {
    design.add(block("c", 1, 2, 3), at(50, 0, 0));
    CHECK(built(design).volume() == exactly(6));
  }
  SECTION("a subtractive feature alone leaves nothing") {
    Design hole;
    hole.add(cylinder("h", FeatureKind::Hole, 2, 10), at(0, 0, 0));
    CHECK(built(hole).isEmpty());
  }
  SECTION("it cannot be exported") {
    TempDir dir;
    auto error = exportSolid(empty, dir.file("empty.step"), ExportFormat::Step, Units::Mm);
    REQUIRE(error);
    CHECK(*error == "nothing to export: the design has no material");
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("a feature that cannot be built is a geometry error at its name", "[kernel]") {
  Feature pin = block("pin", 0, 1, 1);

  SolidResult result = makeFeatureSolid(pin, at(0, 0, 0));
  CHECK_FALSE(result.solid);
  REQUIRE(result.diagnostics.all().size() == 1);
  const Diagnostic& d = result.diagnostics.all()[0];
  CHECK(d.severity == Severity::Error);
  CHECK(d.code == "geometry");
  CHECK(d.range.file == testSource());
  CHECK(d.range.begin.line == 1);
  CHECK(d.range.begin.col == 7);
  CHECK_THAT(d.message, Catch::StartsWith("feature 'pin' could not be built: "));

  SECTION("in a design, which then has no solid") {
    Design design;
    design.add(block("b", 10, 10, 10), at(0, 0, 0)).add(pin, at(0, 0, 0));
    SolidResult designResult = buildDesignSolid(design.model, design.placement);
    CHECK_FALSE(designResult.solid);
    REQUIRE(designResult.diagnostics.all().size() == 1);
    CHECK_THAT(designResult.diagnostics.all()[0].message,
               Catch::StartsWith("feature 'pin' could not be built: "));
  }
  SECTION("a missing argument is reported the same way") {
    Feature rod = feature("rod", FeatureKind::Rod, {{"height", 10}});
    SolidResult missing = makeFeatureSolid(rod, at(0, 0, 0));
    CHECK_FALSE(missing.solid);
    REQUIRE(missing.diagnostics.hasErrors());
    CHECK_THAT(missing.diagnostics.all()[0].message,
               Catch::StartsWith("feature 'rod' could not be built: "));
  }
  SECTION("a frame whose matrix is not a rotation") {
    Rotation skewed{{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}};
    SolidResult skewedResult = makeFeatureSolid(block("b", 1, 1, 1), at(0, 0, 0, skewed));
    CHECK_FALSE(skewedResult.solid);
    CHECK(skewedResult.diagnostics.hasErrors());
  }
}

TEST_CASE("the export format follows the extension", "[kernel]") {
  CHECK(exportFormatFor("out/bed.step") == ExportFormat::Step);
  CHECK(exportFormatFor("bed.STP") == ExportFormat::Step);
  CHECK(exportFormatFor("bed.Stl") == ExportFormat::Stl);
  CHECK(exportFormatFor("bed.brep") == ExportFormat::Brep);
  CHECK_FALSE(exportFormatFor("bed.iges"));
  CHECK_FALSE(exportFormatFor("bed"));
  CHECK_FALSE(exportFormatFor("bed.step/"));
}

TEST_CASE("each export format writes a file that reads back", "[kernel]") {
  Design design;
  design.add(block("b", 10, 10, 10), at(0, 0, 0))
      .add(cylinder("h", FeatureKind::Hole, 2, 10), at(5, 5, 0));
  Solid solid = built(design);
  TempDir dir;

  SECTION("STEP") {
    std::string path = dir.file("part.step");
    REQUIRE_FALSE(exportSolid(solid, path, ExportFormat::Step, Units::Mm));
    CHECK(fileText(path).rfind("ISO-10303-21", 0) == 0);
    CHECK(volumeOf(readStep(path)) == closely(solid.volume()));
    CHECK(dir.entries() == std::vector<std::string>{"part.step"});
  }
  SECTION("STL") {
    std::string path = dir.file("part.stl");
    REQUIRE_FALSE(exportSolid(solid, path, ExportFormat::Stl, Units::Mm));
    StlMesh mesh = readBinaryStl(path);
    CHECK(mesh.triangles > 0);
    requireBounds(mesh.bounds, Box3{{0, 0, 0}, {10, 10, 10}});
    CHECK(dir.entries() == std::vector<std::string>{"part.stl"});
  }
  SECTION("BREP") {
    std::string path = dir.file("part.brep");
    REQUIRE_FALSE(exportSolid(solid, path, ExportFormat::Brep, Units::Mm));
    TopoDS_Shape shape = readBrep(path);
    CHECK(BRepCheck_Analyzer(shape).IsValid());
    CHECK(volumeOf(shape) == closely(solid.volume()));
    CHECK(dir.entries() == std::vector<std::string>{"part.brep"});
  }
  SECTION("over an existing file") {
    std::string path = dir.file("part.step");
    std::ofstream(path) << "stale";
    REQUIRE_FALSE(exportSolid(solid, path, ExportFormat::Step, Units::Mm));
    CHECK(fileText(path).rfind("ISO-10303-21", 0) == 0);
  }
}

TEST_CASE("an export that cannot be written names the path and leaves no file", "[kernel]") {
  Solid solid = featureSolid(block("b", 1, 1, 1), at(0, 0, 0));
  TempDir dir;

  SECTION("into a directory that does not exist") {
    std::string path = dir.file("missing/part.step");
    auto error = exportSolid(solid, path, ExportFormat::Step, Units::Mm);
    REQUIRE(error);
    CHECK_THAT(*error, Catch::StartsWith("cannot write '" + path + "': "));
    CHECK(dir.entries().empty());
  }
  SECTION("over a directory of that name") {
    std::string path = dir.file("taken.brep");
    fs::create_directory(path);
    auto error = exportSolid(solid, path, ExportFormat::Brep, Units::Mm);
    REQUIRE(error);
    CHECK_THAT(*error, Catch::StartsWith("cannot write '" + path + "': "));
    CHECK(dir.entries() == std::vector<std::string>{"taken.brep"});
    CHECK(fs::is_empty(path));
  }
}
