// The OCCT side of the cellular model: complexes as compounds of solids with
// their sub-shapes numbered, the General Fuse with its history, extraction of
// sub-complexes and triangulation for the writers.
#include "kernel/cellular.hpp"
#include "kernel/occt_util.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Trsf.hxx>

namespace featc::kernel {

struct CellComplex::Impl {
  TopoDS_Compound compound;
  // Per dimension (vertex, edge, face, solid) the entities in index order.
  std::array<TopTools_IndexedMapOfShape, 4> entities;
  // Cell volumes, which every difference sums; face areas and edge lengths
  // are measured when asked for (most are never needed).
  std::vector<double> volumes;
  std::vector<Box3> boxes;  // per cell
  std::vector<std::vector<std::size_t>> cellsOfFace, facesOfCell, facesOfEdge, facesOfVertex;
};

namespace {

constexpr std::array<TopAbs_ShapeEnum, 4> kShapeTypes{TopAbs_VERTEX, TopAbs_EDGE, TopAbs_FACE,
                                                      TopAbs_SOLID};

double measureOf(const TopoDS_Shape& shape, Dimension d) {
  GProp_GProps properties;
  switch (d) {
    case Dimension::Vertex: return 0;
    case Dimension::Edge: BRepGProp::LinearProperties(shape, properties); break;
    case Dimension::Face: BRepGProp::SurfaceProperties(shape, properties); break;
    case Dimension::Cell: BRepGProp::VolumeProperties(shape, properties); break;
  }
  return properties.Mass();
}

Box3 boxOf(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  return Box3{{x0, y0, z0}, {x1, y1, z1}};
}

// For every entity of `entities[of]`, the indices (in `entities[around]`) of
// the entities of type `around` that contain it, without repeats.
std::vector<std::vector<std::size_t>> incidence(const CellComplex::Impl& impl, Dimension of,
                                                Dimension around) {
  TopTools_IndexedDataMapOfShapeListOfShape ancestors;
  TopExp::MapShapesAndAncestors(impl.compound, kShapeTypes[index(of)], kShapeTypes[index(around)],
                                ancestors);
  const auto& entities = impl.entities[index(of)];
  const auto& containers = impl.entities[index(around)];
  std::vector<std::vector<std::size_t>> result(entities.Extent());
  for (int i = 1; i <= entities.Extent(); ++i) {
    const TopTools_ListOfShape* list = ancestors.Seek(entities(i));
    if (list == nullptr) continue;
    auto& out = result[i - 1];
    for (const TopoDS_Shape& container : *list) {
      int j = containers.FindIndex(container);
      if (j > 0 && std::find(out.begin(), out.end(), std::size_t(j - 1)) == out.end())
        out.push_back(j - 1);
    }
    std::sort(out.begin(), out.end());
  }
  return result;
}

// The faces of each cell: the inverse of cellsOfFace.
std::vector<std::vector<std::size_t>> facesOfCells(const CellComplex::Impl& impl) {
  std::vector<std::vector<std::size_t>> result(impl.entities[index(Dimension::Cell)].Extent());
  for (std::size_t f = 0; f < impl.cellsOfFace.size(); ++f)
    for (std::size_t c : impl.cellsOfFace[f]) result[c].push_back(f);
  return result;
}

void fillAdjacency(CellComplex::Impl& impl) {
  impl.cellsOfFace = incidence(impl, Dimension::Face, Dimension::Cell);
  impl.facesOfEdge = incidence(impl, Dimension::Edge, Dimension::Face);
  impl.facesOfVertex = incidence(impl, Dimension::Vertex, Dimension::Face);
  impl.facesOfCell = facesOfCells(impl);
  const auto& cells = impl.entities[index(Dimension::Cell)];
  impl.boxes.clear();
  for (int i = 1; i <= cells.Extent(); ++i) impl.boxes.push_back(boxOf(cells(i)));
}

// A complex whose entities are those of `compound`, its cells measured afresh.
CellComplex complexOf(const TopoDS_Compound& compound) {
  auto impl = std::make_shared<CellComplex::Impl>();
  impl->compound = compound;
  for (Dimension d : kDimensions)
    TopExp::MapShapes(compound, kShapeTypes[index(d)], impl->entities[index(d)]);
  const auto& cells = impl->entities[index(Dimension::Cell)];
  for (int i = 1; i <= cells.Extent(); ++i)
    impl->volumes.push_back(measureOf(cells(i), Dimension::Cell));
  fillAdjacency(*impl);
  return CellComplex(std::move(impl));
}

TopoDS_Compound compoundOf(const std::vector<TopoDS_Shape>& shapes) {
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const auto& shape : shapes) builder.Add(compound, shape);
  return compound;
}

// What an argument's entity became in the result: its images, or itself
// when the fuse left it whole.
TopTools_ListOfShape imagesOf(BRepAlgoAPI_BuilderAlgo& builder, const TopoDS_Shape& shape) {
  const TopTools_ListOfShape& modified = builder.Modified(shape);
  if (!modified.IsEmpty()) return modified;
  TopTools_ListOfShape self;
  self.Append(shape);
  return self;
}

std::string errorsOf(const BRepAlgoAPI_BuilderAlgo& builder) {
  std::ostringstream report;
  builder.DumpErrors(report);
  std::string text = report.str();
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text.empty() ? "OCCT gave no reason" : text;
}

Vec3 toVec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

TriangleMesh faceMesh(const TopoDS_Face& face) {
  TriangleMesh mesh;
  TopLoc_Location location;
  Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
  if (triangulation.IsNull()) return mesh;
  for (int i = 1; i <= triangulation->NbNodes(); ++i)
    mesh.points.push_back(toVec(triangulation->Node(i).Transformed(location.Transformation())));
  for (int i = 1; i <= triangulation->NbTriangles(); ++i) {
    int a, b, c;
    triangulation->Triangle(i).Get(a, b, c);
    mesh.triangles.push_back({std::uint32_t(a - 1), std::uint32_t(b - 1), std::uint32_t(c - 1)});
  }
  return mesh;
}

// Straight edges need their ends only; curved ones are sampled evenly.
std::vector<Vec3> edgePolyline(const TopoDS_Edge& edge) {
  constexpr int kCurveSegments = 32;
  if (BRep_Tool::Degenerated(edge)) return {};
  BRepAdaptor_Curve curve(edge);
  int segments = curve.GetType() == GeomAbs_Line ? 1 : kCurveSegments;
  std::vector<Vec3> points;
  double first = curve.FirstParameter(), last = curve.LastParameter();
  for (int i = 0; i <= segments; ++i)
    points.push_back(toVec(curve.Value(first + (last - first) * i / segments)));
  return points;
}

// The fuse of at most one argument with cells: that argument, each entity its own origin.
FuseResult unfused(const std::vector<CellComplex>& arguments, const std::vector<std::size_t>& solid) {
  if (solid.empty()) return FuseResult{complexOf(compoundOf({})), {}};
  auto argument = static_cast<std::uint32_t>(solid[0]);
  FuseResult result{arguments[argument], {}};
  for (Dimension d : kDimensions)
    for (std::uint32_t i = 0; i < result.complex.count(d); ++i)
      result.origins[index(d)].push_back({EntityOrigin{argument, i}});
  return result;
}

}  // namespace

CellComplex::CellComplex() : CellComplex(complexOf(compoundOf({}))) {}

std::size_t CellComplex::count(Dimension d) const {
  return static_cast<std::size_t>(impl_->entities[index(d)].Extent());
}

double CellComplex::measure(Dimension d, std::size_t i) const {
  if (i >= count(d)) throw std::out_of_range("measure: no such entity");
  if (d == Dimension::Cell) return impl_->volumes[i];
  try {
    return measureOf(impl_->entities[index(d)](static_cast<int>(i) + 1), d);
  } catch (const Standard_Failure& failure) {
    throw GeometryError(failureText(failure));
  }
}

Vec3 CellComplex::vertexPoint(std::size_t vertex) const {
  const auto& vertices = impl_->entities[index(Dimension::Vertex)];
  if (vertex >= static_cast<std::size_t>(vertices.Extent()))
    throw std::out_of_range("vertexPoint: no vertex " + std::to_string(vertex));
  return toVec(BRep_Tool::Pnt(TopoDS::Vertex(vertices(static_cast<int>(vertex) + 1))));
}

Box3 CellComplex::cellBox(std::size_t cell) const { return impl_->boxes.at(cell); }

const std::vector<std::size_t>& CellComplex::cellsOfFace(std::size_t face) const {
  return impl_->cellsOfFace.at(face);
}

const std::vector<std::size_t>& CellComplex::facesOfCell(std::size_t cell) const {
  return impl_->facesOfCell.at(cell);
}

const std::vector<std::size_t>& CellComplex::facesAround(Dimension d, std::size_t i) const {
  if (d == Dimension::Edge) return impl_->facesOfEdge.at(i);
  if (d == Dimension::Vertex) return impl_->facesOfVertex.at(i);
  throw std::invalid_argument("facesAround: only edges and vertices have faces around them");
}

CellComplex featureComplex(const Feature& feature, const Frame& frame) {
  try {
    TopoDS_Shape local;
    if (feature.shape() == Shape::Box) {
      auto [width, length, height] = feature.extent();
      local = BRepPrimAPI_MakeBox(width, length, height).Solid();
    } else {
      local = BRepPrimAPI_MakeCylinder(feature.arg("radius"), feature.arg("height")).Solid();
    }
    return complexOf(compoundOf({local.Moved(TopLoc_Location(toTrsf(frame)))}));
  } catch (const Standard_Failure& failure) {
    throw GeometryError(failureText(failure));
  }
}

FuseResult generalFuse(const std::vector<CellComplex>& arguments) {
  std::vector<std::size_t> solid;  // the arguments with cells
  for (std::size_t a = 0; a < arguments.size(); ++a)
    if (arguments[a].count(Dimension::Cell) > 0) solid.push_back(a);
  // OCCT refuses to fuse fewer than two shapes; one is its own fuse.
  if (solid.size() < 2) return unfused(arguments, solid);
  try {
    TopTools_ListOfShape shapes;
    for (std::size_t a : solid) shapes.Append(arguments[a].impl().compound);
    BRepAlgoAPI_BuilderAlgo builder;
    builder.SetArguments(shapes);
    // The arguments are shared immutable complexes: OCCT must not touch them.
    builder.SetNonDestructive(true);
    builder.SetRunParallel(false);
    builder.Build();
    if (!builder.IsDone() || builder.HasErrors()) throw GeometryError(errorsOf(builder));

    TopoDS_Compound compound = compoundOf({builder.Shape()});
    FuseResult result{complexOf(compound), {}};
    const auto& fused = result.complex.impl();
    for (Dimension d : kDimensions) {
      auto& origins = result.origins[index(d)];
      origins.resize(fused.entities[index(d)].Extent());
      for (std::size_t a = 0; a < arguments.size(); ++a) {
        const auto& entities = arguments[a].impl().entities[index(d)];
        for (int i = 1; i <= entities.Extent(); ++i)
          for (const TopoDS_Shape& image : imagesOf(builder, entities(i))) {
            int j = fused.entities[index(d)].FindIndex(image);
            if (j > 0)
              origins[j - 1].push_back({std::uint32_t(a), std::uint32_t(i - 1)});
          }
      }
    }
    return result;
  } catch (const Standard_Failure& failure) {
    throw GeometryError(failureText(failure));
  }
}

Extracted extractCells(const CellComplex& complex, const std::vector<std::size_t>& cells,
                       const Frame& map) {
  try {
    const auto& input = complex.impl();
    std::vector<TopoDS_Shape> solids;
    for (std::size_t c : cells)
      solids.push_back(input.entities[index(Dimension::Cell)](static_cast<int>(c) + 1));
    TopoDS_Compound unmoved = compoundOf(solids);
    TopLoc_Location location(toTrsf(map));

    auto impl = std::make_shared<CellComplex::Impl>();
    impl->compound = TopoDS::Compound(unmoved.Moved(location));
    Extracted result;
    for (Dimension d : kDimensions) {
      TopTools_IndexedMapOfShape subset;
      TopExp::MapShapes(unmoved, kShapeTypes[index(d)], subset);
      for (int i = 1; i <= subset.Extent(); ++i) {
        // The moved entity is found in the moved compound under the same
        // composed location; rigid motions keep volumes.
        impl->entities[index(d)].Add(subset(i).Moved(location));
        int source = input.entities[index(d)].FindIndex(subset(i)) - 1;
        result.source[index(d)].push_back(static_cast<std::size_t>(source));
        if (d == Dimension::Cell) impl->volumes.push_back(input.volumes[source]);
      }
    }
    fillAdjacency(*impl);
    result.complex = CellComplex(std::move(impl));
    return result;
  } catch (const Standard_Failure& failure) {
    throw GeometryError(failureText(failure));
  }
}

ComplexMesh triangulate(const CellComplex& complex, double relativeDeflection) {
  try {
    const auto& impl = complex.impl();
    ComplexMesh mesh;
    if (impl.entities[index(Dimension::Face)].IsEmpty()) return mesh;
    // Meshing attaches triangulations to the shapes; complexes are shared and
    // immutable, so a copy is meshed.
    BRepBuilderAPI_Copy copy(impl.compound);
    Bnd_Box box;
    BRepBndLib::Add(copy.Shape(), box);
    BRepMesh_IncrementalMesh mesher(copy.Shape(), relativeDeflection * std::sqrt(box.SquareExtent()),
                                    false, 0.5);
    const auto& faces = impl.entities[index(Dimension::Face)];
    for (int i = 1; i <= faces.Extent(); ++i)
      mesh.faces.push_back(faceMesh(TopoDS::Face(copy.ModifiedShape(faces(i)))));
    const auto& edges = impl.entities[index(Dimension::Edge)];
    for (int i = 1; i <= edges.Extent(); ++i) mesh.edges.push_back(edgePolyline(TopoDS::Edge(edges(i))));
    return mesh;
  } catch (const Standard_Failure& failure) {
    throw GeometryError(failureText(failure));
  }
}

}  // namespace featc::kernel
