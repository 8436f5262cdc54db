// The cellular model (thesis 5.2): space divided into cells, each owned by the
// set of features that cover it, with every face, edge and vertex between
// them. Built from OCCT's General Fuse with history; OCCT types stay in
// cellular_occt.cpp, callers see CellComplex, our own immutable handle.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/analysis_brep.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"

namespace featc::kernel {

enum class Dimension { Vertex = 0, Edge = 1, Face = 2, Cell = 3 };
inline constexpr std::array<Dimension, 4> kDimensions{Dimension::Vertex, Dimension::Edge,
                                                      Dimension::Face, Dimension::Cell};
inline std::size_t index(Dimension d) { return static_cast<std::size_t>(d); }

// Per-dimension tables of entity attributes, indexed by index(Dimension).
template <class T>
using PerDimension = std::array<std::vector<T>, 4>;

// A geometric operation of OCCT failed; the caller names the feature.
struct GeometryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A non-manifold arrangement of solid cells with all their faces, edges and
// vertices, each numbered per dimension from 0. Immutable and cheap to copy.
class CellComplex {
 public:
  struct Impl;  // defined in cellular_occt.cpp
  CellComplex();  // no entities
  explicit CellComplex(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

  std::size_t count(Dimension d) const;
  // Volume of a cell, area of a face, length of an edge; 0 for a vertex.
  double measure(Dimension d, std::size_t i) const;
  Vec3 vertexPoint(std::size_t vertex) const;
  Box3 cellBox(std::size_t cell) const;
  // The cells on either side of a face: one when the other side is outside.
  const std::vector<std::size_t>& cellsOfFace(std::size_t face) const;
  // The faces bounding a cell.
  const std::vector<std::size_t>& facesOfCell(std::size_t cell) const;
  // The faces that meet at an edge (d = Edge) or at a vertex (d = Vertex).
  const std::vector<std::size_t>& facesAround(Dimension d, std::size_t i) const;

 private:
  std::shared_ptr<const Impl> impl_;
};

// One feature's extent placed by `frame`, as a complex of a single cell.
// Throws GeometryError.
CellComplex featureComplex(const Feature& feature, const Frame& frame);

// Where an entity of a General Fuse result came from: entity `entity` (of the
// same dimension) of argument `argument`.
struct EntityOrigin {
  std::uint32_t argument = 0;
  std::uint32_t entity = 0;
};

struct FuseResult {
  CellComplex complex;
  // Per result entity, every argument entity it is (part of). Edges and
  // vertices that only the intersection created have none.
  PerDimension<std::vector<EntityOrigin>> origins;
};

// The General Fuse (BOPAlgo_Builder) of the arguments with its history: every
// cell, face, edge and vertex of every argument split where others meet it,
// coincident pieces merged. Throws GeometryError.
FuseResult generalFuse(const std::vector<CellComplex>& arguments);

struct Extracted {
  CellComplex complex;
  PerDimension<std::size_t> source;  // per entity: its index in the input complex
};

// The sub-complex of `cells` (with their faces, edges and vertices) mapped by
// `map` (new = rotation * old + origin). Throws GeometryError.
Extracted extractCells(const CellComplex& complex, const std::vector<std::size_t>& cells,
                       const Frame& map);

struct TriangleMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct ComplexMesh {
  std::vector<TriangleMesh> faces;         // per face
  std::vector<std::vector<Vec3>> edges;    // per edge: a polyline
};

// A triangulation of every face and a polyline of every edge, with a chord
// tolerance of `relativeDeflection` times the complex's bounding diagonal.
ComplexMesh triangulate(const CellComplex& complex, double relativeDeflection = 2e-3);

// A model's cellular model: the General Fuse of its features' extents.
struct CellularModel {
  CellComplex complex;
  std::vector<std::vector<FeatureId>> owners;  // per cell, in declaration order
  std::vector<Nature> nature;                  // per cell: its last-declared owner's
  // Per vertex, edge and face (index(Dimension) 0..2): part of the model's
  // boundary, i.e. material meets void there. A face is boundary when its two
  // sides (outside is void) differ in nature; an edge or vertex is boundary
  // when a boundary face meets it.
  std::array<std::vector<bool>, 3> boundary;

  // The cells `feature` owns.
  std::vector<std::size_t> cellsOf(FeatureId feature) const;
};

struct CellularResult {
  std::optional<CellularModel> model;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

CellularResult buildCellularModel(const Model& model, const Placement& placement);
// The cellular model of `features` only (ascending ids): exact wherever no
// other feature reaches.
CellularResult buildCellularModel(const Model& model, const Placement& placement,
                                  const std::vector<FeatureId>& features);

}  // namespace featc::kernel
