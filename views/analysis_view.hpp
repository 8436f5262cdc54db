// The analysis view (LANGUAGE.md 5.1-5.2, thesis chapter 8): each feature
// with its abstraction and the adjustments (Algorithm 1) that keep the
// design's constraints holding between the abstracted features.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "views/abstraction.hpp"

namespace featc::views {

// A face moved by the analysis view: `delta` along its outward normal
// (+ extension, - retraction), caused by `constraint` (directly, or by
// dragging a face the design keeps coplanar with a moved one).
struct Adjustment {
  kernel::Entity face = kernel::Entity::Left;
  double delta = 0;
  kernel::ConstraintId constraint;
};

struct AnalysisFeature {
  FeatureAbstraction abstraction;
  // The analysis geometry as a box in the feature's local frame: the
  // design's kernel::localBox plus the adjustments; a plate is flat and a
  // beam a line at the design's mid-plane or mid-line (min == max on the
  // collapsed axes).
  Box3 local;
  std::vector<Adjustment> adjustments;  // in the order they were found
};

struct AnalysisView {
  std::vector<AnalysisFeature> features;  // indexed by FeatureId
  AnalysisSettings settings;

  const AnalysisFeature& feature(kernel::FeatureId id) const { return features[id.v]; }
};

struct AnalysisResult {
  AnalysisView view;  // complete only when diagnostics has no errors
  Diagnostics diagnostics;
};

AnalysisResult deriveAnalysisView(const kernel::Model& model, const kernel::Placement& placement,
                                  const AbstractionResult& abstraction);

// A feature's dimensions in the analysis view, by argument name: adjusted,
// with dropped ones 0 (a plate's thickness, a beam's cross-section).
std::vector<std::pair<std::string, double>> analysisDims(const kernel::Feature& feature,
                                                         const AnalysisFeature& analysis);


}  // namespace featc::views
