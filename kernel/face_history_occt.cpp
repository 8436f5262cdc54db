#include "kernel/face_history.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepGProp_Face.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

namespace featc::kernel {

namespace {

// The outward normal at the middle of the face's parameter range.
gp_Vec outwardNormal(const TopoDS_Face& face) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  gp_Pnt point;
  gp_Vec normal;
  BRepGProp_Face(face).Normal((u0 + u1) / 2, (v0 + v1) / 2, point, normal);
  return normal;
}

// A planar face of a block or a cylinder is the entity its outward normal
// names in the feature's local frame (LANGUAGE.md section 3); any other face
// is a cylinder's lateral face.
std::string entityOf(const TopoDS_Face& face, const Frame& frame) {
  if (BRepAdaptor_Surface(face).GetType() != GeomAbs_Plane) return "side";
  gp_Vec n = outwardNormal(face);
  Vec3 local{0, 0, 0};  // the rotation transposed takes world to local
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) local[i] += frame.rotation[j][i] * n.Coord(j + 1);
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(local[i]) > std::abs(local[axis])) axis = i;
  return std::string(entityName(faceAlong(axis, local[axis] > 0)));
}

// A face's area or an edge's length, and its centroid.
struct Measured {
  double size;
  gp_Pnt centroid;
};

Measured measure(const TopoDS_Shape& faceOrEdge) {
  GProp_GProps properties;
  if (faceOrEdge.ShapeType() == TopAbs_FACE) BRepGProp::SurfaceProperties(faceOrEdge, properties);
  else BRepGProp::LinearProperties(faceOrEdge, properties);
  return {properties.Mass(), properties.CentreOfMass()};
}

// Descending size; ties (within a millionth) by centroid, x then y then z.
bool numberedBefore(const Measured& a, const Measured& b) {
  double tolerance = 1e-6 * std::max(a.size, b.size);
  if (std::abs(a.size - b.size) > tolerance) return a.size > b.size;
  for (int i = 1; i <= 3; ++i)
    if (std::abs(a.centroid.Coord(i) - b.centroid.Coord(i)) > 1e-9)
      return a.centroid.Coord(i) < b.centroid.Coord(i);
  return false;
}

std::string nameOf(const FaceOrigin& origin, const Model& model) {
  return model.features[origin.feature].name + "." + origin.entity;
}

// Gives `add(index, name, origin)` each origin's name on each shape it is
// on (`shapesOf`: their indices into `measured`), `#k` numbering the parts
// by numberedBefore where it is on several.
template <class Add>
void nameParts(std::map<FaceOrigin, std::vector<std::size_t>>& shapesOf, const std::vector<Measured>& measured,
               const Model& model, Add add) {
  for (auto& [origin, list] : shapesOf) {
    std::sort(list.begin(), list.end(),
              [&](std::size_t a, std::size_t b) { return numberedBefore(measured[a], measured[b]); });
    std::string name = nameOf(origin, model);
    for (std::size_t part = 0; part < list.size(); ++part)
      add(list[part], list.size() == 1 ? name : name + "#" + std::to_string(part + 1), origin);
  }
}

}  // namespace

void FaceHistory::addOrigins(OriginMap& map, const TopoDS_Shape& face, const std::vector<FaceOrigin>& origins) {
  if (!map.IsBound(face)) map.Bind(face, {});
  std::vector<FaceOrigin>& list = map.ChangeFind(face);
  list.insert(list.end(), origins.begin(), origins.end());
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
}

void FaceHistory::addFeature(FeatureId id, const Frame& frame, const TopoDS_Shape& shape) {
  for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
    const TopoDS_Face& face = TopoDS::Face(faces.Current());
    addOrigins(origins_, face, {{id.v, entityOf(face, frame)}});
  }
}

void FaceHistory::addEntity(FeatureId id, const std::string& entity, const TopoDS_Shape& edgeOrVertex) {
  addOrigins(origins_, edgeOrVertex, {{id.v, entity}});
}

void FaceHistory::follow(const Handle(BRepTools_History) & history) {
  if (history.IsNull()) return;
  OriginMap next;
  for (OriginMap::Iterator it(origins_); it.More(); it.Next()) {
    const TopoDS_Shape& shape = it.Key();
    if (shape.ShapeType() == TopAbs_FACE)
      for (TopTools_ListOfShape::Iterator image(history->Generated(shape)); image.More(); image.Next())
        if (image.Value().ShapeType() == TopAbs_EDGE) addOrigins(next, image.Value(), it.Value());
    if (history->IsRemoved(shape)) continue;
    const TopTools_ListOfShape& images = history->Modified(shape);
    if (images.IsEmpty()) {
      addOrigins(next, shape, it.Value());
      continue;
    }
    for (TopTools_ListOfShape::Iterator image(images); image.More(); image.Next())
      if (image.Value().ShapeType() == shape.ShapeType()) addOrigins(next, image.Value(), it.Value());
  }
  origins_ = std::move(next);
}

std::vector<std::vector<std::string>> FaceHistory::edgeNames(const TopoDS_Shape& shape, const Model& model) const {
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  std::vector<std::vector<std::string>> names(edges.Extent());
  std::vector<Measured> measured;
  std::map<FaceOrigin, std::vector<std::size_t>> edgesOf;  // each origin's edges, to number parts
  for (int e = 1; e <= edges.Extent(); ++e) {
    measured.push_back(measure(edges(e)));
    if (const std::vector<FaceOrigin>* origins = origins_.Seek(edges(e)))
      for (const FaceOrigin& o : *origins) edgesOf[o].push_back(e - 1);
  }
  nameParts(edgesOf, measured, model,
            [&](std::size_t e, const std::string& name, const FaceOrigin&) { names[e].push_back(name); });
  return names;
}

std::vector<std::vector<std::string>> FaceHistory::vertexNames(const TopoDS_Shape& shape, const Model& model) const {
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  std::vector<std::vector<std::string>> names(vertices.Extent());
  for (int v = 1; v <= vertices.Extent(); ++v)
    if (const std::vector<FaceOrigin>* origins = origins_.Seek(vertices(v)))
      for (const FaceOrigin& o : *origins) names[v - 1].push_back(nameOf(o, model));
  return names;
}

std::vector<NamedFace> FaceHistory::namedFaces(const TopoDS_Shape& shape, const Model& model) const {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  std::vector<NamedFace> named(faces.Extent());
  std::vector<Measured> measured;
  std::map<FaceOrigin, std::vector<std::size_t>> facesOf;  // each origin's faces, to number parts
  for (int f = 1; f <= faces.Extent(); ++f) {
    const TopoDS_Face& face = TopoDS::Face(faces(f));
    measured.push_back(measure(face));
    NamedFace& n = named[f - 1];
    n.area = measured.back().size;
    n.centroid = {measured.back().centroid.X(), measured.back().centroid.Y(), measured.back().centroid.Z()};
    if (BRepAdaptor_Surface(face).GetType() == GeomAbs_Plane) {
      gp_Vec v = outwardNormal(face).Normalized();
      n.normal = Vec3{v.X(), v.Y(), v.Z()};
    }
    if (const std::vector<FaceOrigin>* origins = origins_.Seek(face))
      for (const FaceOrigin& o : *origins) facesOf[o].push_back(f - 1);
  }
  nameParts(facesOf, measured, model, [&](std::size_t f, const std::string& name, const FaceOrigin& origin) {
    named[f].names.push_back(name);
    named[f].features.push_back(FeatureId{origin.feature});
  });
  return named;
}

}  // namespace featc::kernel
