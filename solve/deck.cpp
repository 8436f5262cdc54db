#include "solve/deck.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/number.hpp"

namespace featc::solve {

namespace {

// A piece of an entity that carries a share of a load spread over it: a
// boundary face of a tet, a shell triangle, an edge of one, a beam segment or
// a single node. `element` and `face` name it for a pressure.
struct Facet {
  std::vector<std::uint32_t> nodes;  // corners first, then mid-edge nodes
  std::uint32_t element = 0;         // deck element number
  int face = 0;                      // tet face 1..4 (CalculiX numbering), 0 for a shell
};

// CalculiX's tet faces: 1-2-3, 1-4-2, 2-4-3, 3-4-1, with the mid-edge nodes
// of their edges (indices into a C3D10's node list).
constexpr std::array<std::array<int, 6>, 4> kTetFaces{{
    {0, 1, 2, 4, 5, 6}, {0, 3, 1, 7, 8, 4}, {1, 3, 2, 8, 9, 5}, {2, 3, 0, 9, 7, 6}}};

// Node weights of a load spread evenly over facets, summing to 1: a
// quadratic line carries 1/6, 4/6, 1/6 of its length at its end, middle and
// end nodes; a quadratic triangle a third of its area at each mid-edge node
// and nothing at its corners; a lone node all of its share.
std::map<std::uint32_t, double> evenWeights(const std::vector<Facet>& facets,
                                            const std::vector<Vec3>& points) {
  std::map<std::uint32_t, double> weight;
  for (const auto& f : facets) {
    if (f.nodes.size() == 1) {
      weight[f.nodes[0]] += 1;
    } else if (f.nodes.size() == 3) {  // end, end, middle
      double length = distance(points[f.nodes[0]], points[f.nodes[1]]);
      weight[f.nodes[0]] += length / 6;
      weight[f.nodes[1]] += length / 6;
      weight[f.nodes[2]] += 4 * length / 6;
    } else {
      const Vec3 &a = points[f.nodes[0]], &b = points[f.nodes[1]], &c = points[f.nodes[2]];
      double area = 0.5 * norm(cross(b - a, c - a));
      for (int k = 3; k < 6; ++k) weight[f.nodes[k]] += area / 3;
    }
  }
  double total = 0;
  for (const auto& [node, w] : weight) total += w;
  for (auto& [node, w] : weight) w /= total;
  return weight;
}

std::string number(double v) { return formatNumber(v, 12); }

// CalculiX names are case-insensitive: the feature index keeps two features
// that differ only in case apart.
std::string elementSetName(std::uint32_t feature, const std::string& name) {
  return "E" + std::to_string(feature) + "_" + name;
}

// An entity's sets (nodes, and the element faces a pressure takes): the
// feature index keeps them apart as elementSetName does, and `.` and `#`,
// which CalculiX names may not hold, become `_`: `E3_rail_l_top`.
std::string entitySetName(std::uint32_t feature, const std::string& entity) {
  std::string name = elementSetName(feature, entity);
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
}

// Whether a face name is the entity's: `base.top`, or a part of it, `base.top#2`.
bool namesEntity(const std::string& faceName, const std::string& entity) {
  return faceName.compare(0, entity.size(), entity) == 0 &&
         (faceName.size() == entity.size() || faceName[entity.size()] == '#');
}

// The nodes and facets an entity's directives act on, found once per entity.
struct EntitySet {
  std::string name;                   // entitySetName
  std::vector<std::uint32_t> nodes;   // sorted
  std::vector<Facet> facets;
  bool byProximity = false;           // found near the entity's place: the mesh does not name it
};

// Up to 16 numbers a line, as CalculiX reads set members.
void writeMembers(std::ostream& out, const std::vector<std::uint32_t>& numbers) {
  for (std::size_t i = 0; i < numbers.size(); ++i)
    out << numbers[i] << (i + 1 == numbers.size() || i % 16 == 15 ? "\n" : ", ");
}

class DeckBuilder {
 public:
  DeckBuilder(const Problem& p, const QuadraticMesh& m, DeckResult& result) : p_(p), m_(m), result_(result) {}

  void build() {
    collectElements();
    checkAbstractions();
    result_.diagnostics.append(missingForSolve(p_));
    checkNoShellOnSolid();
    if (result_.diagnostics.hasErrors()) return;
    orientShells();
    measureElementSizes();
    for (const auto& s : p_.supports) addSupport(s);
    for (const auto& l : p_.loads) addLoad(l);
    if (!result_.diagnostics.hasErrors()) checkEveryPartHeld();
    if (result_.diagnostics.hasErrors()) return;
    result_.deck = Deck{text(), elementFeature_, m_.featureNames, entityNodes()};
  }

 private:
  enum class Kind { Tet, Triangle, Segment };

  void collectElements() {
    auto add = [&](Kind kind, const std::vector<std::uint32_t>& features) {
      for (std::uint32_t f : features) {
        if (f >= p_.parts.size()) throw std::logic_error("a mesh element of an unknown feature");
        elementFeature_.push_back(f);
        elementKind_.push_back(kind);
      }
    };
    add(Kind::Tet, m_.tetFeature);
    add(Kind::Triangle, m_.triangleFeature);
    add(Kind::Segment, m_.segmentFeature);
    for (std::uint32_t f : elementFeature_) meshed_.insert(f);
    nodesOf_.assign(p_.parts.size(), {});
    for (std::size_t i = 0; i < elementFeature_.size(); ++i)
      for (std::uint32_t n : elementNodes(i)) nodesOf_[elementFeature_[i]].push_back(n);
    for (auto& nodes : nodesOf_) {
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    }
    structural_.assign(m_.points.size(), false);
    for (std::size_t i = m_.tets.size(); i < elementFeature_.size(); ++i)
      for (std::uint32_t n : elementNodes(i)) structural_[n] = true;
  }

  std::vector<std::uint32_t> elementNodes(std::size_t i) const {
    std::size_t t = m_.tets.size(), s = t + m_.triangles.size();
    if (i < t) return {m_.tets[i].begin(), m_.tets[i].end()};
    if (i < s) return {m_.triangles[i - t].begin(), m_.triangles[i - t].end()};
    return {m_.segments[i - s].begin(), m_.segments[i - s].end()};
  }

  // An element's nodes as the deck lists them: shells oriented.
  std::vector<std::uint32_t> deckNodes(std::size_t i) const {
    if (elementKind_[i] != Kind::Triangle) return elementNodes(i);
    const auto& t = shells_[i - m_.tets.size()];
    return {t.begin(), t.end()};
  }

  // A plate is meshed with shell triangles, a beam with segments, a solid
  // with tets; anything else has no section CalculiX could give it.
  void checkAbstractions() {
    std::set<std::pair<std::uint32_t, Kind>> reported;
    for (std::size_t i = 0; i < elementFeature_.size(); ++i) {
      std::uint32_t f = elementFeature_[i];
      Kind kind = elementKind_[i];
      PartKind a = p_.parts[f].kind;
      Kind expected = a == PartKind::Plate ? Kind::Triangle
                      : a == PartKind::Beam ? Kind::Segment
                                            : Kind::Tet;
      bool carries = a != PartKind::Omitted && p_.parts[f].additive;
      if ((kind == expected && carries) || !reported.insert({f, kind}).second) continue;
      static constexpr const char* kNames[] = {"tetrahedra", "triangles", "segments"};
      const Part& feature = p_.parts[f];
      result_.diagnostics.error(
          "unsupported-element", feature.nameRange,
          "'" + feature.name + "' is " +
              (carries ? "a " + std::string(toString(a))
                       : std::string(a == PartKind::Omitted ? "omitted" : "subtractive")) +
              " in the analysis view but its mesh has " + kNames[static_cast<int>(kind)] +
              ": CalculiX has no section for that (solids take tetrahedra, plates triangles, "
              "beams segments)");
    }
  }

  // CalculiX expands a shell or beam into solids and joins its nodes to a
  // genuine solid's by their displacements only: the junction is a hinge
  // (docs/solve.md, measured: a rib plate on a block turned freely, 1e10 mm).
  void checkNoShellOnSolid() {
    std::vector<bool> ofTets(m_.points.size(), false);
    for (const auto& t : m_.tets)
      for (std::uint32_t n : t) ofTets[n] = true;
    std::set<std::uint32_t> reported;
    for (std::size_t i = m_.tets.size(); i < elementFeature_.size(); ++i) {
      std::uint32_t f = elementFeature_[i];
      auto nodes = elementNodes(i);
      if (std::none_of(nodes.begin(), nodes.end(), [&](std::uint32_t n) { return ofTets[n]; }) ||
          !reported.insert(f).second)
        continue;
      const Part& feature = p_.parts[f];
      std::string kind(toString(feature.kind));
      result_.diagnostics.error(
          "unsupported-element", feature.nameRange,
          "'" + feature.name + "' is a " + kind + " meeting a solid: CalculiX joins " + kind +
              "s to solids by their displacements only, a hinge that passes no moment; keep '" +
              feature.name + "' 3D (`keep " + feature.name + ";`) to solve this model");
    }
  }

  Vec3 plateNormal(std::uint32_t f) const {
    Vec3 local{0, 0, 0};
    local[p_.parts[f].axis] = 1;
    return p_.parts[f].frame.directionToWorld(local);
  }

  // Every shell of a plate with its normal along the plate's local dropped
  // axis, so that CalculiX's nodal normals (averaged over the elements at a
  // node) never cancel and a pressure's sign is known.
  void orientShells() {
    shells_ = m_.triangles;
    for (std::size_t i = 0; i < shells_.size(); ++i) {
      auto& t = shells_[i];
      const Vec3 &a = m_.points[t[0]], &b = m_.points[t[1]], &c = m_.points[t[2]];
      if (dot(cross(b - a, c - a), plateNormal(m_.triangleFeature[i])) >= 0) continue;
      t = {t[0], t[2], t[1], t[5], t[4], t[3]};
    }
  }

  // A part of the mesh (elements joined through shared nodes) without a
  // fixed node would move freely: CalculiX then answers with zeros or
  // garbage rather than an error, so each feature of such a part is named.
  void checkEveryPartHeld() {
    std::vector<std::uint32_t> parent(m_.points.size());
    for (std::uint32_t n = 0; n < parent.size(); ++n) parent[n] = n;
    auto root = [&](std::uint32_t n) {
      while (parent[n] != n) n = parent[n] = parent[parent[n]];
      return n;
    };
    for (std::size_t i = 0; i < elementFeature_.size(); ++i) {
      auto nodes = elementNodes(i);
      for (std::uint32_t n : nodes) parent[root(n)] = root(nodes[0]);
    }
    std::set<std::uint32_t> held;
    for (std::uint32_t n : fixed_) held.insert(root(n));
    std::set<std::uint32_t> reported;
    for (std::size_t i = 0; i < elementFeature_.size(); ++i) {
      std::uint32_t f = elementFeature_[i];
      if (held.count(root(elementNodes(i)[0])) || !reported.insert(f).second) continue;
      const Part& feature = p_.parts[f];
      result_.diagnostics.error("unsupported-part", feature.nameRange,
                                "'" + feature.name + "' is not joined to any support in the analysis "
                                "view's mesh: nothing holds it (does a gap separate it from the "
                                "rest? add a `fix` on it)");
    }
  }

  // Per feature the median corner-to-corner edge length: the scale of the
  // tolerance with which nodes are found on an entity.
  void measureElementSizes() {
    std::vector<std::vector<double>> lengths(p_.parts.size());
    for (std::size_t i = 0; i < elementFeature_.size(); ++i) {
      auto nodes = elementNodes(i);
      std::size_t corners = elementKind_[i] == Kind::Tet ? 4 : elementKind_[i] == Kind::Triangle ? 3 : 1;
      if (elementKind_[i] == Kind::Segment) {
        lengths[elementFeature_[i]].push_back(distance(m_.points[nodes[0]], m_.points[nodes[2]]));
        continue;
      }
      for (std::size_t a = 0; a < corners; ++a)
        for (std::size_t b = a + 1; b < corners; ++b)
          lengths[elementFeature_[i]].push_back(distance(m_.points[nodes[a]], m_.points[nodes[b]]));
    }
    size_.assign(lengths.size(), 0);
    for (std::size_t f = 0; f < lengths.size(); ++f) {
      auto& l = lengths[f];
      if (l.empty()) continue;
      std::nth_element(l.begin(), l.begin() + l.size() / 2, l.end());
      size_[f] = l[l.size() / 2];
    }
  }

  // A hundredth of an element: far below the distance of any node off the
  // entity, far above the rounding of nodes placed on it.
  double tolerance(std::uint32_t f) const { return 0.01 * size_[f]; }

  std::vector<std::uint32_t> nodesOn(const Entity& at) const {
    std::vector<std::uint32_t> found;
    for (std::uint32_t n : nodesOf_[at.part])
      if (at.region.contains(m_.points[n], tolerance(at.part))) found.push_back(n);
    return found;
  }

  // The facets of the entity's feature whose corners all lie on the entity.
  std::vector<Facet> facetsOn(const Entity& at, const std::vector<std::uint32_t>& on) const {
    std::vector<bool> isOn(m_.points.size(), false);
    for (std::uint32_t n : on) isOn[n] = true;
    auto allOn = [&](std::initializer_list<std::uint32_t> nodes) {
      return std::all_of(nodes.begin(), nodes.end(), [&](std::uint32_t n) { return isOn[n]; });
    };
    std::vector<Facet> facets;
    std::uint32_t f = at.part;
    std::size_t tets = m_.tets.size(), triangles = m_.triangles.size();
    switch (at.role) {
      case EntityRole::Face:
        for (std::size_t i = 0; i < tets; ++i) {
          if (m_.tetFeature[i] != f) continue;
          const auto& t = m_.tets[i];
          for (int k = 0; k < 4; ++k) {
            const auto& face = kTetFaces[k];
            if (!allOn({t[face[0]], t[face[1]], t[face[2]]}) || !boundaryFace(t, face)) continue;
            std::vector<std::uint32_t> nodes;
            for (int j : face) nodes.push_back(t[j]);
            facets.push_back({nodes, static_cast<std::uint32_t>(i + 1), k + 1});
          }
        }
        break;
      case EntityRole::Edge:
        for (std::size_t i = 0; i < triangles; ++i) {
          const auto& t = shells_[i];
          if (m_.triangleFeature[i] != f) continue;
          for (int k = 0; k < 3; ++k)
            if (allOn({t[k], t[(k + 1) % 3]})) facets.push_back({{t[k], t[(k + 1) % 3], t[3 + k]}, 0, 0});
        }
        break;
      case EntityRole::EndPoint:
        for (std::uint32_t n : on) facets.push_back({{n}, 0, 0});
        break;
      case EntityRole::MidSurface:
      case EntityRole::Axis:
        throw std::logic_error("a mid-surface or an axis is its feature's elements, never found by proximity");
    }
    return facets;
  }

  // A tet face no other tet shares: on the boundary of the solids.
  bool boundaryFace(const std::array<std::uint32_t, 10>& t, const std::array<int, 6>& face) const {
    if (faceCount_.empty()) countTetFaces();
    return faceCount_.at(faceKey(t[face[0]], t[face[1]], t[face[2]])) == 1;
  }

  static std::array<std::uint32_t, 3> faceKey(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::array<std::uint32_t, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    return key;
  }

  void countTetFaces() const {
    for (const auto& t : m_.tets)
      for (const auto& face : kTetFaces) ++faceCount_[faceKey(t[face[0]], t[face[1]], t[face[2]])];
  }

  // The facets of a solid's face entity from the mesh's face names: the
  // boundary tet faces on a design face named after it, of its feature's
  // tets unless the face is the feature's alone (a tet at a junction may
  // take its neighbour's feature).
  std::vector<Facet> namedFacets(const Entity& at) const {
    if (designFaceOf_.empty())
      for (std::size_t i = 0; i < m_.boundaryTriangles.size(); ++i) {
        const auto& t = m_.boundaryTriangles[i];
        designFaceOf_[faceKey(t[0], t[1], t[2])] = m_.boundaryFace[i];
      }
    std::string feature = m_.featureNames[at.part] + ".";
    auto isEntity = [&](std::uint32_t face, bool ofFeature) {
      const auto& names = m_.faceNames[face];
      bool named = std::any_of(names.begin(), names.end(), [&](const auto& n) { return namesEntity(n, at.name); });
      bool alone = std::all_of(names.begin(), names.end(), [&](const auto& n) { return n.rfind(feature, 0) == 0; });
      return named && (ofFeature || alone);
    };
    std::vector<Facet> facets;
    for (std::size_t i = 0; i < m_.tets.size(); ++i) {
      const auto& t = m_.tets[i];
      for (int k = 0; k < 4; ++k) {
        const auto& face = kTetFaces[k];
        auto found = designFaceOf_.find(faceKey(t[face[0]], t[face[1]], t[face[2]]));
        if (found == designFaceOf_.end() || !isEntity(found->second, m_.tetFeature[i] == at.part)) continue;
        std::vector<std::uint32_t> nodes;
        for (int j : face) nodes.push_back(t[j]);
        facets.push_back({nodes, static_cast<std::uint32_t>(i + 1), k + 1});
      }
    }
    return facets;
  }

  static std::vector<std::uint32_t> nodesOfFacets(const std::vector<Facet>& facets) {
    std::vector<std::uint32_t> nodes;
    for (const auto& f : facets) nodes.insert(nodes.end(), f.nodes.begin(), f.nodes.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
  }

  static bool anyNamed(const std::vector<std::vector<std::string>>& names) {
    return std::any_of(names.begin(), names.end(), [](const auto& n) { return !n.empty(); });
  }

  static bool namesTheEntity(const std::vector<std::string>& names, const std::string& entity) {
    return std::any_of(names.begin(), names.end(), [&](const auto& n) { return namesEntity(n, entity); });
  }

  // A plate's edge from the mesh's named edges: its segments (end, end, middle).
  std::vector<Facet> namedEdgeFacets(const Entity& at) const {
    std::vector<Facet> facets;
    for (std::size_t i = 0; i < m_.edgeSegments.size(); ++i)
      if (namesTheEntity(m_.edgeNames.at(m_.edgeSegmentEdge[i]), at.name)) {
        const auto& s = m_.edgeSegments[i];
        facets.push_back({{s[0], s[2], s[1]}, 0, 0});
      }
    return facets;
  }

  // A beam's end point from the mesh's named vertices.
  std::vector<Facet> namedVertexFacets(const Entity& at) const {
    std::vector<Facet> facets;
    for (std::size_t i = 0; i < m_.vertexNodes.size(); ++i)
      if (namesTheEntity(m_.vertexNames.at(m_.vertexNodeVertex[i]), at.name)) facets.push_back({{m_.vertexNodes[i]}, 0, 0});
    return facets;
  }

  // A plate's mid-surface is its shells, a beam's axis its segments.
  std::vector<Facet> featureFacets(const Entity& at) const {
    std::vector<Facet> facets;
    std::size_t tets = m_.tets.size();
    if (at.role == EntityRole::MidSurface) {
      for (std::size_t i = 0; i < shells_.size(); ++i)
        if (m_.triangleFeature[i] == at.part)
          facets.push_back({{shells_[i].begin(), shells_[i].end()}, static_cast<std::uint32_t>(tets + i + 1), 0});
    } else {
      for (std::size_t i = 0; i < m_.segments.size(); ++i)
        if (m_.segmentFeature[i] == at.part) {
          const auto& s = m_.segments[i];
          facets.push_back({{s[0], s[2], s[1]}, 0, 0});
        }
    }
    return facets;
  }

  // A hole's side where the mesh has no solid faces: a hole through a plate
  // leaves no face, but the plate's inner edge, named after the hole.
  bool isHoleRimInPlate(const Entity& at) const {
    return at.role == EntityRole::Face && !p_.parts[at.part].additive && m_.faceNames.empty();
  }

  // The entity's facets as the mesh gives them, by its names (a solid's
  // face, a plate's edge, a beam's end) or its feature's elements (a
  // mid-surface, a beam's axis); none where the mesh names no such entity
  // (a mesh of unnamed geometry, a disc's centre).
  std::optional<std::vector<Facet>> facetsFromMesh(const Entity& at) const {
    switch (at.role) {
      case EntityRole::Face:
        if (isHoleRimInPlate(at)) return namedEdgeFacets(at);
        if (m_.faceNames.empty()) return std::nullopt;
        return namedFacets(at);
      case EntityRole::Edge:
        if (!anyNamed(m_.edgeNames)) return std::nullopt;
        return namedEdgeFacets(at);
      case EntityRole::EndPoint:
        if (!anyNamed(m_.vertexNames) || p_.parts[at.part].kind != PartKind::Beam) return std::nullopt;
        return namedVertexFacets(at);
      case EntityRole::MidSurface:
      case EntityRole::Axis: return featureFacets(at);
    }
    return std::nullopt;
  }

  // The entity's set: as the mesh gives it, else by proximity to the
  // entity's region. None, with an error, when nothing of the mesh lies on
  // it.
  const EntitySet* entitySet(const Entity& at, const SourceRange& range) {
    std::string name = entitySetName(at.part, at.name);
    for (const auto& set : sets_)
      if (set.name == name) return &set;
    EntitySet set{name, {}, {}, false};
    if (auto facets = facetsFromMesh(at)) {
      set.facets = std::move(*facets);
      set.nodes = nodesOfFacets(set.facets);
    } else if (!p_.parts[at.part].additive) {  // no elements of its own to be near
      reportWithoutNodes(at, range, true);
      return nullptr;
    } else {
      set.byProximity = true;
      set.nodes = nodesOn(at);
      if (!set.nodes.empty()) set.facets = facetsOn(at, set.nodes);
    }
    if (set.facets.empty()) {
      reportWithoutNodes(at, range, set.nodes.empty());
      return nullptr;
    }
    sets_.push_back(std::move(set));
    return &sets_.back();
  }

  void reportWithoutNodes(const Entity& at, const SourceRange& range, bool noNode) {
    const std::string& name = at.name;
    if (!p_.parts[at.part].additive) {
      result_.diagnostics.error("entity-without-nodes", range,
                                "'" + name + "' is found by the mesh's names, and nothing in this mesh has that "
                                "name (a hole that cuts no material, or only a beam, leaves no face or edge)");
    } else if (!meshed_.count(at.part)) {
      result_.diagnostics.error("entity-without-nodes", range,
                                "'" + name + "': its feature has no elements in the mesh");
    } else {
      result_.diagnostics.error(
          "entity-without-nodes", range,
          "no " + std::string(noNode ? "node" : "element face or edge") + " of the mesh lies on '" + name +
              "' (the " + std::string(toString(at.role)) + " in the analysis view); is it covered by another feature?");
    }
  }

  void addSupport(const Support& s) {
    const EntitySet* set = entitySet(s.at, s.range);
    if (!set) return;
    if (std::find(supported_.begin(), supported_.end(), set->name) == supported_.end())
      supported_.push_back(set->name);
    for (std::uint32_t n : set->nodes) fixed_.insert(n);
  }

  void addLoad(const Load& l) {
    if (l.kind == Load::Kind::Pressure && isHoleRimInPlate(l.at)) {
      result_.diagnostics.error("load-on-entity", l.range,
                                "a pressure needs a face or a mid-surface; '" + l.at.name +
                                    "' is the rim of a hole through a plate in the analysis view (a force takes it)");
      return;
    }
    const EntitySet* set = entitySet(l.at, l.range);
    if (!set) return;
    if (l.kind == Load::Kind::Force) {
      for (const auto& [node, w] : evenWeights(set->facets, m_.points))
        for (int i = 0; i < 3; ++i) force_[node][i] += w * l.force[i];
      return;
    }
    // A tet face's positive pressure pushes into its tet; a shell's along its
    // normal (measured with ccx 2.20, docs/solve.md). The load pushes along
    // the inward normal of the named face.
    double shellSign = l.at.role == EntityRole::MidSurface && l.at.positiveSide ? -1 : 1;
    pressures_.push_back({set->name, l.at.role == EntityRole::MidSurface, shellSign * l.pressure});
  }

  std::vector<EntityNodes> entityNodes() const {
    std::vector<EntityNodes> entities;
    for (const auto& set : sets_) entities.push_back({set.name, set.nodes, set.byProximity});
    return entities;
  }

  std::string text() const {
    std::ostringstream out;
    out << "** CalculiX deck of " << p_.title << ", written by featc\n";
    out << "** units: the script's (" << p_.units << "); material values as given\n";
    out << "*NODE, NSET=NALL\n";
    for (std::size_t i = 0; i < m_.points.size(); ++i) {
      const Vec3& p = m_.points[i];
      out << i + 1 << ", " << number(p[0]) << ", " << number(p[1]) << ", " << number(p[2]) << "\n";
    }
    writeElements(out);
    writeEntitySets(out);
    writeMaterials(out);
    writeSections(out);
    writeBoundary(out);
    out << "*STEP\n*STATIC\n";
    writeLoads(out);
    out << "*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n";
    return out.str();
  }

  void writeElements(std::ostream& out) const {
    static constexpr const char* kType[] = {"C3D10", "S6", "B32R"};
    for (std::uint32_t f : meshed_) {
      for (int kind = 0; kind < 3; ++kind) {
        bool header = false;
        for (std::size_t i = 0; i < elementFeature_.size(); ++i) {
          if (elementFeature_[i] != f || static_cast<int>(elementKind_[i]) != kind) continue;
          if (!header) {
            out << "*ELEMENT, TYPE=" << kType[kind] << ", ELSET=" << elementSetName(f, m_.featureNames[f]) << "\n";
            header = true;
          }
          out << i + 1;
          for (std::uint32_t n : deckNodes(i)) out << ", " << n + 1;
          out << "\n";
        }
      }
    }
  }

  void writeMaterials(std::ostream& out) const {
    const auto& materials = p_.materials;
    for (std::size_t i = 0; i < materials.size(); ++i) {
      out << "*MATERIAL, NAME=M" << i << "_" << materials[i].name << "\n*ELASTIC\n"
          << number(materials[i].youngsModulus) << ", " << number(materials[i].poissonsRatio) << "\n";
      if (materials[i].density) out << "*DENSITY\n" << number(*materials[i].density) << "\n";
    }
  }

  // The dimensions the abstraction dropped come back as sections: a plate's
  // thickness, a beam's cross-section (its design extent across the axis).
  void writeSections(std::ostream& out) const {
    for (std::uint32_t f : meshed_) {
      const Part& feature = p_.parts[f];
      std::size_t m = *feature.material;
      std::string sets = "ELSET=" + elementSetName(f, feature.name) + ", MATERIAL=M" + std::to_string(m) +
                         "_" + p_.materials[m].name;
      const auto& extent = feature.extent;
      if (feature.kind == PartKind::Plate) {
        out << "*SHELL SECTION, " << sets << "\n" << number(extent[feature.axis]) << "\n";
      } else if (feature.kind == PartKind::Beam) {
        int first = feature.axis == 0 ? 1 : 0, second = feature.axis == 2 ? 1 : 2;
        Vec3 local{0, 0, 0};
        local[first] = 1;
        Vec3 direction = feature.frame.directionToWorld(local);
        out << "*BEAM SECTION, " << sets << ", SECTION=" << (feature.round ? "CIRC" : "RECT") << "\n"
            << number(extent[first]) << ", " << number(extent[second]) << "\n"
            << number(direction[0]) << ", " << number(direction[1]) << ", " << number(direction[2]) << "\n";
      } else {
        out << "*SOLID SECTION, " << sets << "\n";
      }
    }
  }

  // Per entity a node set, and for a pressure the element faces (a
  // surface) or shells (an element set) it pushes on.
  void writeEntitySets(std::ostream& out) const {
    if (sets_.empty()) return;
    out << "** the entities the analysis features name\n";
    for (const auto& set : sets_) {
      out << "*NSET, NSET=" << set.name << "\n";
      std::vector<std::uint32_t> numbers;
      for (std::uint32_t n : set.nodes) numbers.push_back(n + 1);
      writeMembers(out, numbers);
    }
    std::set<std::string> written;
    for (const auto& p : pressures_) {
      if (!written.insert(p.set).second) continue;
      const EntitySet& set = *std::find_if(sets_.begin(), sets_.end(), [&](const auto& s) { return s.name == p.set; });
      if (p.shells) {
        out << "*ELSET, ELSET=" << set.name << "\n";
        std::vector<std::uint32_t> elements;
        for (const auto& f : set.facets) elements.push_back(f.element);
        writeMembers(out, elements);
      } else {
        out << "*SURFACE, NAME=" << set.name << ", TYPE=ELEMENT\n";
        for (const auto& f : set.facets) out << f.element << ", S" << f.face << "\n";
      }
    }
  }

  // Through the supports' node sets; nodes of shells and beams have
  // rotations too, held node by node.
  void writeBoundary(std::ostream& out) const {
    if (fixed_.empty()) return;
    out << "*BOUNDARY\n";
    for (const auto& name : supported_) out << name << ", 1, 3\n";
    for (std::uint32_t n : fixed_)
      if (structural_[n]) out << n + 1 << ", 4, 6\n";
  }

  void writeLoads(std::ostream& out) const {
    if (!force_.empty()) {
      out << "*CLOAD\n";
      for (const auto& [node, f] : force_)
        for (int i = 0; i < 3; ++i)
          if (f[i] != 0) out << node + 1 << ", " << i + 1 << ", " << number(f[i]) << "\n";
    }
    for (const auto& p : pressures_)
      out << (p.shells ? "*DLOAD\n" : "*DSLOAD\n") << p.set << ", P, " << number(p.value) << "\n";
  }

  struct Pressure {
    std::string set;  // the entity's
    bool shells;      // on a plate's mid-surface: an element set, else a surface of tet faces
    double value;
  };

  const Problem& p_;
  const QuadraticMesh& m_;
  DeckResult& result_;
  std::vector<std::uint32_t> elementFeature_;
  std::vector<Kind> elementKind_;
  std::set<std::uint32_t> meshed_;                     // features with elements
  std::vector<std::vector<std::uint32_t>> nodesOf_;    // per feature, sorted
  std::vector<bool> structural_;                       // per node: of a shell or beam
  std::vector<std::array<std::uint32_t, 6>> shells_;   // triangles, oriented
  std::vector<double> size_;                           // per feature
  mutable std::map<std::array<std::uint32_t, 3>, int> faceCount_;
  // Per boundary triangle's corners (sorted) its design face, built at the first face entity.
  mutable std::map<std::array<std::uint32_t, 3>, std::uint32_t> designFaceOf_;
  std::vector<EntitySet> sets_;            // in the order the directives first name them
  std::vector<std::string> supported_;     // the sets of the supports
  std::set<std::uint32_t> fixed_;
  std::map<std::uint32_t, Vec3> force_;
  std::vector<Pressure> pressures_;
};

}  // namespace

DeckResult calculixDeck(const Problem& problem, const QuadraticMesh& mesh) {
  DeckResult result;
  DeckBuilder(problem, mesh, result).build();
  result.diagnostics.sortByLocation();
  return result;
}

}  // namespace featc::solve
