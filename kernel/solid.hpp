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

#include "grammar/source.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"

namespace featc::kernel {

class Solid {
 public:
  struct Impl;  // defined in solid_occt.cpp
  explicit Solid(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

  double volume() const;
  double area() const;
  bool isEmpty() const;  // no material left, e.g. everything was cut away

 private:
  std::shared_ptr<const Impl> impl_;
};

struct SolidResult {
  std::optional<Solid> solid;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

// One feature's solid in its placed frame.
SolidResult makeFeatureSolid(const Feature& feature, const Frame& frame);

// The design BRep: booleans in declaration order, so that where features
// overlap the one declared last decides (LANGUAGE.md section 3).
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

// The boundary of a solid as plain data, for the mesher (mesh/ samples it and
// never sees OCCT): a closed, outward-oriented triangulation whose vertices
// are shared between faces, each triangle tagged by its design face; the
// model edges as polylines over those vertices; and the model corners.
struct BoundaryTriangulation {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::uint32_t> triangleFace;              // design face id, 0 .. faceCount-1
  // A model edge where two faces meet (seams and degenerate edges excluded),
  // as point indices in order along it; a closed edge repeats its first point.
  struct Curve {
    std::uint32_t edge = 0;  // design edge id (index among the solid's edges)
    std::vector<std::uint32_t> points;
    bool closed() const { return points.size() > 2 && points.front() == points.back(); }
  };
  std::vector<Curve> curves;
  std::vector<std::uint32_t> corners;  // points at the ends of open curves, each once
  std::uint32_t faceCount = 0;
};

// Triangulates the boundary with OCCT's BRepMesh: `deflection` is the chord
// tolerance in model units, `angularDeflection` in radians. An error message
// when the shape is empty or cannot be triangulated.
struct BoundaryResult {
  std::optional<BoundaryTriangulation> boundary;
  std::string error;
};
BoundaryResult triangulateBoundary(const Solid& solid, double deflection,
                                   double angularDeflection);

}  // namespace featc::kernel
