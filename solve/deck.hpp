// The CalculiX input deck (.inp) of an analysis view's mesh (docs/solve.md):
// quadratic elements by feature (C3D10 tets, S6 shells, B32R beams), the
// sections the abstraction dropped (shell thickness, beam cross-section),
// materials, and the supports and loads of LANGUAGE.md 5.4 applied through
// node sets and surfaces named after their entities, found by the mesh's
// names (a solid's face, a plate's edge, a beam's end) or its feature's
// elements (a mid-surface, a beam's axis); by proximity to their place only
// where the mesh names none.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "solve/problem.hpp"
#include "solve/quadratic.hpp"

namespace featc::solve {

// The nodes of an entity the script's analysis features name, as the deck's
// node set of that name holds them.
struct EntityNodes {
  std::string set;                    // `E3_rail_l_top`
  std::vector<std::uint32_t> nodes;   // mesh node indices, sorted
  bool byProximity = false;           // found near the entity's place: the mesh does not name it
};

struct Deck {
  std::string text;  // the .inp file
  // Per element number - 1 (tets, then triangles, then segments): its feature.
  std::vector<std::uint32_t> elementFeature;
  std::vector<std::string> featureNames;
  std::vector<EntityNodes> entities;  // per entity its directives name
};

struct DeckResult {
  std::optional<Deck> deck;  // empty when diagnostics has errors
  Diagnostics diagnostics;
};

// The deck of `problem` over the mesh of its analysis view. Errors (at the directive or feature concerned): a meshed feature
// without a material, elements that do not fit the feature's abstraction (a
// plate meshed with tets, ...), an entity on which no node of its feature's
// elements lies, a model without any support.
DeckResult calculixDeck(const Problem& problem, const QuadraticMesh& mesh);

}  // namespace featc::solve
