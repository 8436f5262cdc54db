// Which features hold a point, evaluated exactly from their boxes and
// cylinders: the owners and nature at a point that remeshing asks once per
// node (thesis 6.3), and the feature whose material a point is, which every
// tet gets as its attribute.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mesh/subdomains.hpp"

namespace featc::mesh {

// Of the node spacing: a tet's feature and the feature named in a failure
// are asked at boundary points, which carry the rounding of the boundary's
// triangulation, so a point this close outside a feature lies on it.
inline constexpr double kMaterialTolerance = 1e-6;

class SubdomainQuery {
 public:
  // `tolerance` (model units, default 0): a point that close outside a
  // feature's extent still counts as in it. Features that own no points
  // (SubdomainExtent::ownsPoints) hold none.
  explicit SubdomainQuery(const Subdomains& subdomains, double tolerance = 0);

  // The features whose closed extent holds `p`, in declaration order.
  void owners(const Vec3& p, std::vector<SubdomainId>& out) const;
  // The nature of the last-declared owner; empty outside every feature.
  std::optional<Nature> natureAt(const Vec3& p) const;
  // natureAt(p) from owners(p), without searching again.
  std::optional<Nature> natureOf(const std::vector<SubdomainId>& owners) const;
  // The feature whose material p is: the last-declared additive owner (a
  // subtractive owner does not decide: an earlier feature holds the material
  // around its cut), else the additive feature p lies closest outside of,
  // the later of equals (a point on the material's boundary): the rule by
  // which the design's booleans decide overlaps (LANGUAGE.md section 3), for
  // a mesh element's feature. SubdomainId{0} when no feature is additive.
  SubdomainId materialAt(const Vec3& p) const;

 private:
  struct LocalExtent {
    Rotation toLocal;  // the transpose of the feature's rotation
    Vec3 origin;
    ExtentShape shape;
    Box3 local;
    Nature nature;
    // The world box, widened by twice the tolerance (more than a rotated
    // box's margins need): a point beyond it is not held, with no rotation.
    // Empty for a feature that owns no points.
    Box3 world;
  };
  static Vec3 localPoint(const LocalExtent& extent, const Vec3& p);
  bool holds(const LocalExtent& extent, const Vec3& p) const;
  // How far p lies outside the extent (0 or less: inside), model units.
  static double outside(const LocalExtent& extent, const Vec3& p);
  const std::vector<std::uint32_t>& candidates(const Vec3& p) const;

  std::vector<LocalExtent> extents_;   // indexed by SubdomainId
  std::vector<std::uint32_t> owning_;  // the features that own points, in declaration order
  double tolerance_ = 0;
  // A uniform grid over the features' world boxes; each bin lists, in
  // declaration order, the features whose box meets it.
  // Bins are found by multiplying (a division per axis cost a mesh's
  // attributes a sixth of their time), the same way for the features' boxes
  // as for the points asked about.
  Vec3 gridMin_{0, 0, 0}, binsPerUnit_{1, 1, 1};
  std::array<int, 3> bins_{1, 1, 1};
  std::vector<std::vector<std::uint32_t>> grid_;
  std::vector<std::uint32_t> none_;
};

}  // namespace featc::mesh
