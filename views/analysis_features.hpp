// The analysis features of LANGUAGE.md 5.4 — materials, supports and loads —
// resolved against the entities of the analysis view: what each named
// entity has become (a face, a plate's mid-surface or edge, a beam's end
// point or axis), and whether it can carry what is put on it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "views/analysis_view.hpp"

namespace featc::views {

struct Material {
  std::string name;
  double youngsModulus = 0;        // E, in the script's force per area
  double poissonsRatio = 0;        // nu
  std::optional<double> density;   // mass per volume, when given
  SourceRange range;
};

// What an entity named in a directive is in the analysis view.
enum class EntityRole { Face, MidSurface, Edge, EndPoint, Axis };
std::string_view entityRoleName(EntityRole role);

struct ResolvedEntity {
  kernel::FeatureId feature;
  kernel::Entity entity = kernel::Entity::Top;
  EntityRole role = EntityRole::Face;
};

struct Support {  // fix F.ENTITY: every displacement (and rotation) held
  ResolvedEntity at;
  SourceRange range;
};

struct Load {
  enum class Kind { Pressure, Force };
  Kind kind = Kind::Pressure;
  ResolvedEntity at;
  double pressure = 0;          // force per area, along the inward normal
  Vec3 force{0, 0, 0};  // total force, spread over the entity
  SourceRange range;
};

struct AnalysisFeatures {
  std::vector<Material> materials;
  // Per feature (by FeatureId) the index of its material, when one is used.
  std::vector<std::optional<std::size_t>> materialOf;
  std::vector<Support> supports;
  std::vector<Load> loads;
};

struct AnalysisFeaturesResult {
  AnalysisFeatures features;
  Diagnostics diagnostics;
};

AnalysisFeaturesResult resolveAnalysisFeatures(const kernel::Model& model,
                                               const AnalysisView& view);

}  // namespace featc::views
