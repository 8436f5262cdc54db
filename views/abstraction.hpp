// Which abstraction each feature takes in the analysis view (LANGUAGE.md
// 5.1): the `analysis { }` directives over each kind's default.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/model.hpp"

namespace featc::views {

enum class Abstraction { Solid, Plate, Beam, Omitted };
std::string_view abstractionName(Abstraction abstraction);

struct FeatureAbstraction {
  Abstraction kind = Abstraction::Solid;
  // Plate: the dropped local axis (0 x, 1 y, 2 z); Beam: the axis it runs along.
  int axis = 2;
  std::optional<SourceRange> directive;  // the directive that chose it, if any
};

// The name of a feature's dimension along local `axis` ("width", "thickness", ...).
std::string dimensionName(const kernel::Feature& feature, int axis);

// `mesh size S near F;` (every face of feature F) or `mesh size S on F.E;`
// (the faces F's entity E leaves): the tet meshes' spacing there is at most S.
struct LocalMeshSize {
  std::string feature;
  std::optional<std::string> entity;  // `on F.E`
  double size = 0;                    // model units
  SourceRange range;
};

struct AnalysisSettings {
  std::optional<double> autoRatio;  // auto ratio r
  std::optional<double> meshSize;   // mesh size h, model units
  std::optional<double> meshNodes;  // mesh nodes n
  std::vector<LocalMeshSize> localSizes;
};

struct AbstractionResult {
  std::vector<FeatureAbstraction> features;  // indexed by FeatureId
  AnalysisSettings settings;
  Diagnostics diagnostics;
};

AbstractionResult chooseAbstractions(const kernel::Model& model);

}  // namespace featc::views
