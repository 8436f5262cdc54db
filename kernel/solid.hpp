// Design-view geometry: features as OpenCASCADE solids and their booleans.
// OCCT types never leave kernel/*.cpp; callers see Solid, a cheap immutable
// handle.
#pragma once

#include <memory>
#include <optional>
#include <string>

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
std::optional<std::string> exportSolid(const Solid& solid, const std::string& path,
                                       ExportFormat format, Units units);

}  // namespace featc::kernel
