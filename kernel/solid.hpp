// Design-view geometry: features as OpenCASCADE solids and their booleans.
// OCCT types never leave kernel/*.cpp; callers see Solid, a cheap immutable
// handle.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/boundary.hpp"
#include "base/diagnostics.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"

namespace featc::kernel {

// A face of the design BRep and the feature entities it comes from, followed
// through every boolean and the same-domain merge by OCCT's history of each
// operation (not by geometry). A name is `feature.entity` as the script
// writes it (`rail_r.right`; a cylinder's lateral face is `side`), with
// `#k` where one entity became several faces: parts numbered by descending
// area, ties by centroid, so that a script always numbers them alike. Faces
// that coincide (two coplanar faces merged into one) carry both names.
struct NamedFace {
  std::vector<std::string> names;
  std::vector<FeatureId> features;  // the feature of each name
  double area = 0;
  Vec3 centroid{0, 0, 0};
  std::optional<Vec3> normal;  // outward, where the face is planar
};

// An edge or a vertex of the analysis BRep that carries names: a plate's
// edge after the face it stands for (`head.bottom`, `head.left#2` where a
// junction split it), a beam's end point after its end face (`leg1.bottom`).
struct NamedEdge {
  std::vector<std::string> names;
  double length = 0;
  Vec3 start{0, 0, 0}, end{0, 0, 0};  // a closed edge (a disc's rim) starts where it ends
};
struct NamedPoint {
  std::vector<std::string> names;
  Vec3 point{0, 0, 0};
};

class Solid {
 public:
  struct Impl;  // defined in solid_occt.cpp
  explicit Solid(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

  double volume() const;
  double area() const;
  bool isEmpty() const;  // no material left, e.g. everything was cut away
  // The named faces of a design solid or of the analysis BRep (and of its
  // solids, solidsOf), in the order of the boundary's face ids
  // (triangulateBoundary); empty for other shapes. A plate's mid-surface
  // has no names here.
  const std::vector<NamedFace>& faces() const;
  // The analysis BRep's named edges and vertices; empty for other shapes.
  std::vector<NamedEdge> namedEdges() const;
  std::vector<NamedPoint> namedPoints() const;

 private:
  std::shared_ptr<const Impl> impl_;
};

struct SolidResult {
  std::optional<Solid> solid;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

// One feature's solid in its placed frame.
SolidResult makeFeatureSolid(const Feature& feature, const Frame& frame);

// The design BRep: where features overlap the one declared last decides
// (LANGUAGE.md section 3). Its faces are in the order of their names, feature
// by feature (each solid's, solids by their first face), whatever the
// booleans that made it.
SolidResult buildDesignSolid(const Model& model, const Placement& placement);

enum class ExportFormat { Step, Stl, Brep };
// The format a path asks for by its extension (.step/.stp, .stl, .brep).
std::optional<ExportFormat> exportFormatFor(const std::string& path);

// Writes through a temporary file renamed into place; an error message on
// failure. `units` are the model's: STEP files declare them, so that another
// CAD tool reads a centimetre model as centimetres.
struct ImportResult {
  std::optional<Solid> solid;
  std::string error;  // when there is no solid: why, naming the path
};

// Reads a STEP (.step/.stp, non-manifold topology kept) or BREP file, e.g.
// to check what another tool will see of an export.
ImportResult importSolid(const std::string& path);

std::optional<std::string> exportSolid(const Solid& solid, const std::string& path,
                                       ExportFormat format, Units units);

// Triangulates the boundary with OCCT's BRepMesh: `deflection` is the chord
// tolerance in model units, `angularDeflection` in radians. An error message
// when the shape is empty or cannot be triangulated.
BoundaryResult triangulateBoundary(const Solid& solid, double deflection,
                                   double angularDeflection);

}  // namespace featc::kernel
