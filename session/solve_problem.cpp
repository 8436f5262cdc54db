#include "session/solve_problem.hpp"

#include <string>

namespace featc::session {

namespace {

solve::PartKind partKind(views::Abstraction abstraction) {
  switch (abstraction) {
    case views::Abstraction::Solid: return solve::PartKind::Solid;
    case views::Abstraction::Plate: return solve::PartKind::Plate;
    case views::Abstraction::Beam: return solve::PartKind::Beam;
    case views::Abstraction::Omitted: return solve::PartKind::Omitted;
  }
  return solve::PartKind::Solid;
}

solve::EntityRole entityRole(views::EntityRole role) {
  switch (role) {
    case views::EntityRole::Face: return solve::EntityRole::Face;
    case views::EntityRole::MidSurface: return solve::EntityRole::MidSurface;
    case views::EntityRole::Edge: return solve::EntityRole::Edge;
    case views::EntityRole::EndPoint: return solve::EntityRole::EndPoint;
    case views::EntityRole::Axis: return solve::EntityRole::Axis;
  }
  return solve::EntityRole::Face;
}

bool positiveSide(kernel::Entity entity) {
  return entity == kernel::Entity::Right || entity == kernel::Entity::Back || entity == kernel::Entity::Top;
}

// Where an entity lies, in its feature's local frame, for the deck's
// proximity test (a mesh that does not name it): the analysis box with the
// entity's axis pinned to one side (a plate's sides its edges, a beam's ends
// points), for a cylinder's faces the disc of its radius and for its side
// that radius over its height.
solve::EntityRegion regionOf(const Evaluation& e, const views::ResolvedEntity& at) {
  const auto& feature = e.model.feature(at.feature);
  solve::EntityRegion region{e.analysis.feature(at.feature).local, std::nullopt, false, e.placement.frame(at.feature)};
  Box3& box = region.box;
  if (at.entity == kernel::Entity::Axis) {
    box.min[0] = box.max[0] = box.min[1] = box.max[1] = 0;  // a cylinder's axis line
    return region;
  }
  if (at.entity == kernel::Entity::Side) {
    region.radius = 0.5 * (box.max[0] - box.min[0]);
    region.onRadius = true;
    return region;
  }
  int axis = kernel::localAxisOf(at.entity);
  box.min[axis] = box.max[axis] = positiveSide(at.entity) ? box.max[axis] : box.min[axis];
  if (feature.shape() == kernel::Shape::Cylinder) region.radius = 0.5 * (box.max[0] - box.min[0]);
  return region;
}

solve::Entity entityOf(const Evaluation& e, const views::ResolvedEntity& at) {
  return {at.feature.v, e.model.feature(at.feature).name + "." + std::string(kernel::entityName(at.entity)),
          entityRole(at.role), regionOf(e, at), positiveSide(at.entity)};
}

}  // namespace

solve::Problem problemOf(const Evaluation& e) {
  solve::Problem p;
  p.title = "the analysis view of " + e.source->path;
  p.units = std::string(kernel::unitsName(e.model.units));
  p.anchor = !e.model.analysis.empty()  ? e.model.analysis[0].range
             : !e.model.features.empty() ? e.model.features[0].range
                                         : SourceRange{e.source, {1, 1}, {1, 1}};
  for (std::uint32_t i = 0; i < e.model.features.size(); ++i) {
    const kernel::Feature& f = e.model.features[i];
    const views::FeatureAbstraction& a = e.analysis.features[i].abstraction;
    const auto& materialOf = e.analysisFeatures.materialOf;
    p.parts.push_back({f.name, f.nameRange, partKind(a.kind), f.nature() == kernel::Nature::Additive, a.axis,
                       f.shape() == kernel::Shape::Cylinder, f.extent(), e.placement.frames[i],
                       i < materialOf.size() ? materialOf[i] : std::nullopt});
  }
  for (const views::Material& m : e.analysisFeatures.materials)
    p.materials.push_back({m.name, m.youngsModulus, m.poissonsRatio, m.density});
  for (const views::Support& s : e.analysisFeatures.supports) p.supports.push_back({entityOf(e, s.at), s.range});
  for (const views::Load& l : e.analysisFeatures.loads)
    p.loads.push_back({l.kind == views::Load::Kind::Force ? solve::Load::Kind::Force : solve::Load::Kind::Pressure,
                       entityOf(e, l.at), l.pressure, l.force, l.range});
  return p;
}

}  // namespace featc::session
