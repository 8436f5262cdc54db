// The only translation unit that builds OpenCASCADE shapes: feature
// primitives, the last-declared-wins booleans of the design, and the writers.
#include "kernel/solid.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <BOPAlgo_CellsBuilder.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_ProgressRange.hxx>
#include <Message_Messenger.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_StepModel.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <StlAPI_Writer.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>

#include "base/atomic_file.hpp"
#include "kernel/face_history.hpp"
#include "kernel/occt_util.hpp"

namespace featc::kernel {

namespace {

// STL chord tolerance as a fraction of the bounding box diagonal: fine enough
// to look round, coarse enough to stay small for a whole assembly.
constexpr double kStlRelativeDeflection = 1e-3;
constexpr double kStlAngularDeflection = 0.5;  // radians

bool hasSolid(const TopoDS_Shape& shape) {
  if (shape.IsNull()) return false;
  TopExp_Explorer solids(shape, TopAbs_SOLID);
  return solids.More();
}

// The feature in its local frame (LANGUAGE.md section 3). Throws on OCCT failure.
TopoDS_Shape localShape(const Feature& feature) {
  if (feature.shape() == Shape::Box) {
    auto [width, length, height] = feature.extent();
    return BRepPrimAPI_MakeBox(width, length, height).Solid();
  }
  return BRepPrimAPI_MakeCylinder(feature.arg("radius"), feature.arg("height")).Solid();
}

// Booleans leave a face split wherever an argument's face met it; merging the
// coplanar pieces gives the faces a user would name, and `names` follows the
// merge. The merge is cosmetic, so if OCCT fails at it the unmerged (valid)
// shape is kept.
TopoDS_Shape withSameDomainFacesMerged(const TopoDS_Shape& shape, FaceHistory& names) {
  try {
    ShapeUpgrade_UnifySameDomain unify(shape, true, true, false);
    unify.Build();
    names.follow(unify.History());
    return unify.Shape();
  } catch (const Standard_Failure&) {
    return shape;
  }
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// The STEP translator reports its statistics to OCCT's default messenger,
// which prints to stdout; library code does not print, so while it runs the
// messenger has no printers.
class SilencedMessenger {
 public:
  SilencedMessenger() : saved_(Message::DefaultMessenger()->Printers()) {
    Message::DefaultMessenger()->ChangePrinters().Clear();
  }
  ~SilencedMessenger() { Message::DefaultMessenger()->ChangePrinters() = saved_; }
  SilencedMessenger(const SilencedMessenger&) = delete;
  SilencedMessenger& operator=(const SilencedMessenger&) = delete;

 private:
  Message_SequenceOfPrinters saved_;
};

// The names OCCT's STEP translator gives the units of LANGUAGE.md, and their
// length in millimetres.
struct StepUnit {
  const char* name;
  double millimetres;
};

StepUnit stepUnit(Units units) {
  switch (units) {
    case Units::Mm: return {"MM", 1};
    case Units::Cm: return {"CM", 10};
    case Units::M: return {"M", 1000};
    case Units::In: return {"INCH", 25.4};
  }
  return {"MM", 1};
}

// Faces outside a solid or edges outside a face: an analysis shape, whose
// pieces share their junctions (a design solid has neither).
bool isNonManifold(const TopoDS_Shape& shape) {
  TopExp_Explorer freeFaces(shape, TopAbs_FACE, TopAbs_SOLID);
  TopExp_Explorer freeEdges(shape, TopAbs_EDGE, TopAbs_FACE);
  return freeFaces.More() || freeEdges.More();
}

std::optional<std::string> writeStep(const TopoDS_Shape& shape, const std::string& file,
                                     Units units) {
  SilencedMessenger silenced;
  STEPControl_Writer writer;  // initialises the translator's static parameters
  // The shape's coordinates are in the model's unit and are written as they
  // are, declared in that unit.
  StepUnit unit = stepUnit(units);
  Interface_Static::SetCVal("write.step.unit", unit.name);
  writer.Model()->SetLocalLengthUnit(unit.millimetres);
  writer.Model()->SetWriteLengthUnit(unit.millimetres);
  // By default the translator writes each free face as a shell of its own,
  // with its own edges, so the junctions an analysis shape shares would come
  // back unshared. In non-manifold mode the faces share their edges (a
  // reader needs read.step.nonmanifold to keep them shared). Design solids
  // stay in the default manifold mode, which every reader takes as solids;
  // the parameter is global, so it is set for every export.
  Interface_Static::SetIVal("write.step.nonmanifold", isNonManifold(shape) ? 1 : 0);
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    return "the STEP translator rejected the shape";
  if (writer.Write(file.c_str()) != IFSelect_RetDone) return "the STEP writer failed";
  return std::nullopt;
}

double stlDeflection(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  return kStlRelativeDeflection * std::sqrt(box.SquareExtent());
}

std::optional<std::string> writeStl(const TopoDS_Shape& shape, const std::string& file) {
  // Meshing attaches triangulations to the faces it meshes; a Solid is shared
  // and immutable, so a copy is meshed.
  TopoDS_Shape copy = BRepBuilderAPI_Copy(shape).Shape();
  BRepMesh_IncrementalMesh mesh(copy, stlDeflection(copy), false, kStlAngularDeflection);
  if (!mesh.IsDone()) return "the shape could not be triangulated";
  StlAPI_Writer writer;
  writer.ASCIIMode() = false;
  if (!writer.Write(copy, file.c_str())) return "the STL writer failed";
  return std::nullopt;
}

std::optional<std::string> writeBrep(const TopoDS_Shape& shape, const std::string& file) {
  if (!BRepTools::Write(shape, file.c_str())) return "the BREP writer failed";
  return std::nullopt;
}

std::optional<std::string> writeShape(const TopoDS_Shape& shape, const std::string& file,
                                      ExportFormat format, Units units) {
  try {
    switch (format) {
      case ExportFormat::Step: return writeStep(shape, file, units);
      case ExportFormat::Stl: return writeStl(shape, file);
      case ExportFormat::Brep: return writeBrep(shape, file);
    }
    return "unknown export format";
  } catch (const Standard_Failure& failure) {
    return failureText(failure);
  } catch (const std::exception& error) {
    return error.what();
  }
}

// The OCCT writers report only that they failed; creating the file first
// gets the system's reason (a missing directory, no permission).
std::optional<std::string> createEmptyFile(const std::string& file) {
  std::FILE* handle = std::fopen(file.c_str(), "wb");
  if (handle == nullptr) return std::strerror(errno);
  std::fclose(handle);
  return std::nullopt;
}

// Merges the vertices that faces share along their edges: BRepMesh gives each
// face its own nodes, at the same positions along a shared edge.
class PointMerger {
 public:
  PointMerger(BoundaryTriangulation& out, double tolerance) : out_(out), tolerance_(tolerance) {}
  std::uint32_t add(const gp_Pnt& p) {
    std::array<long long, 3> key{std::llround(p.X() / tolerance_), std::llround(p.Y() / tolerance_),
                                 std::llround(p.Z() / tolerance_)};
    auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(out_.points.size()));
    if (inserted) out_.points.push_back({p.X(), p.Y(), p.Z()});
    return it->second;
  }

 private:
  BoundaryTriangulation& out_;
  double tolerance_;
  std::map<std::array<long long, 3>, std::uint32_t> index_;
};

// The face's nodes as merged point indices (0-based), or empty without a triangulation.
std::vector<std::uint32_t> addFace(const TopoDS_Face& face, std::uint32_t faceId,
                                   PointMerger& merger, BoundaryTriangulation& out) {
  TopLoc_Location location;
  Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
  if (triangulation.IsNull()) return {};
  const gp_Trsf& trsf = location.Transformation();
  std::vector<std::uint32_t> nodes;
  for (int i = 1; i <= triangulation->NbNodes(); ++i)
    nodes.push_back(merger.add(triangulation->Node(i).Transformed(trsf)));
  bool reversed = face.Orientation() == TopAbs_REVERSED;
  for (int i = 1; i <= triangulation->NbTriangles(); ++i) {
    int a, b, c;
    triangulation->Triangle(i).Get(a, b, c);
    if (reversed) std::swap(b, c);
    std::array<std::uint32_t, 3> t{nodes[a - 1], nodes[b - 1], nodes[c - 1]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // collapsed by the merge
    out.triangles.push_back(t);
    out.triangleFace.push_back(faceId);
  }
  return nodes;
}

void addCurves(const TopoDS_Shape& shape, const TopTools_IndexedMapOfShape& faces,
               const std::vector<std::vector<std::uint32_t>>& faceNodes,
               BoundaryTriangulation& out) {
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  std::map<std::uint32_t, int> endCount;
  for (int e = 1; e <= edgeFaces.Extent(); ++e) {
    const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(e));
    const TopTools_ListOfShape& adjacent = edgeFaces.FindFromIndex(e);
    if (BRep_Tool::Degenerated(edge) || adjacent.IsEmpty()) continue;
    const TopoDS_Face& face = TopoDS::Face(adjacent.First());
    if (BRep_Tool::IsClosed(edge, face)) continue;  // a seam: the surface is smooth across it
    int faceIndex = faces.FindIndex(face);
    if (faceIndex == 0 || faceNodes[faceIndex - 1].empty()) continue;
    TopLoc_Location location;
    Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    Handle(Poly_PolygonOnTriangulation) polygon =
        BRep_Tool::PolygonOnTriangulation(edge, triangulation, location);
    if (polygon.IsNull()) continue;
    BoundaryTriangulation::Curve curve;
    curve.edge = static_cast<std::uint32_t>(e - 1);
    const TColStd_Array1OfInteger& nodes = polygon->Nodes();
    for (int i = nodes.Lower(); i <= nodes.Upper(); ++i)
      curve.points.push_back(faceNodes[faceIndex - 1][nodes(i) - 1]);
    if (curve.points.size() < 2) continue;
    if (!curve.closed()) {
      endCount[curve.points.front()]++;
      endCount[curve.points.back()]++;
    }
    out.curves.push_back(std::move(curve));
  }
  for (const auto& [point, count] : endCount) out.corners.push_back(point);
}

}  // namespace

BoundaryResult triangulateBoundary(const Solid& solid, double deflection,
                                   double angularDeflection) {
  if (solid.isEmpty()) return {std::nullopt, "the design has no material"};
  try {
    // Meshing attaches triangulations to the faces; a Solid is shared and
    // immutable, so a copy is meshed.
    TopoDS_Shape copy = BRepBuilderAPI_Copy(solid.impl().shape).Shape();
    BRepMesh_IncrementalMesh mesh(copy, deflection, false, angularDeflection);
    if (!mesh.IsDone()) return {std::nullopt, "the boundary could not be triangulated"};
    Bnd_Box box;
    BRepBndLib::Add(copy, box);
    BoundaryTriangulation out;
    PointMerger merger(out, 1e-9 * std::sqrt(box.SquareExtent()));
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(copy, TopAbs_FACE, faces);
    out.faceCount = static_cast<std::uint32_t>(faces.Extent());
    for (const NamedFace& face : solid.faces()) out.faceNames.push_back(face.names);
    std::vector<std::vector<std::uint32_t>> faceNodes;
    for (int f = 1; f <= faces.Extent(); ++f) {
      faceNodes.push_back(addFace(TopoDS::Face(faces(f)), static_cast<std::uint32_t>(f - 1), merger, out));
      if (faceNodes.back().empty())
        return {std::nullopt, faceLabel(out, static_cast<std::uint32_t>(f - 1)) + " could not be triangulated"};
    }
    addCurves(copy, faces, faceNodes, out);
    return {std::move(out), ""};
  } catch (const Standard_Failure& failure) {
    return {std::nullopt, "the boundary could not be triangulated: " + failureText(failure)};
  }
}

double Solid::volume() const {
  // The free faces of an analysis shape enclose nothing; BRepGProp would
  // integrate them as if they were closed.
  if (!hasSolid(impl_->shape)) return 0;
  GProp_GProps properties;
  BRepGProp::VolumeProperties(impl_->shape, properties);
  return properties.Mass();
}

double Solid::area() const {
  if (isEmpty()) return 0;
  GProp_GProps properties;
  BRepGProp::SurfaceProperties(impl_->shape, properties);
  return properties.Mass();
}

// A design solid's shape is null or has solids; an analysis shape may have
// only faces and edges, which still count as something to export.
bool Solid::isEmpty() const { return !hasGeometry(impl_->shape); }

const std::vector<NamedFace>& Solid::faces() const { return impl_->names.faces; }

std::vector<NamedEdge> Solid::namedEdges() const {
  std::vector<NamedEdge> named;
  if (impl_->names.edges.empty()) return named;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(impl_->shape, TopAbs_EDGE, edges);
  for (int e = 1; e <= edges.Extent(); ++e) {
    const auto& names = impl_->names.edges.at(e - 1);
    if (names.empty()) continue;
    // Forward: an internal edge (a junction inside a face) has no oriented ends.
    TopoDS_Vertex first, last;
    TopExp::Vertices(TopoDS::Edge(edges(e).Oriented(TopAbs_FORWARD)), first, last);
    GProp_GProps properties;
    BRepGProp::LinearProperties(edges(e), properties);
    gp_Pnt a = BRep_Tool::Pnt(first), b = BRep_Tool::Pnt(last);
    named.push_back({names, properties.Mass(), {a.X(), a.Y(), a.Z()}, {b.X(), b.Y(), b.Z()}});
  }
  return named;
}

std::vector<NamedPoint> Solid::namedPoints() const {
  std::vector<NamedPoint> named;
  if (impl_->names.vertices.empty()) return named;
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(impl_->shape, TopAbs_VERTEX, vertices);
  for (int v = 1; v <= vertices.Extent(); ++v) {
    const auto& names = impl_->names.vertices.at(v - 1);
    if (names.empty()) continue;
    gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(v)));
    named.push_back({names, {p.X(), p.Y(), p.Z()}});
  }
  return named;
}

SolidResult makeFeatureSolid(const Feature& feature, const Frame& frame) {
  SolidResult result;
  auto shape = placedShape(feature, frame, [&] { return localShape(feature); }, result.diagnostics);
  if (shape) result.solid = solidOf(*shape);
  return result;
}

namespace {

// BOPAlgo_CellsBuilder remakes its history of every part on each change to
// its result, which makes n changes cost n²; this one makes it once, when
// asked.
class CellsWithHistoryAtEnd : public BOPAlgo_CellsBuilder {
 public:
  CellsWithHistoryAtEnd() { SetToFillHistory(false); }
  Handle(BRepTools_History) historyNow() {
    SetToFillHistory(true);
    PrepareHistory(Message_ProgressRange());
    return History();
  }
};

// Last declared wins, in one General Fuse of every feature: it cuts space
// into cells (OCCT's bounding-box tree keeps each feature's intersections to
// its neighbours), and the features, in declaration order, add their cells to
// the material or take them away — the rule's booleans without one operation
// per feature. `names` follows the operation's history. Empty when OCCT
// fails; the result may have no solid (everything cut away).
std::optional<TopoDS_Shape> lastDeclaredWins(const Model& model, const std::vector<TopoDS_Shape>& shapes,
                                             FaceHistory& names) {
  try {
    CellsWithHistoryAtEnd cells;
    TopTools_ListOfShape arguments;
    for (const TopoDS_Shape& shape : shapes) arguments.Append(shape);
    cells.SetArguments(arguments);
    cells.SetRunParallel(true);
    cells.Perform();
    if (cells.HasErrors()) return std::nullopt;
    const TopTools_ListOfShape none;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      TopTools_ListOfShape feature;
      feature.Append(shapes[i]);
      if (model.features[i].nature() == Nature::Additive) cells.AddToResult(feature, none, /*material=*/1);
      else cells.RemoveFromResult(feature, none);
    }
    cells.RemoveInternalBoundaries();
    if (cells.HasErrors()) return std::nullopt;
    names.follow(cells.historyNow());
    return cells.Shape();
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
}

// The same, one boolean per feature in declaration order: slower, but when
// OCCT fails it says which feature could not be combined with the ones
// before it (an error in `diagnostics`).
std::optional<TopoDS_Shape> featureByFeature(const Model& model, const std::vector<TopoDS_Shape>& shapes,
                                             FaceHistory& names, Diagnostics& diagnostics) {
  TopoDS_Shape material;  // null while nothing is material
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Feature& feature = model.features[i];
    if (material.IsNull()) {
      // A subtractive feature with nothing before it to cut leaves nothing.
      if (feature.nature() == Nature::Additive) material = shapes[i];
      continue;
    }
    std::string failure;
    Handle(BRepTools_History) history;
    auto next = booleanOf(material, shapes[i], feature.nature() == Nature::Additive, failure, &history);
    if (!next) {
      const char* operation = feature.nature() == Nature::Additive ? "fusing" : "cutting";
      diagnostics.error("geometry", feature.nameRange,
                        "feature '" + feature.name + "' could not be combined with the " +
                            "features declared before it: " + operation + " failed: " + failure);
      return std::nullopt;
    }
    names.follow(history);
    // Everything cut away: the next additive feature starts afresh.
    material = hasSolid(*next) ? *next : TopoDS_Shape();
  }
  return material;
}

FaceHistory namesOfFeatures(const Placement& placement, const std::vector<TopoDS_Shape>& shapes) {
  FaceHistory names;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    names.addFeature(FeatureId{static_cast<std::uint32_t>(i)}, placement.frames[i], shapes[i]);
  return names;
}

// Faces in the order of their names: by feature, then by the name's
// spelling; unnamed ones last, by descending area. Face ids then depend on
// the design alone, not on how its booleans were made.
bool namedBefore(const NamedFace& a, const NamedFace& b) {
  if (a.names.empty() != b.names.empty()) return b.names.empty();
  if (!a.names.empty() && a.names != b.names)
    return a.features.front().v != b.features.front().v ? a.features.front().v < b.features.front().v
                                                        : a.names < b.names;
  return a.area > b.area;
}

struct Ordered {
  TopoDS_Shape shape;
  std::size_t first;  // the smallest rank of its faces
};

// `shape` rebuilt with every container's children in the order of their
// faces' ranks (`rankOf`); the faces themselves are the same, so the names
// that follow them still hold.
template <class RankOf>
Ordered inRankOrder(const TopoDS_Shape& shape, const RankOf& rankOf) {
  if (shape.ShapeType() == TopAbs_FACE) return {shape, rankOf(shape)};
  std::vector<Ordered> children;
  for (TopoDS_Iterator it(shape); it.More(); it.Next()) children.push_back(inRankOrder(it.Value(), rankOf));
  std::stable_sort(children.begin(), children.end(),
                   [](const Ordered& a, const Ordered& b) { return a.first < b.first; });
  // The iterator composed each child's location and orientation with the
  // container's, so the rebuilt container has neither.
  TopoDS_Shape container = shape.EmptyCopied();
  container.Location(TopLoc_Location());
  container.Orientation(TopAbs_FORWARD);
  BRep_Builder builder;
  for (const Ordered& child : children) builder.Add(container, child.shape);
  container.Closed(shape.Closed());
  return {container, children.empty() ? SIZE_MAX : children.front().first};
}

// The shape with its faces in name order (namedBefore), and `named` in the
// same order.
TopoDS_Shape withFacesInNameOrder(const TopoDS_Shape& shape, std::vector<NamedFace>& named) {
  std::vector<std::size_t> order(named.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return namedBefore(named[a], named[b]); });
  std::vector<std::size_t> rank(named.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  auto rankOf = [&](const TopoDS_Shape& face) {
    int index = faces.FindIndex(face);
    return index == 0 ? SIZE_MAX : rank[index - 1];
  };
  TopoDS_Shape ordered = inRankOrder(shape, rankOf).shape;
  TopTools_IndexedMapOfShape orderedFaces;
  TopExp::MapShapes(ordered, TopAbs_FACE, orderedFaces);
  std::vector<NamedFace> reordered;
  for (int f = 1; f <= orderedFaces.Extent(); ++f)
    reordered.push_back(std::move(named[faces.FindIndex(orderedFaces(f)) - 1]));
  named = std::move(reordered);
  return ordered;
}

}  // namespace

SolidResult buildDesignSolid(const Model& model, const Placement& placement) {
  if (placement.frames.size() != model.features.size())
    throw std::invalid_argument("buildDesignSolid: the placement has " +
                                std::to_string(placement.frames.size()) + " frames for " +
                                std::to_string(model.features.size()) + " features");
  SolidResult result;
  std::vector<TopoDS_Shape> shapes;
  for (std::size_t i = 0; i < model.features.size(); ++i) {
    auto shape = placedShape(model.features[i], placement.frames[i],
                             [&] { return localShape(model.features[i]); }, result.diagnostics);
    shapes.push_back(shape ? *shape : TopoDS_Shape());
  }
  if (result.diagnostics.hasErrors()) return result;

  FaceHistory names = namesOfFeatures(placement, shapes);
  std::optional<TopoDS_Shape> built = lastDeclaredWins(model, shapes, names);
  if (!built) {
    names = namesOfFeatures(placement, shapes);
    built = featureByFeature(model, shapes, names, result.diagnostics);
    if (!built) return result;
  }
  if (!hasSolid(*built)) {
    result.solid = solidOf(TopoDS_Shape());
    return result;
  }
  TopoDS_Shape material = withSameDomainFacesMerged(*built, names);
  std::vector<NamedFace> named = names.namedFaces(material, model);
  material = withFacesInNameOrder(material, named);
  result.solid = solidOf(material, {std::move(named), {}, {}});
  return result;
}

std::optional<ExportFormat> exportFormatFor(const std::string& path) {
  std::string extension = lowercase(std::filesystem::path(path).extension().string());
  if (extension == ".step" || extension == ".stp") return ExportFormat::Step;
  if (extension == ".stl") return ExportFormat::Stl;
  if (extension == ".brep") return ExportFormat::Brep;
  return std::nullopt;
}

std::optional<std::string> exportSolid(const Solid& solid, const std::string& path,
                                       ExportFormat format, Units units) {
  if (solid.isEmpty()) return "nothing to export: the design has no material";
  return writeThroughTemporary(path, [&](const std::string& temporary) {
    auto failure = createEmptyFile(temporary);
    return failure ? failure : writeShape(solid.impl().shape, temporary, format, units);
  });
}

namespace {

std::optional<TopoDS_Shape> readStep(const std::string& path) {
  SilencedMessenger silenced;
  STEPControl_Reader reader;  // initialises the translator's static parameters
  // Without it the reader gives every face of a non-manifold shell its own
  // edges, losing the junctions the analysis view shares.
  Interface_Static::SetIVal("read.step.nonmanifold", 1);
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone || reader.TransferRoots() == 0)
    return std::nullopt;
  return reader.OneShape();
}

std::optional<TopoDS_Shape> readBrep(const std::string& path) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  if (!BRepTools::Read(shape, path.c_str(), builder)) return std::nullopt;
  return shape;
}

}  // namespace

ImportResult importSolid(const std::string& path) {
  auto format = exportFormatFor(path);
  if (!format || *format == ExportFormat::Stl)
    return {std::nullopt, "cannot read '" + path + "': only STEP and BREP files are read"};
  try {
    auto shape = *format == ExportFormat::Step ? readStep(path) : readBrep(path);
    if (!shape) return {std::nullopt, "cannot read '" + path + "'"};
    return {solidOf(*shape), {}};
  } catch (const Standard_Failure& failure) {
    return {std::nullopt, "cannot read '" + path + "': " + failureText(failure)};
  }
}

}  // namespace featc::kernel
