// Where the mesher meets the kernel: a kernel::Solid presented as the
// mesher's DomainSource (its boundary triangulated by OCCT at the spacing
// the mesher asks for), a model's features as the mesher's Subdomains, and
// the change between two versions of a model as the remesher's DomainChange.
#pragma once

#include <vector>

#include "kernel/analysis_brep.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"
#include "mesh/domain.hpp"
#include "mesh/remesh.hpp"

namespace featc::session {

// How finely a solid's boundary is triangulated for the mesher.
struct BoundaryOptions {
  double deflection = 0.02;         // chord tolerance, fraction of the node spacing h
  double angularDeflection = 0.25;  // angle tolerance, radians
};

class SolidDomain : public mesh::DomainSource {
 public:
  SolidDomain(kernel::Solid solid, mesh::Subdomains subdomains, BoundaryOptions options = {})
      : solid_(std::move(solid)), subdomains_(std::move(subdomains)), options_(options) {}

  bool empty() const override { return solid_.isEmpty(); }
  double volume() const override { return solid_.volume(); }
  BoundaryResult boundary(double spacing) const override;
  const mesh::Subdomains& subdomains() const override { return subdomains_; }

 private:
  kernel::Solid solid_;
  mesh::Subdomains subdomains_;
  BoundaryOptions options_;
};

// Every feature of the model in its design extent, each owning its points.
mesh::Subdomains designSubdomains(const kernel::Model& model, const kernel::Placement& placement);

// The features of an analysis view: its solid pieces own their points, in
// the view's extents (the design's local box with the view's adjustments);
// plates, beams and omitted features own none.
mesh::Subdomains solidSubdomains(const kernel::Model& model, const kernel::Placement& placement,
                                 const std::vector<kernel::AnalysisPiece>& pieces);

// The same features (names, kinds, arguments, frames) in the same order.
bool sameFeatures(const kernel::Model& a, const kernel::Placement& aAt, const kernel::Model& b,
                  const kernel::Placement& bAt);

// The change from `before` to `after` for remeshing a design: the rigid map
// of every feature of `after` that `before` has by name, whether nothing
// changed, and both models' design subdomains.
mesh::DomainChange designChange(const kernel::Model& before, const kernel::Placement& beforeAt,
                                const kernel::Model& after, const kernel::Placement& afterAt);

// The same for an analysis view's solids: their pieces before and after,
// unchanged only when the pieces are too.
mesh::DomainChange solidsChange(const kernel::Model& before, const kernel::Placement& beforeAt,
                                const std::vector<kernel::AnalysisPiece>& piecesBefore, const kernel::Model& after,
                                const kernel::Placement& afterAt,
                                const std::vector<kernel::AnalysisPiece>& piecesAfter);

}  // namespace featc::session
