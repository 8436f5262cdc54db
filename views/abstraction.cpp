#include "views/abstraction.hpp"

#include <algorithm>
#include <map>

namespace featc::views {

std::string_view abstractionName(Abstraction abstraction) {
  switch (abstraction) {
    case Abstraction::Solid: return "solid";
    case Abstraction::Plate: return "plate";
    case Abstraction::Beam: return "beam";
    case Abstraction::Omitted: return "omitted";
  }
  return "solid";
}

std::string dimensionName(const kernel::Feature& feature, int axis) {
  if (feature.shape() == kernel::Shape::Cylinder && axis != 2) return "radius";
  const auto& names = kernel::argumentNames(feature.kind);
  return std::string(feature.shape() == kernel::Shape::Box ? names[axis] : names[1]);
}

namespace {

using kernel::FeatureKind;
using kernel::Shape;

FeatureAbstraction defaultAbstraction(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::Plate:
    case FeatureKind::Disc: return {Abstraction::Plate, 2, std::nullopt};
    case FeatureKind::Beam:
    case FeatureKind::Rod: return {Abstraction::Beam, 2, std::nullopt};
    default: return {Abstraction::Solid, 2, std::nullopt};
  }
}

// The local axis holding the extreme extent; ties go to height, then length,
// then width (LANGUAGE.md 5.1).
int extremeAxis(const kernel::Feature& feature, bool thinnest) {
  auto e = feature.extent();
  int best = 2;
  for (int axis : {1, 0}) {
    bool better = thinnest ? e[axis] < e[best] : e[axis] > e[best];
    if (better) best = axis;
  }
  return best;
}

std::optional<int> axisOfDimension(const kernel::Feature& feature, std::string_view name) {
  if (feature.shape() == Shape::Cylinder)
    return name == "height" || name == "thickness" ? std::optional(2) : std::nullopt;
  if (name == "width") return 0;
  if (name == "length") return 1;
  if (name == "height" || (name == "thickness" && feature.kind == FeatureKind::Plate)) return 2;
  return std::nullopt;
}

class AbstractionChooser {
 public:
  AbstractionChooser(const kernel::Model& model, AbstractionResult& result)
      : model_(model), result_(result) {}

  void choose() {
    for (const auto& f : model_.features) result_.features.push_back(defaultAbstraction(f.kind));
    for (const auto& block : model_.analysis)
      for (const auto& directive : block.directives)
        std::visit([this](const auto& d) { apply(d); }, directive);
    applyAutoRatio();
  }

 private:
  void apply(const grammar::AbstractionDirective& d) {
    auto id = model_.findFeature(d.feature.text);
    if (!id) {
      error("unknown-feature", d.feature.range, "unknown feature '" + d.feature.text + "'");
      return;
    }
    if (auto first = chosenBy_.find(id->v); first != chosenBy_.end()) {
      error("duplicate-directive", d.range,
            "'" + d.feature.text + "' already has an analysis directive")
          .notes.push_back({first->second, "first directive here"});
      return;
    }
    const kernel::Feature& f = model_.feature(*id);
    using Kind = grammar::AbstractionDirective::Kind;
    bool abstracts = d.kind == Kind::Plate || d.kind == Kind::Beam;
    if (abstracts && f.nature() == kernel::Nature::Subtractive) {
      error("abstract-subtractive", d.range,
            "'" + f.name + "' is a " + std::string(kernel::kindName(f.kind)) +
                " (subtractive) and cannot become a plate or beam; it cuts the features it crosses");
      return;
    }
    FeatureAbstraction chosen{Abstraction::Solid, 2, d.range};
    if (d.kind == Kind::Omit) chosen.kind = Abstraction::Omitted;
    if (abstracts) {
      chosen.kind = d.kind == Kind::Plate ? Abstraction::Plate : Abstraction::Beam;
      auto axis = chosenAxis(f, d);
      if (!axis) return;
      chosen.axis = *axis;
    }
    chosenBy_.emplace(id->v, d.range);
    result_.features[id->v] = chosen;
  }

  std::optional<int> chosenAxis(const kernel::Feature& f, const grammar::AbstractionDirective& d) {
    bool plate = d.kind == grammar::AbstractionDirective::Kind::Plate;
    if (!d.dimension)
      return f.shape() == Shape::Cylinder ? 2 : extremeAxis(f, /*thinnest=*/plate);
    auto axis = axisOfDimension(f, d.dimension->text);
    if (!axis) {
      std::string allowed = f.shape() == Shape::Cylinder ? "height"
                            : f.kind == FeatureKind::Plate ? "width, length, thickness"
                                                           : "width, length, height";
      error("unknown-dimension", d.dimension->range,
            std::string(kernel::kindName(f.kind)) + " '" + f.name + "' cannot " +
                (plate ? "drop" : "run along") + " '" + d.dimension->text + "' (possible: " +
                allowed + ")");
    }
    return axis;
  }

  void apply(const grammar::AutoRatioDirective& d) {
    if (result_.settings.autoRatio) {
      error("duplicate-directive", d.range, "'auto ratio' is already set");
      return;
    }
    result_.settings.autoRatio = positiveSetting(d.ratio, "auto ratio");
  }

  void apply(const grammar::MeshDirective& d) {
    if (d.place) {
      applyLocalSize(d, *d.place);
      return;
    }
    bool size = d.kind == grammar::MeshDirective::Kind::Size;
    auto& slot = size ? result_.settings.meshSize : result_.settings.meshNodes;
    if (result_.settings.meshSize || result_.settings.meshNodes) {
      error("duplicate-directive", d.range, "the mesh density is already set");
      return;
    }
    slot = positiveSetting(d.value, size ? "mesh size" : "mesh nodes");
  }

  // A local size names a feature of the model and, with `on`, an entity its
  // shape has.
  void applyLocalSize(const grammar::MeshDirective& d, const grammar::MeshDirective::Place& place) {
    auto id = model_.findFeature(place.feature.text);
    if (!id) {
      error("unknown-feature", place.feature.range, "no feature named '" + place.feature.text + "'");
      return;
    }
    const kernel::Feature& feature = model_.feature(*id);
    if (place.entity) {
      auto entity = kernel::entityFromName(place.entity->text);
      if (!entity || !kernel::shapeHasEntity(feature.shape(), *entity)) {
        error("unknown-entity", place.entity->range,
              std::string(kernel::kindName(feature.kind)) + " '" + feature.name + "' has no entity '" +
                  place.entity->text + "'");
        return;
      }
    }
    auto size = positiveSetting(d.value, "mesh size");
    if (!size) return;
    result_.settings.localSizes.push_back(
        {place.feature.text, place.entity ? std::optional(place.entity->text) : std::nullopt, *size, d.range});
  }

  // Materials, supports and loads only parse until the analysis-view issue.
  void apply(const grammar::MaterialDirective&) {}
  void apply(const grammar::UseDirective&) {}
  void apply(const grammar::FixDirective&) {}
  void apply(const grammar::LoadDirective&) {}

  // The value of a setting's expression; nullopt, with the error, unless it
  // is a positive number.
  std::optional<double> positiveSetting(const grammar::ExprPtr& expr, const std::string& what) {
    auto value = kernel::evaluate(model_, *expr, result_.diagnostics);
    if (value && *value <= 0) {
      error("non-positive-setting", expr->range, "'" + what + "' must be positive");
      return std::nullopt;
    }
    return value;
  }

  // Every block without a directive whose thinnest dimension is at most
  // `ratio` times the middle one becomes a plate dropping the thinnest.
  void applyAutoRatio() {
    if (!result_.settings.autoRatio) return;
    for (std::uint32_t i = 0; i < model_.features.size(); ++i) {
      const auto& f = model_.features[i];
      if (f.kind != FeatureKind::Block || chosenBy_.count(i)) continue;
      auto e = f.extent();
      std::array<double, 3> sorted = e;
      std::sort(sorted.begin(), sorted.end());
      if (sorted[0] <= *result_.settings.autoRatio * sorted[1])
        result_.features[i] = {Abstraction::Plate, extremeAxis(f, /*thinnest=*/true), std::nullopt};
    }
  }

  Diagnostic& error(std::string code, const SourceRange& range, std::string message) {
    return result_.diagnostics.error(std::move(code), range, std::move(message));
  }

  const kernel::Model& model_;
  AbstractionResult& result_;
  std::map<std::uint32_t, SourceRange> chosenBy_;
};

}  // namespace

AbstractionResult chooseAbstractions(const kernel::Model& model) {
  AbstractionResult result;
  AbstractionChooser(model, result).choose();
  return result;
}

}  // namespace featc::views
