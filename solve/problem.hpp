// A structural problem as the CalculiX hand-off needs it, in plain values:
// per feature (part) what its elements must be and its section, the
// materials, and the supports and loads of LANGUAGE.md 5.4 on the regions
// of the entities they name. session/ builds it from an evaluated script;
// solve/ never sees the model.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/geometry.hpp"

namespace featc::solve {

// What a feature is in the analysis view.
enum class PartKind { Solid, Plate, Beam, Omitted };
std::string_view toString(PartKind kind);  // "solid", "plate", "beam", "omitted"

struct Part {
  std::string name;
  SourceRange nameRange;            // where errors about it point
  PartKind kind = PartKind::Solid;
  bool additive = true;             // subtractive features (holes, slots) carry nothing
  int axis = 2;                     // a plate's dropped local axis; a beam's local axis
  bool round = false;               // a cylinder: a beam's section is CIRC
  std::array<double, 3> extent{};   // design extent along the local axes
  Frame frame;                      // its placement
  std::optional<std::size_t> material;  // index into Problem::materials
};

struct Material {
  std::string name;
  double youngsModulus = 0;       // E, in the script's force per area
  double poissonsRatio = 0;       // nu
  std::optional<double> density;  // mass per volume, when given
};

// What a named entity is in the analysis view, which decides which mesh
// facets lie on it.
enum class EntityRole { Face, MidSurface, Edge, EndPoint, Axis };
std::string_view toString(EntityRole role);  // "face", "mid-surface", ...

// Where an entity lies, in its feature's local frame: a box (flat along the
// entity's axis), for a cylinder's faces within a radius of the axis, for
// its side at that radius.
struct EntityRegion {
  Box3 box;
  std::optional<double> radius;  // cylinders' faces: x² + y² <= radius²
  bool onRadius = false;         // a cylinder's side: x² + y² = radius²
  Frame frame;

  bool contains(const Vec3& world, double tolerance) const;
};

struct Entity {
  std::uint32_t part = 0;
  std::string name;  // as the script names it: "base.top"
  EntityRole role = EntityRole::Face;
  EntityRegion region;
  bool positiveSide = false;  // right, back or top: a shell's pressure pushes against its normal
};

struct Support {  // fix F.ENTITY: every displacement (and rotation) held
  Entity at;
  SourceRange range;
};

struct Load {
  enum class Kind { Pressure, Force };
  Kind kind = Kind::Pressure;
  Entity at;
  double pressure = 0;   // force per area, along the inward normal
  Vec3 force{0, 0, 0};   // total force, spread over the entity
  SourceRange range;
};

struct Problem {
  std::string title;   // what the deck is of: "the analysis view of bed.feat"
  std::string units;   // the script's length unit, "mm"
  SourceRange anchor;  // where an error about the whole model points (its analysis block)
  std::vector<Part> parts;  // indexed by the mesh's feature numbers
  std::vector<Material> materials;
  std::vector<Support> supports;
  std::vector<Load> loads;
};

// What a static solve of `problem` lacks, as errors: a material for each
// part that carries load (one error at the analysis block when none has
// one), a support, a load. Known before any meshing.
Diagnostics missingForSolve(const Problem& problem);

}  // namespace featc::solve
