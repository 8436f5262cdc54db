#include "views/analysis_features.hpp"

#include <map>

#include "base/number.hpp"
#include "kernel/expression.hpp"

namespace featc::views {

std::string_view entityRoleName(EntityRole role) {
  switch (role) {
    case EntityRole::Face: return "face";
    case EntityRole::MidSurface: return "mid-surface";
    case EntityRole::Edge: return "edge";
    case EntityRole::EndPoint: return "end point";
    case EntityRole::Axis: return "axis";
  }
  return "face";
}

namespace {

using kernel::Entity;

// What a named entity became in the analysis view (LANGUAGE.md 5.1): a
// plate's faces across its thickness are its mid-surface, the others its
// edges (a disc's side its rim); a beam's end faces are its end points, its
// sides its axis; a solid keeps its faces. nullopt: nothing there to carry
// anything (a solid cylinder's axis).
std::optional<EntityRole> roleOf(const kernel::Feature& f, const FeatureAbstraction& a,
                                 Entity e) {
  bool alongAxis = e != Entity::Side && kernel::localAxisOf(e) == a.axis;
  switch (a.kind) {
    case Abstraction::Plate:
      if (e == Entity::Axis) return EntityRole::EndPoint;  // a disc's centre
      return alongAxis ? EntityRole::MidSurface : EntityRole::Edge;
    case Abstraction::Beam:
      if (e == Entity::Axis || e == Entity::Side) return EntityRole::Axis;
      return alongAxis ? EntityRole::EndPoint : EntityRole::Axis;
    case Abstraction::Solid:
      if (e == Entity::Axis || !kernel::shapeHasEntity(f.shape(), e)) return std::nullopt;
      return EntityRole::Face;
    case Abstraction::Omitted: return std::nullopt;
  }
  return std::nullopt;
}

class Resolver {
 public:
  Resolver(const kernel::Model& model, const AnalysisView& view, AnalysisFeaturesResult& result)
      : model_(model), view_(view), result_(result) {
    result_.features.materialOf.assign(model.features.size(), std::nullopt);
  }

  void resolve() {
    // Materials first, so that `use` may name one declared after it.
    for (const auto& block : model_.analysis)
      for (const auto& d : block.directives)
        if (auto* m = std::get_if<grammar::MaterialDirective>(&d)) declare(*m);
    for (const auto& block : model_.analysis)
      for (const auto& d : block.directives) std::visit([this](const auto& x) { apply(x); }, d);
    applyDefaultMaterial();
  }

 private:
  void declare(const grammar::MaterialDirective& d) {
    auto& materials = result_.features.materials;
    for (const auto& m : materials)
      if (m.name == d.name.text) {
        error("duplicate-material", d.name.range, "material '" + d.name.text + "' is already defined")
            .notes.push_back({m.range, "first defined here"});
        return;
      }
    Material m{d.name.text, 0, 0, std::nullopt, d.name.range};
    bool ok = true, hasE = false, hasNu = false;
    for (const auto& arg : d.args) {
      auto value = kernel::evaluate(model_, *arg.value, result_.diagnostics);
      if (!value) {
        ok = false;
        continue;
      }
      const std::string& name = arg.name.text;
      if (name == "E" && *value > 0) {
        m.youngsModulus = *value;
        hasE = true;
      } else if (name == "nu" && *value > -1 && *value < 0.5) {
        m.poissonsRatio = *value;
        hasNu = true;
      } else if (name == "density" && *value > 0) {
        m.density = *value;
      } else {
        ok = false;
        bool known = name == "E" || name == "nu" || name == "density";
        error(known ? "bad-material-value" : "unknown-argument", arg.name.range,
              known ? "'" + name + "' of material '" + m.name + "' must be " +
                          (name == "nu" ? "between -1 and 0.5" : "positive") + ", got " +
                          formatNumber(*value)
                    : "a material has no argument '" + name + "' (its arguments: E, nu, density)");
      }
    }
    if (!hasE || !hasNu) {
      if (ok)
        error("missing-argument", d.name.range,
              "material '" + m.name + "' needs E and nu (density is optional)");
      return;
    }
    if (ok) materials.push_back(m);
  }

  void apply(const grammar::MaterialDirective&) {}  // declared above
  void apply(const grammar::AbstractionDirective&) {}
  void apply(const grammar::AutoRatioDirective&) {}
  void apply(const grammar::MeshDirective&) {}

  void apply(const grammar::UseDirective& d) {
    auto material = findMaterial(d.material);
    if (!material) return;
    if (d.features.empty()) {
      if (defaultUse_) {
        error("duplicate-directive", d.range, "a material for every feature is already used")
            .notes.push_back({defaultUse_->second, "used here"});
        return;
      }
      defaultUse_ = {*material, d.range};
      return;
    }
    for (const auto& name : d.features) {
      auto f = analysedFeature(name);
      if (!f) continue;
      auto& slot = result_.features.materialOf[f->v];
      if (slot) {
        error("duplicate-directive", name.range, "'" + name.text + "' already has a material");
        continue;
      }
      slot = *material;
    }
  }

  void apply(const grammar::FixDirective& d) {
    if (auto at = resolveEntity(d.entity)) result_.features.supports.push_back({*at, d.range});
  }

  void apply(const grammar::LoadDirective& d) {
    auto at = resolveEntity(d.entity);
    if (!at) return;
    Load load{d.kind == grammar::LoadDirective::Kind::Pressure ? Load::Kind::Pressure
                                                               : Load::Kind::Force,
              *at, 0, {0, 0, 0}, d.range};
    if (load.kind == Load::Kind::Pressure) {
      if (at->role != EntityRole::Face && at->role != EntityRole::MidSurface) {
        error("load-on-entity", d.entity.range,
              "a pressure needs a face or a mid-surface; '" + d.entity.feature.text + "." +
                  d.entity.entity.text + "' is " + article(at->role) + " in the analysis view");
        return;
      }
      auto p = kernel::evaluate(model_, *d.pressure, result_.diagnostics);
      if (!p) return;
      load.pressure = *p;
    } else {
      for (int i = 0; i < 3; ++i) {
        auto v = kernel::evaluate(model_, *d.force[i], result_.diagnostics);
        if (!v) return;
        load.force[i] = *v;
      }
    }
    result_.features.loads.push_back(load);
  }

  static std::string article(EntityRole role) {
    std::string name(entityRoleName(role));
    return (name[0] == 'e' || name[0] == 'a' ? "an " : "a ") + name;
  }

  void applyDefaultMaterial() {
    if (!defaultUse_) return;
    for (std::uint32_t i = 0; i < model_.features.size(); ++i)
      if (!result_.features.materialOf[i] && carriesMaterial(kernel::FeatureId{i}))
        result_.features.materialOf[i] = defaultUse_->first;
  }

  bool carriesMaterial(kernel::FeatureId f) const {
    return model_.feature(f).nature() == kernel::Nature::Additive &&
           view_.feature(f).abstraction.kind != Abstraction::Omitted;
  }

  std::optional<std::size_t> findMaterial(const grammar::Name& name) {
    const auto& materials = result_.features.materials;
    for (std::size_t m = 0; m < materials.size(); ++m)
      if (materials[m].name == name.text) return m;
    error("unknown-material", name.range, "unknown material '" + name.text + "'");
    return std::nullopt;
  }

  // A feature that is in the analysis view with material: not omitted, not
  // a hole or slot.
  std::optional<kernel::FeatureId> analysedFeature(const grammar::Name& name) {
    auto f = model_.findFeature(name.text);
    if (!f) {
      error("unknown-feature", name.range, "unknown feature '" + name.text + "'");
      return std::nullopt;
    }
    if (view_.feature(*f).abstraction.kind == Abstraction::Omitted) {
      auto& e = error("omitted-feature", name.range,
                      "'" + name.text + "' is omitted from the analysis view");
      if (auto at = view_.feature(*f).abstraction.directive)
        e.notes.push_back({*at, "omitted here"});
      return std::nullopt;
    }
    if (model_.feature(*f).nature() == kernel::Nature::Subtractive) {
      error("subtractive-feature", name.range,
            "'" + name.text + "' is a " + std::string(kernel::kindName(model_.feature(*f).kind)) +
                ": it removes material and carries nothing");
      return std::nullopt;
    }
    return f;
  }

  // A hole's side is the face it leaves in the material around it: the one
  // entity of a subtractive feature that analysis features may name (a
  // pressure in a bore).
  bool namesHoleSide(const grammar::EntityRef& ref) const {
    auto f = model_.findFeature(ref.feature.text);
    return f && model_.feature(*f).kind == kernel::FeatureKind::Hole && ref.entity.text == "side" &&
           view_.feature(*f).abstraction.kind != Abstraction::Omitted;
  }

  std::optional<ResolvedEntity> resolveEntity(const grammar::EntityRef& ref) {
    if (namesHoleSide(ref))
      return ResolvedEntity{*model_.findFeature(ref.feature.text), Entity::Side, EntityRole::Face};
    auto f = analysedFeature(ref.feature);
    if (!f) return std::nullopt;
    const auto& feature = model_.feature(*f);
    auto entity = kernel::entityFromName(ref.entity.text);
    if (!entity || !kernel::shapeHasEntity(feature.shape(), *entity)) {
      error("unknown-entity", ref.entity.range,
            std::string(kernel::kindName(feature.kind)) + " '" + feature.name +
                "' has no entity '" + ref.entity.text + "'");
      return std::nullopt;
    }
    auto role = roleOf(feature, view_.feature(*f).abstraction, *entity);
    if (!role) {
      error("load-on-entity", ref.entity.range,
            "'" + ref.feature.text + "." + ref.entity.text +
                "' has no geometry in the analysis view to carry a support or load");
      return std::nullopt;
    }
    return ResolvedEntity{*f, *entity, *role};
  }

  Diagnostic& error(std::string code, const SourceRange& range, std::string message) {
    return result_.diagnostics.error(std::move(code), range, std::move(message));
  }

  const kernel::Model& model_;
  const AnalysisView& view_;
  AnalysisFeaturesResult& result_;
  std::optional<std::pair<std::size_t, SourceRange>> defaultUse_;
};

}  // namespace

AnalysisFeaturesResult resolveAnalysisFeatures(const kernel::Model& model,
                                               const AnalysisView& view) {
  AnalysisFeaturesResult result;
  Resolver(model, view, result).resolve();
  return result;
}

}  // namespace featc::views
