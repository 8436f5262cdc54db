// The analysis view's BRep (kernel/analysis_brep.hpp): solids, mid-surface
// faces and mid-line edges built in their features' frames, cut by the holes
// and slots declared after them, then made to share their junctions by one
// General Fuse.
#include "kernel/analysis_brep.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Standard_Failure.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <gp.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pnt.hxx>

#include "kernel/face_history.hpp"
#include "kernel/occt_util.hpp"

namespace featc::kernel {
namespace {

gp_Pnt point(const Vec3& p) { return gp_Pnt(p[0], p[1], p[2]); }

// The local axes along which the box is flat (min == max), in order.
std::vector<int> collapsedAxes(const Box3& box) {
  std::vector<int> axes;
  for (int axis = 0; axis < 3; ++axis)
    if (box.min[axis] == box.max[axis]) axes.push_back(axis);
  return axes;
}

TopoDS_Shape localSolid(Shape shape, const Box3& local) {
  if (shape == Shape::Box) return BRepPrimAPI_MakeBox(point(local.min), point(local.max)).Solid();
  gp_Ax2 axis(gp_Pnt(0, 0, local.min[2]), gp::DZ());
  return BRepPrimAPI_MakeCylinder(axis, local.max[0], local.max[2] - local.min[2]).Solid();
}

// The box's extent in the plane where it is flat along `flat`.
TopoDS_Shape localRectangle(const Box3& local, int flat) {
  int u = (flat + 1) % 3, v = (flat + 2) % 3;
  auto corner = [&](bool uMax, bool vMax) {
    Vec3 p = local.min;
    p[u] = uMax ? local.max[u] : local.min[u];
    p[v] = vMax ? local.max[v] : local.min[v];
    return point(p);
  };
  BRepBuilderAPI_MakePolygon outline(corner(false, false), corner(true, false),
                                     corner(true, true), corner(false, true), true);
  return BRepBuilderAPI_MakeFace(outline.Wire(), true).Face();
}

TopoDS_Shape localDisc(const Box3& local) {
  gp_Circ rim(gp_Ax2(gp_Pnt(0, 0, local.min[2]), gp::DZ()), local.max[0]);
  BRepBuilderAPI_MakeWire wire(BRepBuilderAPI_MakeEdge(rim).Edge());
  return BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
}

// The piece in its feature's local frame. Throws std::invalid_argument for a
// description that does not match its dimension, Standard_Failure when OCCT
// cannot build it.
TopoDS_Shape localPiece(const Feature& feature, const AnalysisPiece& piece) {
  std::vector<int> flat = collapsedAxes(piece.local);
  if (feature.nature() == Nature::Subtractive && piece.dimension != AnalysisPiece::Dimension::Solid)
    throw std::invalid_argument("a hole or slot stays a solid in the analysis view");
  switch (piece.dimension) {
    case AnalysisPiece::Dimension::Solid:
      if (!flat.empty()) throw std::invalid_argument("its analysis solid is flat");
      return localSolid(feature.shape(), piece.local);
    case AnalysisPiece::Dimension::Face:
      if (flat.size() != 1)
        throw std::invalid_argument("its analysis face is not flat along exactly one axis");
      if (feature.shape() == Shape::Box) return localRectangle(piece.local, flat[0]);
      if (flat[0] != 2) throw std::invalid_argument("its analysis disc is not flat along its axis");
      return localDisc(piece.local);
    case AnalysisPiece::Dimension::Edge:
      if (flat.size() != 2)
        throw std::invalid_argument("its analysis edge does not run along exactly one axis");
      return BRepBuilderAPI_MakeEdge(point(piece.local.min), point(piece.local.max)).Edge();
  }
  throw std::invalid_argument("unknown analysis dimension");
}

// One General Fuse of all the pieces: where they meet, faces are split and
// the pieces share the junction's edges and vertices.
std::optional<TopoDS_Shape> fusedAtJunctions(const std::vector<TopoDS_Shape>& pieces,
                                             std::string& failure, Handle(BRepTools_History)& history) {
  try {
    TopTools_ListOfShape arguments;
    for (const TopoDS_Shape& piece : pieces) arguments.Append(piece);
    BRepAlgoAPI_BuilderAlgo fuse;
    fuse.SetArguments(arguments);
    fuse.Build();
    return booleanResult(fuse, failure, &history);
  } catch (const Standard_Failure& error) {
    failure = failureText(error);
  } catch (const std::exception& error) {
    failure = error.what();
  }
  return std::nullopt;
}

Vec3 toLocal(const Frame& frame, const gp_Pnt& world) { return frame.toLocal({world.X(), world.Y(), world.Z()}); }

// Which side of `local` (along an axis it is not flat along) a local point
// lies on, if any.
std::optional<std::string> sideAt(const Box3& local, const Vec3& point) {
  for (int axis = 0; axis < 3; ++axis) {
    if (local.min[axis] == local.max[axis]) continue;
    double tolerance = 1e-7 * (local.max[axis] - local.min[axis]);
    if (std::abs(point[axis] - local.min[axis]) <= tolerance) return std::string(entityName(faceAlong(axis, false)));
    if (std::abs(point[axis] - local.max[axis]) <= tolerance) return std::string(entityName(faceAlong(axis, true)));
  }
  return std::nullopt;
}

// A plate's edges are named after the faces of the feature they stand for
// (a plate flat along z: its left, right, front and back; a disc's rim its
// side), a beam's end points after its end faces (bottom and top for a beam
// along z).
void nameEdgesAndEnds(const AnalysisPiece& piece, const Feature& feature, const Frame& frame,
                      const TopoDS_Shape& shape, FaceHistory& names) {
  if (piece.dimension == AnalysisPiece::Dimension::Face) {
    for (TopExp_Explorer edges(shape, TopAbs_EDGE); edges.More(); edges.Next()) {
      if (feature.shape() == Shape::Cylinder) {
        names.addEntity(piece.feature, "side", edges.Current());
        continue;
      }
      GProp_GProps props;
      BRepGProp::LinearProperties(edges.Current(), props);
      if (auto side = sideAt(piece.local, toLocal(frame, props.CentreOfMass())))
        names.addEntity(piece.feature, *side, edges.Current());
    }
  } else if (piece.dimension == AnalysisPiece::Dimension::Edge) {
    for (TopExp_Explorer vertices(shape, TopAbs_VERTEX); vertices.More(); vertices.Next())
      if (auto side = sideAt(piece.local, toLocal(frame, BRep_Tool::Pnt(TopoDS::Vertex(vertices.Current())))))
        names.addEntity(piece.feature, *side, vertices.Current());
  }
}

// Every name the history gives the sub-shapes of `shape`.
ShapeNames namesOf(const TopoDS_Shape& shape, const FaceHistory& names, const Model& model) {
  return {names.namedFaces(shape, model), names.edgeNames(shape, model), names.vertexNames(shape, model)};
}

std::size_t countOf(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return static_cast<std::size_t>(map.Extent());
}

}  // namespace

SolidResult buildAnalysisBrep(const Model& model, const Placement& placement,
                               const std::vector<AnalysisPiece>& pieces) {
  for (const AnalysisPiece& piece : pieces)
    if (piece.feature.v >= model.features.size() || piece.feature.v >= placement.frames.size())
      throw std::invalid_argument("buildAnalysisBrep: a piece names feature " +
                                  std::to_string(piece.feature.v) + " of " +
                                  std::to_string(model.features.size()));
  SolidResult result;
  std::vector<TopoDS_Shape> shapes;
  for (const AnalysisPiece& piece : pieces) {
    const Feature& feature = model.feature(piece.feature);
    auto shape = placedShape(feature, placement.frame(piece.feature),
                             [&] { return localPiece(feature, piece); }, result.diagnostics);
    shapes.push_back(shape ? *shape : TopoDS_Shape());
  }
  if (result.diagnostics.hasErrors()) return result;

  // The solids' faces are named as the design's are (kernel/face_history),
  // through the cuts and the fuse below; plates and beams have no faces of a
  // solid to name.
  FaceHistory names;
  auto name = [&](std::size_t i) {
    const Frame& frame = placement.frame(pieces[i].feature);
    if (pieces[i].dimension == AnalysisPiece::Dimension::Solid)
      names.addFeature(pieces[i].feature, frame, shapes[i]);
    else
      nameEdgesAndEnds(pieces[i], model.feature(pieces[i].feature), frame, shapes[i], names);
  };
  // Additive pieces so far, each with what later holes and slots cut away.
  std::vector<TopoDS_Shape> kept;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Feature& feature = model.feature(pieces[i].feature);
    if (feature.nature() == Nature::Additive) {
      name(i);
      kept.push_back(shapes[i]);
      continue;
    }
    for (TopoDS_Shape& piece : kept) {
      name(i);  // each cut takes the hole's own faces: the last one's history moved them
      std::string failure;
      Handle(BRepTools_History) history;
      auto rest = booleanOf(piece, shapes[i], /*fuse=*/false, failure, &history);
      if (!rest) {
        result.diagnostics.error("geometry", feature.nameRange,
                                 "feature '" + feature.name + "' could not cut the features " +
                                     "declared before it in the analysis view: " + failure);
        return result;
      }
      names.follow(history);
      piece = *rest;
    }
  }
  // Pieces cut away entirely are left out: the fuse has nothing to share with them.
  std::vector<TopoDS_Shape> remaining;
  for (const TopoDS_Shape& piece : kept)
    if (hasGeometry(piece)) remaining.push_back(piece);
  if (remaining.empty()) {
    result.solid = solidOf(TopoDS_Shape());
    return result;
  }
  // A single piece has nothing to share (and the fuse refuses one argument).
  if (remaining.size() == 1) {
    result.solid = solidOf(remaining.front(), namesOf(remaining.front(), names, model));
    return result;
  }

  std::string failure;
  Handle(BRepTools_History) history;
  auto fused = fusedAtJunctions(remaining, failure, history);
  if (!fused) {
    // The fuse fails for the pieces together, not for one of them: the error
    // is reported at the root, which stands for the whole model.
    const Feature& root = model.features.front();
    result.diagnostics.error("geometry", root.nameRange,
                             "the analysis view's features could not be joined at their "
                             "junctions: " + failure);
    return result;
  }
  names.follow(history);
  result.solid = solidOf(*fused, namesOf(*fused, names, model));
  return result;
}

ShapeCounts countTopology(const Solid& shape) {
  const TopoDS_Shape& s = shape.impl().shape;
  if (s.IsNull()) return {};
  ShapeCounts counts;
  counts.solids = countOf(s, TopAbs_SOLID);
  counts.faces = countOf(s, TopAbs_FACE);
  counts.edges = countOf(s, TopAbs_EDGE);
  counts.vertices = countOf(s, TopAbs_VERTEX);
  // Unique ancestors: a cylinder's seam edge lies twice in the same face.
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(s, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  for (int e = 1; e <= edgeFaces.Extent(); ++e)
    if (edgeFaces.FindFromIndex(e).Extent() >= 2) ++counts.edgesSharedByFaces;
  return counts;
}

}  // namespace featc::kernel
