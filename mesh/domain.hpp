// The domain (as in CGAL Mesh_3): all the mesher knows of the geometry.
// A DomainSource is what session/ hands the mesher for one solid: its
// volume, its boundary triangulated for a node spacing, and its features.
// From it the mesher builds a Domain at the spacing it meshes at: "is this
// point inside", "closest boundary point, its normal and design face", the
// closest point on a model edge, the boundary samples tagged with the design
// face or model edge they sample, and "which feature's material is this
// point". CGAL and TetGen stay in the .cpp files; the mesher sees no kernel.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/boundary.hpp"
#include "mesh/failure.hpp"
#include "mesh/subdomains.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// A boundary (quadrature) sample: its position, the area (face samples) or
// length (edge samples) it covers, and the design face id or curve index
// (into boundary().curves) it belongs to.
struct Sample {
  Vec3 p{0, 0, 0};
  double measure = 0;
  std::uint32_t entity = 0;
};

struct BoundaryPoint {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};  // outward unit normal of the boundary there
  std::uint32_t face = 0;  // design face id
  double distance = 0;
};

struct DomainOptions {
  double spacing = 0;                  // target node spacing h, model units (> 0)
  double samplesPerBoundaryNode = 10;  // samples around each boundary node (thesis 4.5)
  // The spacing at a point, at most `spacing`, that the samples follow (a
  // sizing field); unset: `spacing` everywhere.
  std::function<double(const Vec3&)> localSpacing;
};

// A solid to mesh, as its owner (session/) presents it to the mesher.
class DomainSource {
 public:
  virtual ~DomainSource() = default;
  // No material: everything was cut away.
  virtual bool empty() const = 0;
  // Model units³.
  virtual double volume() const = 0;
  // The boundary triangulated finely enough for a node spacing h (model
  // units), or why it cannot be.
  virtual BoundaryResult boundary(double spacing) const = 0;
  // The model's features, in declaration order: which one's material a
  // point is, and their names.
  virtual const Subdomains& subdomains() const = 0;
};

class BoundaryPatch;

class Domain {
 public:
  struct Impl;  // domain.cpp
  struct Samples {
    std::vector<Sample> face, edge;
  };
  Domain(std::shared_ptr<const Impl> impl, std::shared_ptr<const Samples> samples)
      : impl_(std::move(impl)), samples_(std::move(samples)) {}

  // The same domain with its boundary sampled for other options (the
  // spacing of a sizing field); the control mesh and the boundary are shared.
  Domain resampled(const DomainOptions& options) const;

  // Inside the control mesh (TetGen's tetrahedralisation of the boundary).
  bool inside(const Vec3& p) const;
  BoundaryPoint closestBoundaryPoint(const Vec3& p) const;
  // The triangles meeting the cube of half-width `halfWidth` about `centre`.
  BoundaryPatch patchAround(const Vec3& centre, double halfWidth) const;
  // The closest point of model edge boundary().curves[curve].
  Vec3 closestOnCurve(std::uint32_t curve, const Vec3& p) const;

  const std::vector<Sample>& faceSamples() const;
  const std::vector<Sample>& edgeSamples() const;
  const std::vector<Vec3>& corners() const;
  const BoundaryTriangulation& boundary() const;
  // The feature whose material p is (the last-declared additive feature
  // holding it, within a millionth of the spacing), or for a point outside
  // the model the additive feature it lies closest to.
  SubdomainId subdomainAt(const Vec3& p) const;
  const Subdomains& subdomains() const;
  Box3 box() const;
  double controlVolume() const;     // volume of the control mesh
  std::size_t controlTets() const;  // its element count

 private:
  std::shared_ptr<const Impl> impl_;
  std::shared_ptr<const Samples> samples_;
};

// The boundary triangles that meet a box around a point, for the many
// closest-point searches a node's trial moves make around it: a search over
// a few triangles instead of the whole boundary's tree. It answers only when
// no triangle outside the box can be closer than the one it found.
class BoundaryPatch {
 public:
  std::optional<BoundaryPoint> closest(const Vec3& p) const;

 private:
  friend class Domain;
  std::shared_ptr<const Domain::Impl> impl_;
  Vec3 centre_{0, 0, 0};
  double halfWidth_ = 0;
  std::vector<std::size_t> triangles_;  // in increasing order
  std::vector<Box3> boxes_;              // per triangle of triangles_
};

// Closest boundary points of a run of points that mostly lie near the one
// before: searched in the patch of half-width `halfWidth` around an earlier
// point of the run while it answers, in a patch around the point when it
// does not, and in the whole boundary when neither can.
class BoundarySearch {
 public:
  BoundarySearch(const Domain& domain, double halfWidth) : domain_(&domain), halfWidth_(halfWidth) {}
  BoundaryPoint closest(const Vec3& p);

 private:
  const Domain* domain_;
  double halfWidth_;
  std::optional<BoundaryPatch> patch_;
};

struct DomainResult {
  std::optional<Domain> domain;
  std::optional<MeshFailure> failure;  // when domain is empty
};

DomainResult makeDomain(BoundaryTriangulation boundary, Subdomains subdomains, const DomainOptions& options);

}  // namespace featc::mesh
