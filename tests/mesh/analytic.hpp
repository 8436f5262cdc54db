// Analytic domains for the mesher's own tests, which see no kernel: a box's
// boundary triangulated as a BRep triangulator does (two triangles a face,
// twelve straight model edges, eight corners), and a box made of two
// features side by side as a DomainSource.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/boundary.hpp"
#include "mesh/domain.hpp"

namespace featc::test {

// The box [0, size]: faces 0..5 are -x, +x, -y, +y, -z, +z.
inline BoundaryTriangulation boxBoundary(const Vec3& size) {
  BoundaryTriangulation b;
  for (int corner = 0; corner < 8; ++corner)
    b.points.push_back({corner & 1 ? size[0] : 0, corner & 2 ? size[1] : 0, corner & 4 ? size[2] : 0});
  // Each face's corners counter-clockwise seen from outside.
  const std::array<std::array<std::uint32_t, 4>, 6> faces{{
      {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    const auto& q = faces[f];
    b.triangles.push_back({q[0], q[1], q[2]});
    b.triangles.push_back({q[0], q[2], q[3]});
    b.triangleFace.insert(b.triangleFace.end(), {f, f});
  }
  const std::array<std::array<std::uint32_t, 2>, 12> edges{{
      {0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  for (std::uint32_t e = 0; e < edges.size(); ++e) b.curves.push_back({e, {edges[e][0], edges[e][1]}});
  for (std::uint32_t c = 0; c < 8; ++c) b.corners.push_back(c);
  b.faceCount = 6;
  return b;
}

// One additive box feature over [from, to], named `name`.
inline mesh::SubdomainExtent boxFeature(std::string name, const Vec3& from, const Vec3& to) {
  mesh::SubdomainExtent e;
  e.name = std::move(name);
  e.frame.origin = from;
  e.local = {{0, 0, 0}, to - from};
  return e;
}

// The box [0, size] as two features: `left` below x = size[0] / 2, `right` above.
class TwoBoxes : public mesh::DomainSource {
 public:
  explicit TwoBoxes(const Vec3& size) : size_(size) {
    double half = 0.5 * size[0];
    subdomains_ = {boxFeature("left", {0, 0, 0}, {half, size[1], size[2]}),
                   boxFeature("right", {half, 0, 0}, size)};
  }
  bool empty() const override { return false; }
  double volume() const override { return size_[0] * size_[1] * size_[2]; }
  BoundaryResult boundary(double) const override { return {boxBoundary(size_), ""}; }
  const mesh::Subdomains& subdomains() const override { return subdomains_; }

 private:
  Vec3 size_;
  mesh::Subdomains subdomains_;
};

// The domain of the box [0, size] at node spacing h, one feature.
inline mesh::Domain boxDomain(const Vec3& size, double spacing) {
  auto made = mesh::makeDomain(boxBoundary(size), {boxFeature("box", {0, 0, 0}, size)}, {spacing, 10});
  if (!made.domain) throw std::runtime_error(made.failure->message);
  return *made.domain;
}

}  // namespace featc::test
