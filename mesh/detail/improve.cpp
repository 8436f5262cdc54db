#include "mesh/detail/improve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "mesh/quality.hpp"
#include "mesh/detail/scramble.hpp"
#include "mesh/detail/topology.hpp"

namespace featc::mesh {

namespace {

// Up to N items in place: a flip pass weighs ten flips for each of tens
// of thousands of tets, and heap vectors made most of that time.
template <class T, std::size_t N>
class Few {
 public:
  bool full() const { return size_ == N; }
  void push_back(const T& t) { items_[size_++] = t; }
  std::size_t size() const { return size_; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T& operator[](std::size_t i) { return items_[i]; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

 private:
  std::array<T, N> items_{};
  std::size_t size_ = 0;
};

// A flip: the tets it removes and the ones it adds (two or three each).
struct Flip {
  Few<std::size_t, 3> removed;
  Few<Tet, 3> added;
  double quality = -1;  // worst q of `added`
};

template <class Tets>
double worst(const std::vector<Vec3>& p, const Tets& tets) {
  double q = 1;
  for (const Tet& t : tets) q = std::min(q, tetQuality(p, t));
  return q;
}

std::uint32_t apexOpposite(const Tet& t, const Triangle& f) {
  for (std::uint32_t v : t)
    if (v != f[0] && v != f[1] && v != f[2]) return v;
  return t[0];
}

// 2-3 across the face of tets[i] opposite vertex k: the face abc between
// apexes d and e becomes three tets around the edge de.
std::optional<Flip> flip23(const std::vector<Vec3>& p, const std::vector<Tet>& tets,
                           const TetNeighbours& neighbours, const std::vector<bool>& alive,
                           std::size_t i, int k) {
  std::int64_t n = neighbours[i][k];
  if (n == kNoNeighbour || !alive[static_cast<std::size_t>(n)]) return std::nullopt;
  Triangle f = tetFace(tets[i], k);
  std::uint32_t d = tets[i][k];
  std::uint32_t e = apexOpposite(tets[static_cast<std::size_t>(n)], f);
  // The face is oriented away from d, towards e: (f0, f1, d, e) and so on are positive.
  Flip flip;
  flip.removed.push_back(i);
  flip.removed.push_back(static_cast<std::size_t>(n));
  for (int j = 0; j < 3; ++j) {
    Tet t{f[j], f[(j + 1) % 3], d, e};
    if (signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0) return std::nullopt;
    flip.added.push_back(t);
  }
  flip.quality = worst(p, flip.added);
  return flip;
}

// The tets around the edge (u, v) of tets[i], if there are exactly three and
// none is on the mesh boundary side of the ring.
std::optional<Few<std::size_t, 3>> ringOfThree(const std::vector<Tet>& tets, const TetNeighbours& neighbours,
                                               const std::vector<bool>& alive, std::size_t i, std::uint32_t u,
                                               std::uint32_t v) {
  Few<std::size_t, 3> ring;
  ring.push_back(i);
  std::size_t current = i;
  std::int64_t previous = kNoNeighbour;
  for (int step = 0; step < 4; ++step) {
    std::int64_t next = kNoNeighbour;
    for (int k = 0; k < 4; ++k) {
      std::uint32_t w = tets[current][k];
      if (w == u || w == v) continue;
      std::int64_t candidate = neighbours[current][k];
      if (candidate != previous) {
        next = candidate;
        break;
      }
    }
    if (next == kNoNeighbour || !alive[static_cast<std::size_t>(next)]) return std::nullopt;
    if (static_cast<std::size_t>(next) == i) break;
    if (ring.full()) return std::nullopt;  // more than three around the edge
    previous = static_cast<std::int64_t>(current);
    current = static_cast<std::size_t>(next);
    ring.push_back(current);
  }
  if (ring.size() != 3) return std::nullopt;
  return ring;
}

// 3-2 around the edge (u, v): its three tets become two sharing the triangle
// of the three other vertices.
std::optional<Flip> flip32(const std::vector<Vec3>& p, const std::vector<Tet>& tets,
                           const TetNeighbours& neighbours, const std::vector<bool>& alive,
                           std::size_t i, std::uint32_t u, std::uint32_t v) {
  auto ring = ringOfThree(tets, neighbours, alive, i, u, v);
  if (!ring) return std::nullopt;
  Few<std::uint32_t, 6> others;  // three ring tets have at most six vertices besides u and v
  for (std::size_t t : *ring)
    for (std::uint32_t w : tets[t])
      if (w != u && w != v && std::find(others.begin(), others.end(), w) == others.end())
        others.push_back(w);
  if (others.size() != 3) return std::nullopt;
  const Vec3 &a = p[others[0]], &b = p[others[1]], &c = p[others[2]];
  double su = signedVolume(a, b, c, p[u]);
  double sv = signedVolume(a, b, c, p[v]);
  if (su * sv >= 0) return std::nullopt;  // u and v must lie on opposite sides
  if (su < 0) std::swap(others[1], others[2]);
  Flip flip;
  flip.removed = *ring;
  flip.added.push_back({others[0], others[1], others[2], u});
  flip.added.push_back({others[0], others[2], others[1], v});
  // The two tets must fill exactly the ring's space.
  double before = 0, after = 0;
  for (std::size_t t : *ring) before += signedVolume(p[tets[t][0]], p[tets[t][1]], p[tets[t][2]], p[tets[t][3]]);
  for (const Tet& t : flip.added) after += signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  if (std::abs(after - before) > 1e-9 * std::abs(before)) return std::nullopt;
  flip.quality = worst(p, flip.added);
  return flip;
}

std::optional<Flip> bestFlip(const std::vector<Vec3>& p, const std::vector<Tet>& tets,
                             const TetNeighbours& neighbours, const std::vector<bool>& alive,
                             std::size_t i) {
  std::optional<Flip> best;
  auto consider = [&](std::optional<Flip> flip) {
    if (!flip) return;
    for (std::size_t r : flip->removed)
      if (!alive[r]) return;
    Few<Tet, 3> old;
    for (std::size_t r : flip->removed) old.push_back(tets[r]);
    if (flip->quality <= worst(p, old)) return;
    if (!best || flip->quality > best->quality) best = std::move(flip);
  };
  for (int k = 0; k < 4; ++k) consider(flip23(p, tets, neighbours, alive, i, k));
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) consider(flip32(p, tets, neighbours, alive, i, tets[i][a], tets[i][b]));
  return best;
}

// The neighbours of the tets a pass leaves, `next`: the `before` tets still
// alive, in order, then those the flips added. A tet that stays keeps its
// neighbours but those across the faces of a flipped cavity; these pair with
// the added tets' faces, as the added tets' faces pair with each other. On a
// mesh where no face has three tets this is tetNeighbours(next), found
// without the rings of every node; otherwise that is what it returns.
TetNeighbours neighboursAfterPass(const std::vector<Tet>& next, const TetNeighbours& before,
                                  const std::vector<bool>& alive) {
  TetNeighbours neighbours = keptNeighbours(before, alive);
  std::size_t survivors = neighbours.size();
  neighbours.resize(next.size(), {kNoNeighbour, kNoNeighbour, kNoNeighbour, kNoNeighbour});
  struct Open {
    Triangle key;  // the face's nodes, sorted
    std::size_t tet;
    int k;
    bool operator<(const Open& o) const { return key < o.key; }
  };
  std::vector<Open> open;
  auto addOpen = [&](std::size_t t, int k) {
    Triangle f = tetFace(next[t], k);
    std::sort(f.begin(), f.end());
    open.push_back({f, t, k});
  };
  // A survivor's face that had a neighbour and has none now faced a flipped tet.
  for (std::size_t i = 0, t = 0; i < before.size(); ++i) {
    if (!alive[i]) continue;
    for (int k = 0; k < 4; ++k)
      if (before[i][k] != kNoNeighbour && neighbours[t][k] == kNoNeighbour) addOpen(t, k);
    ++t;
  }
  for (std::size_t t = survivors; t < next.size(); ++t)
    for (int k = 0; k < 4; ++k) addOpen(t, k);
  std::sort(open.begin(), open.end());
  for (std::size_t a = 0; a < open.size();) {
    std::size_t b = a + 1;
    while (b < open.size() && open[b].key == open[a].key) ++b;
    if (b - a > 2) return tetNeighbours(next);
    if (b - a == 2) {
      neighbours[open[a].tet][open[a].k] = static_cast<std::int64_t>(open[a + 1].tet);
      neighbours[open[a + 1].tet][open[a + 1].k] = static_cast<std::int64_t>(open[a].tet);
    }
    a = b;
  }
  return neighbours;
}

}  // namespace

FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets, const FlipOptions& options) {
  TetNeighbours neighbours;
  return improveByFlips(points, tets, neighbours, options);
}

// The neighbours are found once and then carried from pass to pass, and so
// are the tets' qualities: a pass flips a few of a mesh's tets.
FlipStats improveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets, TetNeighbours& neighbours,
                         const FlipOptions& options) {
  FlipStats stats;
  std::vector<double> quality;
  quality.reserve(tets.size());
  for (const Tet& t : tets) quality.push_back(tetQuality(points, t));
  auto below = [&quality, &options] {
    return static_cast<std::size_t>(
        std::count_if(quality.begin(), quality.end(), [&](double q) { return q < options.target; }));
  };
  stats.before = below();
  for (int pass = 0; pass < options.maxPasses; ++pass) {
    std::vector<std::pair<double, std::size_t>> bad;
    for (std::size_t i = 0; i < tets.size(); ++i)
      if (quality[i] < options.target) bad.emplace_back(quality[i], i);
    if (bad.empty()) break;
    std::sort(bad.begin(), bad.end());
    std::vector<bool> alive(tets.size(), true);
    if (neighbours.empty()) neighbours = tetNeighbours(tets);
    std::size_t flips = 0;
    for (const auto& [q, i] : bad) {
      if (!alive[i]) continue;
      auto flip = bestFlip(points, tets, neighbours, alive, i);
      if (!flip) continue;
      for (std::size_t r : flip->removed) alive[r] = false;
      for (const Tet& t : flip->added) {
        tets.push_back(t);
        quality.push_back(tetQuality(points, t));
        alive.push_back(false);  // its neighbours are known from the next pass on
      }
      (flip->added.size() == 3 ? stats.flips23 : stats.flips32)++;
      ++flips;
    }
    if (flips == 0) break;
    std::vector<Tet> next;
    std::vector<double> nextQuality;
    for (std::size_t i = 0; i < tets.size(); ++i)
      if (i >= neighbours.size() || alive[i]) {  // new, or not flipped
        next.push_back(tets[i]);
        nextQuality.push_back(quality[i]);
      }
    alive.resize(neighbours.size());
    neighbours = neighboursAfterPass(next, neighbours, alive);
    tets = std::move(next);
    quality = std::move(nextQuality);
  }
  stats.after = below();
  return stats;
}

namespace {

struct RingQuality {
  double worst = 1, mean = 0;
  std::size_t worstAt = 0;  // the worst tet's place in the ring (the first, of equals)
  // Better: a higher worst q, and when keepMean also no lower mean.
  bool betterThan(const RingQuality& o, bool keepMean) const {
    return worst > o.worst && (!keepMean || mean >= o.mean);
  }
};

// v's ring quality when every tet of the ring has q above `floor`, else
// nothing: a trial is kept only when it raises the ring's worst q, so most
// trials are decided by the first tet they make no better than that. The
// tet at `first` (a place in the ring, likely the one that decides: the
// ring's worst before) is asked first; the mean sums in the ring's order.
std::optional<RingQuality> ringQualityAbove(const std::vector<Vec3>& p, const std::vector<Tet>& tets,
                                            const NodeRings& rings, std::uint32_t v, double floor,
                                            std::size_t first = 0) {
  std::size_t begin = rings.start[v], size = rings.start[v + 1] - begin;
  double firstQ = size > first ? tetQuality(p, tets[rings.tets[begin + first]]) : 0;
  if (size > first && firstQ <= floor) return std::nullopt;
  RingQuality r;
  double sum = 0;
  for (std::size_t k = 0; k < size; ++k) {
    double q = k == first ? firstQ : tetQuality(p, tets[rings.tets[begin + k]]);
    if (q <= floor) return std::nullopt;
    if (q < r.worst) {
      r.worst = q;
      r.worstAt = k;
    }
    sum += q;
  }
  r.mean = sum / static_cast<double>(std::max<std::size_t>(1, size));
  return r;
}

RingQuality ringQuality(const std::vector<Vec3>& p, const std::vector<Tet>& tets, const NodeRings& rings, std::uint32_t v) {
  return *ringQualityAbove(p, tets, rings, v, -std::numeric_limits<double>::infinity());
}

double shortestEdge(const std::vector<Vec3>& p, const std::vector<Tet>& tets, const NodeRings& rings, std::uint32_t v) {
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t k = rings.start[v]; k < rings.start[v + 1]; ++k)
    for (std::uint32_t w : tets[rings.tets[k]])
      if (w != v) shortest = std::min(shortest, distance(p[v], p[w]));
  return shortest;
}

// Passes over the movable nodes of the tets below `target`.
std::size_t movePasses(std::vector<Vec3>& points, const std::vector<Tet>& tets, const NodeRings& rings,
                       const std::vector<bool>& movable, const Placement& place, const MoveOptions& options,
                       double target, bool keepMean) {
  std::size_t moved = 0;
  for (int pass = 0; pass < options.passes; ++pass) {
    std::vector<std::uint32_t> candidates;
    for (const Tet& t : tets)
      if (tetQuality(points, t) < target)
        for (std::uint32_t v : t)
          if (movable[v]) candidates.push_back(v);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::size_t movedThisPass = 0;
    for (std::uint32_t v : candidates) {
      Vec3 original = points[v];
      RingQuality best = ringQuality(points, tets, rings, v);
      Vec3 bestPosition = original;
      double step = 0.2 * shortestEdge(points, tets, rings, v);
      for (int trial = 0; trial < options.trials; ++trial) {
        double scale = step / (1 + trial / 8);
        Vec3 candidate = original + scale * randomDirection((static_cast<std::uint64_t>(v) << 20) ^ (pass << 8) ^ trial, 0);
        if (place) {
          auto placed = place(v, candidate);
          if (!placed) continue;
          candidate = *placed;
        }
        points[v] = candidate;
        auto q = ringQualityAbove(points, tets, rings, v, best.worst, best.worstAt);
        if (q && q->betterThan(best, keepMean)) {
          best = *q;
          bestPosition = points[v];
        }
      }
      points[v] = bestPosition;
      if (bestPosition != original) ++movedThisPass;
    }
    moved += movedThisPass;
    if (movedThisPass == 0) break;
  }
  return moved;
}

// Eq. 4.1 on the final connectivity: the volume-weighted mean of the
// circumcentres of v's ring.
std::optional<Vec3> ringCentre(const std::vector<Vec3>& p, const std::vector<Tet>& tets, const NodeRings& rings,
                               std::uint32_t v) {
  Vec3 sum{0, 0, 0};
  double weight = 0;
  for (std::size_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
    const Tet& t = tets[rings.tets[k]];
    double volume = signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    if (!(volume > 0)) continue;
    sum = sum + volume * circumcentre(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    weight += volume;
  }
  if (!(weight > 0)) return std::nullopt;
  return (1 / weight) * sum;
}

// Passes of eq. 4.1 over every movable node on the final connectivity,
// boundary nodes placed on their face or edge: VTM moves boundary nodes only
// by sample pulls, which spread them evenly on the surface but not for the
// tets they make (on the bed's boards nearly every tet has boundary nodes).
// A move is kept only when it raises the ring's mean q and keeps its worst q
// at least min(its worst before, floor): the floor lets a good ring trade a
// little of its worst for its mean, never a poor one.
std::size_t smoothPasses(std::vector<Vec3>& points, const std::vector<Tet>& tets, const NodeRings& rings,
                         const std::vector<bool>& movable, const Placement& place, int passes, double floor) {
  std::size_t moved = 0;
  for (int pass = 0; pass < passes; ++pass)
    for (std::uint32_t v = 0; v < points.size(); ++v) {
      if (!movable[v]) continue;
      auto target = ringCentre(points, tets, rings, v);
      if (!target) continue;
      if (place) target = place(v, *target);
      if (!target) continue;
      RingQuality before = ringQuality(points, tets, rings, v);
      Vec3 original = points[v];
      points[v] = *target;
      RingQuality after = ringQuality(points, tets, rings, v);
      if (after.mean > before.mean && after.worst >= std::min(before.worst, floor)) ++moved;
      else points[v] = original;
    }
  return moved;
}

}  // namespace

MoveStats improveByMoves(std::vector<Vec3>& points, const std::vector<Tet>& tets, const std::vector<bool>& movable,
                         const Placement& place, const MoveOptions& options) {
  NodeRings rings(points.size(), tets);
  MoveStats stats;
  stats.moved = movePasses(points, tets, rings, movable, place, options, options.target, false);
  stats.moved += movePasses(points, tets, rings, movable, place, options, options.meanTarget, true);
  stats.smoothed = smoothPasses(points, tets, rings, movable, place, options.smoothPasses, options.smoothFloor);
  return stats;
}

}  // namespace featc::mesh
