// The CalculiX input deck (.inp) of an analysis view's mesh (docs/solve.md):
// quadratic elements by feature (C3D10 tets, S6 shells, B32R beams), the
// sections the abstraction dropped (shell thickness, beam cross-section),
// materials, and the supports and loads of LANGUAGE.md 5.4 put on the nodes
// and element faces that lie on their entities.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "session/evaluation.hpp"
#include "mesh/types.hpp"

namespace featc::cli {

// The mixed mesh with a node in the middle of every element edge: the
// corners keep their indices, the mid-edge nodes follow. Node orders are
// CalculiX's: a tet's corners then the middles of 12, 23, 31, 14, 24, 34; a
// triangle's corners then 12, 23, 31; a segment's ends with the middle
// between them.
struct QuadraticMesh {
  std::vector<Vec3> points;
  std::size_t cornerCount = 0;  // points[0, cornerCount) are the mixed mesh's nodes
  std::vector<std::array<std::uint32_t, 10>> tets;
  std::vector<std::uint32_t> tetFeature;
  std::vector<std::array<std::uint32_t, 6>> triangles;
  std::vector<std::uint32_t> triangleFeature;
  std::vector<std::array<std::uint32_t, 3>> segments;  // end, middle, end
  std::vector<std::uint32_t> segmentFeature;
  std::vector<std::string> featureNames;

  std::size_t elementCount() const { return tets.size() + triangles.size() + segments.size(); }
};

QuadraticMesh quadraticMesh(const mesh::MixedMesh& mesh);

struct Deck {
  std::string text;  // the .inp file
  // Per element number - 1 (tets, then triangles, then segments): its feature.
  std::vector<std::uint32_t> elementFeature;
  std::vector<std::string> featureNames;
};

struct DeckResult {
  std::optional<Deck> deck;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

// The deck of an evaluation whose analysis view is complete, over the mesh of
// that view. Errors (at the directive or feature concerned): a meshed feature
// without a material, elements that do not fit the feature's abstraction (a
// plate meshed with tets, ...), an entity on which no node of its feature's
// elements lies, a model without any support.
DeckResult calculixDeck(const session::Evaluation& evaluation, const QuadraticMesh& mesh);

}  // namespace featc::cli
