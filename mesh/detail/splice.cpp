// The splice grows two sets until the mesh they leave is conforming:
//  R, the Delaunay tets of the zone that are used, seeded with those that
//    have a new or moved node;
//  X, the previous (mappable) tets they replace.
// The mesh is the previous mappable tets not in X and the tets of R. It is
// conforming when every face of an R tet has across it another R tet, a
// kept previous tet, or nothing inside the model (extraction rule 3), and
// every face of a kept tet whose previous neighbour is not kept has an R tet
// across it or nothing inside the model. Each rule below adds what a face
// that fails that needs; both sets only grow, so the closure ends.
#include "mesh/detail/splice.hpp"

#include <algorithm>
#include <array>

#include "mesh/quality.hpp"
#include "mesh/detail/topology.hpp"
#include "mesh/detail/vtm.hpp"

namespace featc::mesh {

namespace {

constexpr std::int64_t kNone = -1;

bool hasNode(const Tet& t, std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }

bool hasFace(const Tet& t, const Triangle& f) { return hasNode(t, f[0]) && hasNode(t, f[1]) && hasNode(t, f[2]); }

bool sameCycle(const Triangle& a, const Triangle& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

// t, which has the vertices of `outward`, lies on the side `outward`'s
// normal points to: its own outward face there is `outward` reversed.
bool onOuterSide(const Tet& t, const Triangle& outward) {
  for (int k = 0; k < 4; ++k)
    if (t[k] != outward[0] && t[k] != outward[1] && t[k] != outward[2])
      return sameCycle(tetFace(t, k), {outward[0], outward[2], outward[1]});
  return false;
}

bool sameNodes(Tet a, Tet b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

class Splicer {
 public:
  explicit Splicer(const SpliceInput& in)
      : in_(in), previousAt_(in.previousNodes, in.previous), zone_(zoneDelaunay()),
        delaunayAt_(in.points.size(), zone_.tets),
        acrossSlot_(in.previous.size(), kNotSearched), exterior_(zone_.tets.size(), false),
        inR_(zone_.tets.size(), false), inX_(in.previous.size(), false),
        copiedUnmoved_(in.previousNodes, false) {
    for (std::size_t d = 0; d < zone_.tets.size(); ++d) exterior_[d] = outsideByRule3(zone_.tets[d]);
    for (std::uint32_t v : in.previousOf)
      if (v != kNotReused) copiedUnmoved_[v] = true;
  }

  std::optional<Splice> run() {
    seed();
    drain();
    if (aborted_) return std::nullopt;
    Splice s;
    s.extraction = peel();
    collect(s);
    return s;
  }

 private:
  struct Work {
    enum Kind { R, X, K } kind;
    std::size_t index;
  };

  DelaunayTets zoneDelaunay() const {
    std::vector<std::uint32_t> global;
    std::vector<Vec3> at;
    for (std::uint32_t i = 0; i < in_.points.size(); ++i)
      if (in_.zone[i]) {
        global.push_back(i);
        at.push_back(in_.points[i]);
      }
    DelaunayTets zone = delaunayTets(at);
    for (Tet& t : zone.tets)
      for (std::uint32_t& v : t) v = global[v];
    return zone;
  }

  bool allBoundary(const Tet& t) const {
    return in_.boundaryNode[t[0]] && in_.boundaryNode[t[1]] && in_.boundaryNode[t[2]] && in_.boundaryNode[t[3]];
  }
  bool boundaryFace(const Triangle& f) const {
    return in_.boundaryNode[f[0]] && in_.boundaryNode[f[1]] && in_.boundaryNode[f[2]];
  }
  bool outsideByRule3(const Tet& t) const {
    const auto& p = in_.points;
    return allBoundary(t) && !in_.inside(0.25 * (p[t[0]] + p[t[1]] + p[t[2]] + p[t[3]]));
  }
  bool peelCandidate(const Tet& t) const {
    return allBoundary(t) && tetQuality(in_.points, t) < in_.extraction.cleanupQuality;
  }
  bool mappable(std::size_t o) const { return in_.mapped[o][0] != kNotReused; }
  // Previous tet o may have a mappable tet across a face: one of its faces
  // has three previous nodes with unmoved copies, as a mappable tet's nodes
  // all have. Most tets that are not mappable lie where the nodes moved and
  // have two such nodes or fewer: their neighbours need no search.
  bool mayBorderMappable(std::size_t o) const {
    const Tet& t = in_.previous[o];
    return copiedUnmoved_[t[0]] + copiedUnmoved_[t[1]] + copiedUnmoved_[t[2]] + copiedUnmoved_[t[3]] >= 3;
  }
  bool kept(std::size_t o) const { return mappable(o) && !inX_[o]; }
  bool reused(std::uint32_t v) const { return in_.previousOf[v] != kNotReused; }
  bool inCore(const Tet& t) const { return in_.core[t[0]] && in_.core[t[1]] && in_.core[t[2]] && in_.core[t[3]]; }
  bool inZone(const Tet& t) const { return in_.zone[t[0]] && in_.zone[t[1]] && in_.zone[t[2]] && in_.zone[t[3]]; }

  // Previous mappable tets with face f (indices of `points`).
  template <class Visit>
  void previousWithFace(const Triangle& f, Visit visit) const {
    if (!reused(f[0]) || !reused(f[1]) || !reused(f[2])) return;
    previousAt_.around(in_.previousOf[f[0]], [&](std::uint32_t o) {
      if (mappable(o) && hasFace(in_.mapped[o], f)) visit(o);
    });
  }
  // The previous tets across the faces of previous tet o (opposite each
  // vertex), searched once: seeding, the closure and collecting all ask.
  // Two rings tell all four: the tet across a face with t[0] is in t[0]'s
  // ring, the one across the face without it in t[1]'s.
  std::array<std::int64_t, 4> previousAcross(std::size_t o) const {
    std::uint32_t& slot = acrossSlot_[o];
    if (slot != kNotSearched) return across_[slot];
    const Tet& t = in_.previous[o];
    std::array<std::int64_t, 4> found{kNone, kNone, kNone, kNone};
    previousAt_.around(t[0], [&](std::uint32_t n) {
      if (n == o) return;
      std::array<bool, 4> has{};  // of o's nodes t[1..3]
      for (int j = 1; j < 4; ++j) has[j] = hasNode(in_.previous[n], t[j]);
      for (int k = 1; k < 4; ++k) {
        bool acrossK = true;  // n has o's face opposite t[k]
        for (int j = 1; j < 4; ++j) acrossK = acrossK && (j == k || has[j]);
        if (acrossK) found[k] = n;
      }
    });
    previousAt_.around(t[1], [&](std::uint32_t n) {
      if (n != o && hasNode(in_.previous[n], t[2]) && hasNode(in_.previous[n], t[3])) found[0] = n;
    });
    slot = static_cast<std::uint32_t>(across_.size());
    across_.push_back(found);
    return found;
  }
  // The Delaunay tet with face f on f's outer side (or inner side).
  std::int64_t delaunayWithFace(const Triangle& f, bool outer) const {
    if (!in_.zone[f[0]] || !in_.zone[f[1]] || !in_.zone[f[2]]) return kNone;
    std::int64_t found = kNone;
    delaunayAt_.around(f[0], [&](std::uint32_t d) {
      if (hasFace(zone_.tets[d], f) && onOuterSide(zone_.tets[d], f) == outer) found = d;
    });
    return found;
  }
  // The Delaunay tet across the face of tet d opposite vertex k.
  std::int64_t delaunayAcross(std::size_t d, int k) const { return zone_.neighbours[d][k]; }
  bool keptOuter(const Triangle& f) const {
    bool found = false;
    previousWithFace(f, [&](std::uint32_t o) { found = found || (kept(o) && onOuterSide(in_.mapped[o], f)); });
    return found;
  }
  bool rOuter(const Triangle& f) const {
    std::int64_t d = delaunayWithFace(f, true);
    return d != kNone && inR_[static_cast<std::size_t>(d)];
  }

  // `outward`: d is reached across a face of three boundary nodes.
  void addR(std::size_t d, bool outward = false) {
    if (inR_[d] || exterior_[d]) return;
    if (!inCore(zone_.tets[d])) {
      // A tet reaching out of the core across a face of boundary nodes, or
      // a flat one of boundary nodes, spans the outside of the model or a
      // planar face of it, where the zone has no nodes: the face is on the
      // boundary (the boundary check tells). Any other tet there must be
      // one of the triangulation of all nodes, else a larger zone is needed.
      if (outward || peelCandidate(zone_.tets[d])) return;
      if (!in_.delaunay(zone_.tets[d])) {
        aborted_ = true;
        return;
      }
    }
    inR_[d] = true;
    work_.push_back({Work::R, d});
    // The same tet in the previous mesh: it is replaced by itself.
    const Tet& t = zone_.tets[d];
    if (reused(t[0]) && reused(t[1]) && reused(t[2]) && reused(t[3]))
      previousAt_.around(in_.previousOf[t[0]], [&](std::uint32_t o) {
        if (mappable(o) && sameNodes(in_.mapped[o], t)) addX(o);
      });
  }

  // A previous tet beyond the zone has no Delaunay tets to replace it.
  void addX(std::size_t o) {
    if (inX_[o] || !mappable(o)) return;
    if (!inZone(in_.mapped[o])) {
      aborted_ = true;
      return;
    }
    inX_[o] = true;
    work_.push_back({Work::X, o});
    const Tet& t = in_.mapped[o];
    delaunayAt_.around(t[0], [&](std::uint32_t d) {
      if (sameNodes(zone_.tets[d], t)) addR(d);
    });
    // The R tets that may have leant on o across one of its faces: check them again.
    for (int k = 0; k < 4; ++k) {
      Triangle f = tetFace(t, k);
      delaunayAt_.around(f[0], [&](std::uint32_t d) {
        if (inR_[d] && hasFace(zone_.tets[d], f)) work_.push_back({Work::R, d});
      });
    }
  }

  void seed() {
    for (std::size_t d = 0; d < zone_.tets.size(); ++d) {
      const Tet& t = zone_.tets[d];
      // A tet reaching beyond the core spans where the zone has no nodes:
      // it is not one of the triangulation of all nodes.
      if ((!reused(t[0]) || !reused(t[1]) || !reused(t[2]) || !reused(t[3])) && inCore(t)) addR(d);
    }
    // Kept tets beside a previous tet that cannot be kept.
    for (std::size_t o = 0; o < in_.previous.size(); ++o) {
      if (mappable(o) || !mayBorderMappable(o)) continue;
      for (std::int64_t n : previousAcross(o))
        if (n != kNone && mappable(static_cast<std::size_t>(n))) work_.push_back({Work::K, static_cast<std::size_t>(n)});
    }
  }

  void drain() {
    while (!work_.empty() && !aborted_) {
      Work w = work_.back();
      work_.pop_back();
      if (w.kind == Work::R) checkR(w.index);
      else if (w.kind == Work::X) checkX(w.index);
      else checkKept(w.index);
    }
  }

  // Every face of an R tet: a previous tet on the same side overlaps it and
  // goes; across it an R tet or a kept tet, else the Delaunay tet there
  // unless it is outside the model.
  void checkR(std::size_t d) {
    for (int k = 0; k < 4 && !aborted_; ++k) {
      Triangle f = tetFace(zone_.tets[d], k);
      bool keptAcross = false;
      std::vector<std::uint32_t> overlapping;
      previousWithFace(f, [&](std::uint32_t o) {
        if (inX_[o]) return;
        if (onOuterSide(in_.mapped[o], f)) keptAcross = true;
        else overlapping.push_back(o);
      });
      for (std::uint32_t o : overlapping) addX(o);
      std::int64_t n = delaunayAcross(d, k);
      if (n != kNone && inR_[static_cast<std::size_t>(n)]) continue;
      if (keptAcross) continue;
      // Peeling candidates stop the growth among themselves: flat tets on a
      // planar face of the model chain along it, and extraction peels them.
      if (n != kNone && !(peelCandidate(zone_.tets[d]) && peelCandidate(zone_.tets[static_cast<std::size_t>(n)])))
        addR(static_cast<std::size_t>(n), boundaryFace(f));
    }
  }

  void checkX(std::size_t o) {
    for (std::int64_t n : previousAcross(o))
      if (n != kNone && kept(static_cast<std::size_t>(n))) work_.push_back({Work::K, static_cast<std::size_t>(n)});
  }

  // A kept tet's face towards a previous tet that is not kept: an R tet
  // across it, or nothing inside the model; where the Delaunay tets do not
  // have that face the kept tet goes too.
  void checkKept(std::size_t o) {
    if (!kept(o)) return;
    for (int k = 0; k < 4 && !aborted_; ++k) {
      std::int64_t n = previousAcross(o)[k];
      if (n == kNone || kept(static_cast<std::size_t>(n))) continue;
      Triangle f = tetFace(in_.mapped[o], k);
      if (!in_.zone[f[0]] || !in_.zone[f[1]] || !in_.zone[f[2]]) {
        aborted_ = true;
        return;
      }
      std::int64_t across = delaunayWithFace(f, true);
      if (across != kNone) {
        addR(static_cast<std::size_t>(across), boundaryFace(f));  // nothing when it is outside the model
      } else if (delaunayWithFace(f, false) == kNone) {
        addX(o);
        return;
      }
    }
  }

  int openFaces(std::size_t d) const {
    int open = 0;
    for (int k = 0; k < 4; ++k) {
      std::int64_t n = delaunayAcross(d, k);
      if ((n == kNone || !inR_[static_cast<std::size_t>(n)]) && !keptOuter(tetFace(zone_.tets[d], k))) ++open;
    }
    return open;
  }

  // Extraction rules 4 and 5 among the R tets (rules 1-3 are the seeds,
  // the growth and `exterior_`).
  ExtractionStats peel() {
    ExtractionStats stats;
    std::vector<std::size_t> candidates;
    for (std::size_t d = 0; d < zone_.tets.size(); ++d) {
      if (!allBoundary(zone_.tets[d])) continue;
      if (exterior_[d]) ++stats.centroidOutside;
      if (!inR_[d]) continue;
      ++stats.allBoundary;
      if (peelCandidate(zone_.tets[d])) candidates.push_back(d);
    }
    stats.candidates = candidates.size();
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t d : candidates) {
        if (!inR_[d]) continue;
        int open = openFaces(d);
        if (open == 0) continue;
        if (open >= 2 || tetQuality(in_.points, zone_.tets[d]) < in_.extraction.flatQuality) {
          inR_[d] = false;
          ++stats.peeled;
          changed = true;
        }
      }
    }
    return stats;
  }

  void addBoundary(Splice& s, const Triangle& f, bool inZone) const {
    s.boundary.push_back(f);
    s.zoneBoundary.push_back(inZone);
  }

  void collect(Splice& s) const {
    s.tets.reserve(in_.previous.size() + zone_.tets.size());
    s.boundary.reserve(in_.previousBoundary.size());
    s.zoneBoundary.reserve(in_.previousBoundary.size());
    for (std::size_t o = 0; o < in_.previous.size(); ++o)
      if (kept(o)) {
        s.tets.push_back(in_.mapped[o]);
      } else if (inX_[o]) {
        ++s.replaced;
      }
    s.keptCount = s.tets.size();
    for (std::size_t d = 0; d < zone_.tets.size(); ++d)
      if (inR_[d]) s.tets.push_back(zone_.tets[d]);

    // Previous boundary triangles of kept tets, unless an R tet now lies across.
    for (const Triangle& b : in_.previousBoundary) {
      std::int64_t owner = kNone;
      previousAt_.around(b[0], [&](std::uint32_t o) {
        if (hasFace(in_.previous[o], b)) owner = o;
      });
      if (owner == kNone || !kept(static_cast<std::size_t>(owner))) continue;
      const Tet &from = in_.previous[owner], &to = in_.mapped[owner];
      Triangle f{};
      for (int j = 0; j < 3; ++j) f[j] = to[static_cast<std::size_t>(std::find(from.begin(), from.end(), b[j]) - from.begin())];
      if (rOuter(f)) continue;
      addBoundary(s, f, in_.zone[f[0]] || in_.zone[f[1]] || in_.zone[f[2]]);
    }
    // Open faces of R tets.
    for (std::size_t d = 0; d < zone_.tets.size(); ++d) {
      if (!inR_[d]) continue;
      for (int k = 0; k < 4; ++k) {
        std::int64_t n = delaunayAcross(d, k);
        Triangle f = tetFace(zone_.tets[d], k);
        if ((n == kNone || !inR_[static_cast<std::size_t>(n)]) && !keptOuter(f)) addBoundary(s, f, true);
      }
    }
    // Faces of kept tets towards a previous tet that is gone, with no R tet across.
    for (std::size_t o = 0; o < in_.previous.size(); ++o) {
      if (kept(o) || !mayBorderMappable(o)) continue;
      for (std::int64_t n : previousAcross(o)) {
        if (n == kNone || !kept(static_cast<std::size_t>(n))) continue;
        // n's face towards o: opposite n's vertex that o does not have.
        const Tet& from = in_.previous[static_cast<std::size_t>(n)];
        int j = 0;
        while (j < 4 && hasNode(in_.previous[o], from[j])) ++j;
        Triangle f = tetFace(in_.mapped[static_cast<std::size_t>(n)], j);
        if (!rOuter(f)) addBoundary(s, f, true);
      }
    }
  }

  const SpliceInput& in_;
  NodeRings previousAt_;
  DelaunayTets zone_;  // the Delaunay tets of the zone's nodes
  NodeRings delaunayAt_;
  static constexpr std::uint32_t kNotSearched = UINT32_MAX;
  mutable std::vector<std::uint32_t> acrossSlot_;  // per previous tet: its entry in across_, once searched
  mutable std::vector<std::array<std::int64_t, 4>> across_;
  std::vector<bool> exterior_, inR_, inX_;
  std::vector<bool> copiedUnmoved_;  // per previous node
  std::vector<Work> work_;
  bool aborted_ = false;
};

}  // namespace

std::optional<Splice> spliceConnectivity(const SpliceInput& in) { return Splicer(in).run(); }

}  // namespace featc::mesh
