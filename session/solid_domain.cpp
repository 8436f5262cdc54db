#include "session/solid_domain.hpp"

#include <algorithm>

namespace featc::session {

namespace {

mesh::SubdomainExtent extentOf(const kernel::Feature& feature, const Frame& frame) {
  return {feature.name,
          frame,
          feature.shape() == kernel::Shape::Cylinder ? mesh::ExtentShape::Cylinder : mesh::ExtentShape::Box,
          kernel::localBox(feature),
          feature.nature() == kernel::Nature::Additive ? mesh::Nature::Additive : mesh::Nature::Subtractive,
          true};
}

// Of the same features, the same solid pieces in the same extents.
bool samePieces(const std::vector<kernel::AnalysisPiece>& a, const std::vector<kernel::AnalysisPiece>& b) {
  auto same = [](const kernel::AnalysisPiece& p, const kernel::AnalysisPiece& q) {
    return p.feature.v == q.feature.v && p.dimension == q.dimension && p.local.min == q.local.min &&
           p.local.max == q.local.max;
  };
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), same);
}

// The rigid map of every feature of `after` that `before` has by name.
std::vector<mesh::SubdomainMap> subdomainMaps(const kernel::Model& before, const kernel::Placement& beforeAt,
                                              const kernel::Model& after, const kernel::Placement& afterAt) {
  std::vector<mesh::SubdomainMap> maps;
  for (std::uint32_t i = 0; i < after.features.size(); ++i) {
    auto old = before.findFeature(after.features[i].name);
    if (!old) continue;
    const Frame& from = beforeAt.frame(*old);
    const Frame& to = afterAt.frame(kernel::FeatureId{i});
    mesh::SubdomainMap m{mesh::SubdomainId{old->v}, mesh::SubdomainId{i}};
    m.rotation = multiply(to.rotation, transposed(from.rotation));
    m.shift = to.origin - rotate(m.rotation, from.origin);
    maps.push_back(m);
  }
  return maps;
}

}  // namespace

BoundaryResult SolidDomain::boundary(double spacing) const {
  return kernel::triangulateBoundary(solid_, options_.deflection * spacing, options_.angularDeflection);
}

mesh::Subdomains designSubdomains(const kernel::Model& model, const kernel::Placement& placement) {
  mesh::Subdomains subdomains;
  for (std::uint32_t i = 0; i < model.features.size(); ++i)
    subdomains.push_back(extentOf(model.features[i], placement.frames.at(i)));
  return subdomains;
}

mesh::Subdomains solidSubdomains(const kernel::Model& model, const kernel::Placement& placement,
                                 const std::vector<kernel::AnalysisPiece>& pieces) {
  mesh::Subdomains subdomains = designSubdomains(model, placement);
  for (auto& s : subdomains) s.ownsPoints = false;
  for (const kernel::AnalysisPiece& piece : pieces) {
    if (piece.dimension != kernel::AnalysisPiece::Dimension::Solid) continue;
    mesh::SubdomainExtent& s = subdomains.at(piece.feature.v);
    s.local = piece.local;
    s.ownsPoints = true;
  }
  return subdomains;
}

bool sameFeatures(const kernel::Model& a, const kernel::Placement& aAt, const kernel::Model& b,
                  const kernel::Placement& bAt) {
  if (a.features.size() != b.features.size()) return false;
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    const kernel::Feature &f = a.features[i], &g = b.features[i];
    if (f.name != g.name || f.kind != g.kind || f.args.size() != g.args.size()) return false;
    for (std::size_t k = 0; k < f.args.size(); ++k)
      if (f.args[k].name != g.args[k].name || f.args[k].value != g.args[k].value) return false;
    if (aAt.frames[i].rotation != bAt.frames[i].rotation || aAt.frames[i].origin != bAt.frames[i].origin) return false;
  }
  return true;
}

mesh::DomainChange designChange(const kernel::Model& before, const kernel::Placement& beforeAt,
                                const kernel::Model& after, const kernel::Placement& afterAt) {
  return {subdomainMaps(before, beforeAt, after, afterAt), sameFeatures(before, beforeAt, after, afterAt),
          designSubdomains(before, beforeAt), designSubdomains(after, afterAt)};
}

mesh::DomainChange solidsChange(const kernel::Model& before, const kernel::Placement& beforeAt,
                                const std::vector<kernel::AnalysisPiece>& piecesBefore, const kernel::Model& after,
                                const kernel::Placement& afterAt,
                                const std::vector<kernel::AnalysisPiece>& piecesAfter) {
  return {subdomainMaps(before, beforeAt, after, afterAt),
          sameFeatures(before, beforeAt, after, afterAt) && samePieces(piecesBefore, piecesAfter),
          solidSubdomains(before, beforeAt, piecesBefore), solidSubdomains(after, afterAt, piecesAfter)};
}

}  // namespace featc::session
