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

// Triangulates the boundary with OCCT's BRepMesh: `deflection` is the chord
// tolerance in model units, `angularDeflection` in radians. An error message
// when the shape is empty or cannot be triangulated.
BoundaryResult triangulateBoundary(const Solid& solid, double deflection,
                                   double angularDeflection);

}  // namespace featc::kernel
