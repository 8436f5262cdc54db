// Thesis 6.3-6.5, the nodes a remesh starts from: the original's nodes
// copied feature by feature into their copycells, the copies on the
// modified boundary and corners, and the newcells filled at the previous
// density. The cells of the combined modified model are decided pointwise
// with both models' subdomain queries: a point p of the modified model lies
// in a copycell of feature f when f covers p in the modified model and the
// point M_f⁻¹(p) in the original (M_f: f's rigid map), and the nature there
// is the same in both, i.e. f's difference is persistent-identical at p.
// That is the same partition as the combined model's cells, without building
// it, and the original's nodes are tested once each.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/detail/feature_map.hpp"
#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/subdomain_query.hpp"
#include "mesh/detail/vtm.hpp"
#include "mesh/domain.hpp"

namespace featc::mesh {

// Both models' point queries: where a feature's difference is
// persistent-identical.
class Correspondence {
 public:
  Correspondence(SubdomainQuery before, SubdomainQuery after)
      : before_(std::move(before)), after_(std::move(after)) {}

  // For p = m.forward(q), where feature m covers p in the modified model
  // (among `ownersOfP`, ownersAfter(p)): m covers q in the original too,
  // with the same nature at both, so p lies in one of its copycells. The
  // natures come from the owners found: each search of a point's owners
  // costs as much as the rest.
  bool persistentAt(const FeatureMap& m, const Vec3& q, const std::vector<SubdomainId>& ownersOfP) const {
    return covers(before_, m.before, q) && before_.natureOf(scratch_) == after_.natureOf(ownersOfP);
  }
  // Per map, whether it makes each of the original's `points` persistent:
  // the features covering a point are found once for all maps.
  std::vector<std::vector<bool>> persistentUnder(const std::vector<FeatureMap>& maps,
                                                 const std::vector<Vec3>& points) const {
    std::vector<std::vector<bool>> persistent(maps.size(), std::vector<bool>(points.size(), false));
    std::vector<std::size_t> mapOf;  // per original feature
    for (std::size_t k = 0; k < maps.size(); ++k) {
      if (maps[k].before.v >= mapOf.size()) mapOf.resize(maps[k].before.v + 1, SIZE_MAX);
      mapOf[maps[k].before.v] = k;
    }
    std::vector<SubdomainId> owners;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& q = points[i];
      before_.owners(q, owners);
      std::optional<std::optional<Nature>> nature;  // at q, once asked
      for (SubdomainId f : owners) {
        std::size_t k = f.v < mapOf.size() ? mapOf[f.v] : SIZE_MAX;
        if (k == SIZE_MAX) continue;
        Vec3 p = maps[k].forward(q);
        if (!covers(after_, maps[k].after, p)) continue;
        if (!nature) nature = before_.natureOf(owners);
        persistent[k][i] = *nature == after_.natureOf(scratch_);
      }
    }
    return persistent;
  }
  void ownersAfter(const Vec3& p, std::vector<SubdomainId>& out) const { after_.owners(p, out); }
  // Whether the modified model is additive at a point of these owners.
  bool additiveAmong(const std::vector<SubdomainId>& ownersOfP) const {
    return after_.natureOf(ownersOfP) == Nature::Additive;
  }

 private:
  // Whether f is among p's owners, which it leaves in scratch_.
  bool covers(const SubdomainQuery& query, SubdomainId f, const Vec3& p) const {
    query.owners(p, scratch_);
    return std::find(scratch_.begin(), scratch_.end(), f) != scratch_.end();
  }
  SubdomainQuery before_, after_;
  mutable std::vector<SubdomainId> scratch_;
};


struct CopiedNode {
  Node node;
  std::size_t origin = 0;
  std::uint32_t source = 0;  // the previous node copied
};

// Thesis 6.4: the original nodes of each feature, largest persistent-
// identical volume first, mapped into its copycells not filled before.
// Near a hole (the nature there is subtractive within the tolerance) a copy
// must also lie on the modified model's boundary: a node beside a hole that
// moved could otherwise land inside the hole's new place. Sorts `maps` into
// the copy order.
std::vector<CopiedNode> copyNodes(const TetMesh& previous, const Domain& domain, double tolerance,
                                  const Correspondence& c, std::vector<FeatureMap>& maps, std::size_t afterFeatures);

// The fill's candidates at a uniform density: one random point per grid
// cell of `volumePerNode` over the domain's box.
std::vector<Vec3> fillCandidates(const Domain& domain, double volumePerNode, std::uint32_t seed);
// At a graded field's: each cell's nodes (with spill-over), at random points in it.
std::vector<Vec3> fillCandidates(const GradedCells& cells, std::uint32_t seed);

// Thesis 6.5: the newcells (material in no feature's copycells), and where
// `refill` holds (the density changed; none when empty), filled at the
// density of the candidates, each kept when it lies there (so that a
// newcell thinner than a cell gets its share of nodes) and no node of
// `copied` lies within `clearance` (at it, at most the grid's cell) of it.
std::vector<Node> fillNewCells(const Domain& domain, const Correspondence& c, const std::vector<FeatureMap>& maps,
                               std::size_t afterFeatures, const std::vector<Vec3>& candidates,
                               const NodeGrid& copied, const std::function<double(const Vec3&)>& clearance,
                               const std::function<bool(const Vec3&)>& refill);

// A copied boundary node within kTolerance of the modified model's boundary
// goes onto it, as a mesh from scratch projects its boundary nodes: a face
// node to its closest boundary point, an edge node to the closest point of
// the model edge whose sample lies nearest. Left where they were, the copies
// of a face that moved by less than kTolerance would lie that far inside it,
// beside the seeds and free nodes projected onto it, and make slivers
// (docs/decisions/0019). Returns each boundary copy's closest boundary point
// from where it was (for freeCopiedNodes).
std::vector<BoundaryPoint> snapCopiesOntoBoundary(const Domain& domain, double spacing, std::vector<Node>& copied);

// The corners of the modified model: a copied corner at one stays (fixed);
// copied corners that are none any more are freed; the corners no copy
// supplies are added (fixed) after the copies.
void placeCorners(const Domain& domain, double spacing, std::vector<Node>& copied, std::vector<Node>& added);

}  // namespace featc::mesh
