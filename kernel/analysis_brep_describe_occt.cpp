// describeAnalysisBrep (kernel/analysis_brep.hpp) over the fused analysis
// BRep: faces not on a solid (the plates' mid-surfaces) with their wires
// split into loops and internal edges, the edges they use and the free edges
// (beams), each tagged by the piece that contains it.
#include "kernel/analysis_brep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Circ.hxx>

#include "kernel/occt_util.hpp"

namespace featc::kernel {
namespace {

using Dimension = AnalysisPiece::Dimension;
constexpr std::uint32_t kNone = AnalysisGeometry::kNone;
// Points per curve standing for a curve that is neither a line nor a circle.
constexpr int kPolylinePoints = 256;

Vec3 vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 vec(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }

Vec3 unitAxis(int axis) {
  Vec3 e{0, 0, 0};
  e[axis] = 1;
  return e;
}

std::vector<int> flatAxes(const Box3& box) {
  std::vector<int> axes;
  for (int axis = 0; axis < 3; ++axis)
    if (box.min[axis] == box.max[axis]) axes.push_back(axis);
  return axes;
}

// Whether the world point lies in the piece's geometry (a plate's rectangle
// or disc, a beam's segment, a solid's box or cylinder), within `tolerance`.
bool contains(const AnalysisPiece& piece, Shape shape, const Frame& frame, const Vec3& world) {
  const Box3& b = piece.local;
  double extent = 0;
  for (int axis = 0; axis < 3; ++axis) extent = std::max(extent, b.max[axis] - b.min[axis]);
  double tolerance = 1e-6 * (1 + extent);
  Vec3 p = frame.toLocal(world);
  auto within = [&](int axis) { return p[axis] >= b.min[axis] - tolerance && p[axis] <= b.max[axis] + tolerance; };
  if (shape == Shape::Cylinder && piece.dimension != Dimension::Edge) {
    if (std::hypot(p[0], p[1]) > b.max[0] + tolerance) return false;
    return piece.dimension == Dimension::Solid ? within(2) : std::abs(p[2] - b.min[2]) <= tolerance;
  }
  for (int axis = 0; axis < 3; ++axis)
    if (!within(axis)) return false;
  return true;
}

// The world normal of a plate piece: its local flat axis.
Vec3 plateNormal(const AnalysisPiece& piece, const Frame& frame) {
  return frame.directionToWorld(unitAxis(flatAxes(piece.local).front()));
}

// The last-declared additive piece of `dimension` containing the point: where
// pieces overlap, the one declared last decides (LANGUAGE.md section 3). For
// a face, `normal` is its plane's: a plate standing on another touches the
// other's faces along its edge, so the plate must also lie in their plane.
std::uint32_t featureAt(const Model& model, const Placement& placement, const std::vector<AnalysisPiece>& pieces,
                        Dimension dimension, const Vec3& p, const Vec3& normal = {0, 0, 0}) {
  for (auto piece = pieces.rbegin(); piece != pieces.rend(); ++piece) {
    const Feature& feature = model.feature(piece->feature);
    const Frame& frame = placement.frame(piece->feature);
    if (piece->dimension != dimension || feature.nature() != Nature::Additive) continue;
    if (dimension == Dimension::Face) {
      Vec3 n = plateNormal(*piece, frame);
      if (std::abs(n[0] * normal[0] + n[1] * normal[1] + n[2] * normal[2]) < 0.5) continue;
    }
    if (contains(*piece, feature.shape(), frame, p)) return piece->feature.v;
  }
  return kNone;
}

const AnalysisPiece& pieceOf(const std::vector<AnalysisPiece>& pieces, std::uint32_t feature) {
  for (const AnalysisPiece& piece : pieces)
    if (piece.feature.v == feature) return piece;
  throw std::logic_error("describeAnalysisBrep: no piece for feature " + std::to_string(feature));
}

AnalysisCurve curveOf(const TopoDS_Edge& edge) {
  BRepAdaptor_Curve c(edge);
  double first = c.FirstParameter(), last = c.LastParameter();
  AnalysisCurve curve;
  curve.length = GCPnts_AbscissaPoint::Length(c);
  switch (c.GetType()) {
    case GeomAbs_Line:
      curve.kind = AnalysisCurve::Kind::Line;
      curve.start = vec(c.Value(first));
      curve.end = vec(c.Value(last));
      break;
    case GeomAbs_Circle: {
      gp_Circ circle = c.Circle();
      curve.kind = AnalysisCurve::Kind::Arc;
      curve.center = vec(circle.Location());
      curve.xAxis = vec(circle.XAxis().Direction());
      curve.yAxis = vec(circle.YAxis().Direction());
      curve.radius = circle.Radius();
      curve.angle0 = first;
      curve.angle1 = last;
      break;
    }
    default:
      curve.kind = AnalysisCurve::Kind::Polyline;
      for (int i = 0; i <= kPolylinePoints; ++i)
        curve.points.push_back(vec(c.Value(first + (last - first) * i / kPolylinePoints)));
      break;
  }
  return curve;
}

// Numbers the vertices and edges the description uses, in the order met.
struct Numbering {
  TopTools_IndexedMapOfShape vertices, edges;
  AnalysisGeometry& g;

  std::uint32_t vertex(const TopoDS_Vertex& v) {
    int before = vertices.Extent();
    int index = vertices.Add(v);
    if (index > before) g.vertices.push_back(vec(BRep_Tool::Pnt(v)));
    return static_cast<std::uint32_t>(index - 1);
  }

  std::uint32_t edge(const TopoDS_Edge& e) {
    int before = edges.Extent();
    int index = edges.Add(e);
    if (index > before) {
      // Forward, so that its first vertex sits at the curve's first parameter.
      TopoDS_Edge forward = TopoDS::Edge(e.Oriented(TopAbs_FORWARD));
      TopoDS_Vertex v1, v2;
      TopExp::Vertices(forward, v1, v2);
      AnalysisGeometry::Edge described;
      described.first = vertex(v1);
      described.last = vertex(v2);
      described.curve = curveOf(forward);
      g.edges.push_back(std::move(described));
    }
    return static_cast<std::uint32_t>(index - 1);
  }
};

void addUnique(std::vector<std::uint32_t>& list, std::uint32_t value) {
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

// One face: its plane from the plate it lies on, its wires split into the
// outer loop, inner loops and internal edges, its internal vertices.
AnalysisGeometry::Face describeFace(const TopoDS_Face& face, std::uint32_t index, const Model& model,
                                    const Placement& placement, const std::vector<AnalysisPiece>& pieces,
                                    Numbering& numbering) {
  AnalysisGeometry::Face f;
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  f.area = props.Mass();
  f.origin = vec(props.CentreOfMass());
  // A plate is convex (a rectangle or a disc), so the centroid of any part of
  // it lies in it.
  Vec3 planeNormal = vec(BRepAdaptor_Surface(face).Plane().Axis().Direction());
  f.feature = featureAt(model, placement, pieces, Dimension::Face, f.origin, planeNormal);
  if (f.feature == kNone) throw std::logic_error("a face of the analysis shape lies on no plate");
  const AnalysisPiece& piece = pieceOf(pieces, f.feature);
  int flat = flatAxes(piece.local).front();
  const Frame& frame = placement.frame(piece.feature);
  f.normal = plateNormal(piece, frame);
  f.u = frame.directionToWorld(unitAxis((flat + 1) % 3));
  f.v = frame.directionToWorld(unitAxis((flat + 2) % 3));

  TopoDS_Wire outerWire = BRepTools::OuterWire(face);
  for (TopoDS_Iterator child(face); child.More(); child.Next()) {
    if (child.Value().ShapeType() == TopAbs_VERTEX) {
      addUnique(f.internalVertices, numbering.vertex(TopoDS::Vertex(child.Value())));
      continue;
    }
    if (child.Value().ShapeType() != TopAbs_WIRE) continue;
    std::vector<std::uint32_t> loop;
    for (TopoDS_Iterator e(child.Value()); e.More(); e.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(e.Value());
      if (BRep_Tool::Degenerated(edge)) continue;
      std::uint32_t id = numbering.edge(edge);
      addUnique(numbering.g.edges[id].faces, index);
      bool internal = edge.Orientation() == TopAbs_INTERNAL || edge.Orientation() == TopAbs_EXTERNAL;
      addUnique(internal ? f.internalEdges : loop, id);
    }
    if (child.Value().IsSame(outerWire)) {
      f.outer = loop;
    } else if (!loop.empty()) {
      f.inner.push_back(loop);
    }
  }
  return f;
}

// A plate whose mid-surface lies on a solid's face (the solid adjusted up to
// it) has become that face: it is refused (std::runtime_error) rather than
// left out silently. A plate cut away entirely has no face and is no error.
void refusePlatesOnSolids(const TopTools_IndexedMapOfShape& solidFaces, const Model& model,
                          const Placement& placement, const std::vector<AnalysisPiece>& pieces,
                          const AnalysisGeometry& g) {
  for (const AnalysisPiece& piece : pieces) {
    if (piece.dimension != Dimension::Face) continue;
    auto meshed = [&](const AnalysisGeometry::Face& f) { return f.feature == piece.feature.v; };
    if (std::any_of(g.faces.begin(), g.faces.end(), meshed)) continue;
    for (int i = 1; i <= solidFaces.Extent(); ++i) {
      TopoDS_Face face = TopoDS::Face(solidFaces(i));
      BRepAdaptor_Surface surface(face);
      if (surface.GetType() != GeomAbs_Plane) continue;
      GProp_GProps props;
      BRepGProp::SurfaceProperties(face, props);
      Vec3 normal = vec(surface.Plane().Axis().Direction());
      if (featureAt(model, placement, pieces, Dimension::Face, vec(props.CentreOfMass()), normal) != piece.feature.v)
        continue;
      throw std::runtime_error("plate '" + g.featureNames[piece.feature.v] +
                               "' lies on a face of a solid: plates on solids' faces are not meshed yet");
    }
  }
}

// Each described edge's and vertex's names, from the shape's.
void nameEdgesAndVertices(const TopoDS_Shape& shape, const ShapeNames& names, const Numbering& numbering,
                          AnalysisGeometry& g) {
  TopTools_IndexedMapOfShape edges, vertices;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  if (!names.edges.empty())
    for (std::size_t i = 0; i < g.edges.size(); ++i)
      g.edges[i].names = names.edges.at(edges.FindIndex(numbering.edges(static_cast<int>(i) + 1)) - 1);
  g.vertexNames.assign(g.vertices.size(), {});
  if (!names.vertices.empty())
    for (std::size_t i = 0; i < g.vertices.size(); ++i)
      g.vertexNames[i] = names.vertices.at(vertices.FindIndex(numbering.vertices(static_cast<int>(i) + 1)) - 1);
}

void describe(const TopoDS_Shape& shape, const Model& model, const Placement& placement,
              const std::vector<AnalysisPiece>& pieces, const ShapeNames& names, AnalysisGeometry& g) {
  Numbering numbering{{}, {}, g};
  TopTools_IndexedMapOfShape solids, solidFaces, faces, edges;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  for (int i = 1; i <= solids.Extent(); ++i) {
    TopExp::MapShapes(solids(i), TopAbs_FACE, solidFaces);
    GProp_GProps props;
    BRepGProp::VolumeProperties(solids(i), props);
    g.solids.push_back({featureAt(model, placement, pieces, Dimension::Solid, vec(props.CentreOfMass())),
                        props.Mass()});
  }
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i) {
    if (solidFaces.Contains(faces(i))) continue;
    TopoDS_Face face = TopoDS::Face(faces(i).Oriented(TopAbs_FORWARD));
    if (BRepAdaptor_Surface(face).GetType() != GeomAbs_Plane)
      throw std::logic_error("a face of the analysis shape outside every solid is not planar");
    auto index = static_cast<std::uint32_t>(g.faces.size());
    g.faces.push_back(describeFace(face, index, model, placement, pieces, numbering));
  }
  refusePlatesOnSolids(solidFaces, model, placement, pieces, g);
  // Free edges: bound no face (a solid's edges all bound its faces).
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  for (int i = 1; i <= edgeFaces.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(i));
    if (!edgeFaces.FindFromIndex(i).IsEmpty() || BRep_Tool::Degenerated(edge)) continue;
    numbering.edge(edge);
  }
  // A beam's mid-line: every free edge, and the edges of plates it runs
  // along (a stiffener on a plate's edge or across its face shares them).
  for (AnalysisGeometry::Edge& e : g.edges) {
    std::uint32_t beam = featureAt(model, placement, pieces, Dimension::Edge, e.curve.pointAt(0.5));
    auto onBeam = [&](double t) {
      const AnalysisPiece& piece = pieceOf(pieces, beam);
      return contains(piece, model.feature(piece.feature).shape(), placement.frame(piece.feature),
                      e.curve.pointAt(t));
    };
    if (beam != kNone && onBeam(0) && onBeam(1)) e.feature = beam;
    if (e.faces.empty() && e.feature == kNone)
      throw std::logic_error("a free edge of the analysis shape lies on no beam");
  }
  TopTools_IndexedMapOfShape solidEdges, solidVertices;
  for (int i = 1; i <= solids.Extent(); ++i) {
    TopExp::MapShapes(solids(i), TopAbs_EDGE, solidEdges);
    TopExp::MapShapes(solids(i), TopAbs_VERTEX, solidVertices);
  }
  for (std::size_t i = 0; i < g.edges.size(); ++i)
    g.edges[i].onSolid = solidEdges.Contains(numbering.edges(static_cast<int>(i) + 1));
  for (std::size_t i = 0; i < g.vertices.size(); ++i)
    g.vertexOnSolid.push_back(solidVertices.Contains(numbering.vertices(static_cast<int>(i) + 1)));
  nameEdgesAndVertices(shape, names, numbering, g);
}

}  // namespace

namespace {

// The named faces of `part`, a shape made of `whole`'s solids, in its own
// face order.
ShapeNames facesOfPart(const TopoDS_Shape& part, const Solid& whole) {
  const std::vector<NamedFace>& named = whole.faces();
  if (named.empty()) return {};
  TopTools_IndexedMapOfShape wholeFaces, partFaces;
  TopExp::MapShapes(whole.impl().shape, TopAbs_FACE, wholeFaces);
  TopExp::MapShapes(part, TopAbs_FACE, partFaces);
  ShapeNames names;
  for (int f = 1; f <= partFaces.Extent(); ++f)
    names.faces.push_back(named.at(wholeFaces.FindIndex(partFaces(f)) - 1));
  return names;
}

}  // namespace

std::optional<Solid> solidsOf(const Solid& analysisShape) {
  const TopoDS_Shape& s = analysisShape.impl().shape;
  if (s.IsNull()) return std::nullopt;
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(s, TopAbs_SOLID, solids);
  if (solids.IsEmpty()) return std::nullopt;
  if (solids.Extent() == 1) return solidOf(solids(1), facesOfPart(solids(1), analysisShape));
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (int i = 1; i <= solids.Extent(); ++i) builder.Add(compound, solids(i));
  return solidOf(compound, facesOfPart(compound, analysisShape));
}

AnalysisGeometryResult describeAnalysisBrep(const Solid& shape, const Model& model,
                                             const Placement& placement,
                                             const std::vector<AnalysisPiece>& pieces) {
  AnalysisGeometryResult result;
  AnalysisGeometry g;
  for (const Feature& feature : model.features) g.featureNames.push_back(feature.name);
  const TopoDS_Shape& s = shape.impl().shape;
  try {
    if (!s.IsNull()) describe(s, model, placement, pieces, shape.impl().names, g);
  } catch (const Standard_Failure& failure) {
    result.error = "the analysis shape could not be described: " + failureText(failure);
    return result;
  } catch (const std::runtime_error& refused) {
    result.error = refused.what();
    return result;
  }
  result.geometry = std::move(g);
  return result;
}

}  // namespace featc::kernel
