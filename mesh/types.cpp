#include "mesh/types.hpp"

#include <cstring>

namespace featc::mesh {

namespace {

// FNV-1a over 64-bit words, byte by byte.
class Fingerprint {
 public:
  void mix(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFF;
      h_ *= 1099511628211ULL;
    }
  }
  void points(const std::vector<Vec3>& points) {
    for (const Vec3& p : points)
      for (double x : p) {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        mix(bits);
      }
  }
  template <std::size_t N>
  void elements(const std::vector<std::array<std::uint32_t, N>>& elements) {
    for (const auto& e : elements)
      for (std::uint32_t v : e) mix(v);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

}  // namespace

bool isBoundary(NodeKind kind) { return kind != NodeKind::Interior; }

std::uint64_t TetMesh::fingerprint() const {
  Fingerprint f;
  f.points(points);
  f.elements(tets);
  return f.value();
}

std::uint64_t MixedMesh::fingerprint() const {
  Fingerprint f;
  f.points(points);
  f.elements(tets);
  f.elements(triangles);
  f.elements(segments);
  return f.value();
}

MixedMesh mixedMeshOf(const TetMesh& tets) {
  MixedMesh mesh;
  mesh.points = tets.points;
  mesh.tets = tets.tets;
  mesh.tetFeature = tets.tetFeature;
  mesh.featureNames = tets.featureNames;
  mesh.boundaryTriangles = tets.boundaryTriangles;
  mesh.boundaryFace = tets.triangleFace;
  mesh.faceNames = tets.faceNames;
  return mesh;
}

}  // namespace featc::mesh
