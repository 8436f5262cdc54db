#include "mesh/detail/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/detail/node_grid.hpp"

namespace featc::mesh {

namespace {

using EdgeTriangles = std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>>;

Loop loopOf(const BoundaryTriangulation& b, std::uint32_t index, const EdgeTriangles& edgeTriangles) {
  const auto& curve = b.curves[index];
  Loop loop;
  loop.curve = index;
  Vec3 centre{0, 0, 0};
  for (std::size_t i = 0; i + 1 < curve.points.size(); ++i) {
    loop.length += distance(b.points[curve.points[i]], b.points[curve.points[i + 1]]);
    centre = centre + b.points[curve.points[i]];
  }
  centre = (1.0 / static_cast<double>(curve.points.size() - 1)) * centre;
  double radial = 0, best = 0;
  for (std::size_t i = 0; i + 1 < curve.points.size(); ++i) {
    std::uint32_t p = curve.points[i], q = curve.points[i + 1];
    auto found = edgeTriangles.find(std::minmax(p, q));
    if (found == edgeTriangles.end()) continue;
    Vec3 out = 0.5 * (b.points[p] + b.points[q]) - centre;
    if (!(norm(out) > 0)) continue;
    out = (1.0 / norm(out)) * out;
    for (std::uint32_t t : found->second) {
      const auto& tri = b.triangles[t];
      Vec3 n = cross(b.points[tri[1]] - b.points[tri[0]], b.points[tri[2]] - b.points[tri[0]]);
      if (!(norm(n) > 0)) continue;
      double r = dot((1.0 / norm(n)) * n, out);
      radial += r;
      if (std::abs(r) > best) {
        best = std::abs(r);
        loop.face = b.triangleFace[t];
      }
    }
  }
  loop.rod = radial > 0;
  const Vec3& first = b.points[curve.points[0]];
  loop.inside = first + (loop.rod ? 1e-3 : -1e-3) * (centre - first);
  return loop;
}

// Design faces that touch (share a boundary point), as a faces × faces table.
std::vector<char> touchingFaces(const BoundaryTriangulation& b, std::size_t faces) {
  std::vector<std::vector<std::uint32_t>> pointFaces(b.points.size());
  for (std::size_t t = 0; t < b.triangles.size(); ++t)
    for (std::uint32_t v : b.triangles[t]) {
      auto& list = pointFaces[v];
      if (std::find(list.begin(), list.end(), b.triangleFace[t]) == list.end()) list.push_back(b.triangleFace[t]);
    }
  std::vector<char> touching(faces * faces, 0);
  for (std::size_t f = 0; f < faces; ++f) touching[f * faces + f] = 1;
  for (const auto& list : pointFaces)
    for (std::uint32_t f : list)
      for (std::uint32_t g : list) touching[f * faces + g] = 1;
  return touching;
}

struct Source {
  Vec3 p;
  double size;
  std::uint32_t face;
  Refinement::Reason reason;
};

// At each face sample the width of the wall or gap it bounds, where that
// asks for less than h.
void wallSources(const Domain& domain, double h, std::vector<Source>& sources) {
  const BoundaryTriangulation& b = domain.boundary();
  std::size_t faces = b.faceCount;
  for (std::uint32_t f : b.triangleFace) faces = std::max<std::size_t>(faces, f + 1);
  std::vector<char> touching = touchingFaces(b, faces);
  const auto& samples = domain.faceSamples();
  double reach = h / SizingField::kAcross;
  Buckets near = bucketsOver(domain.box(), reach);
  std::vector<std::vector<std::uint32_t>> members(near.count());
  for (std::uint32_t i = 0; i < samples.size(); ++i) members[near.index(near.at(samples[i].p))].push_back(i);
  std::vector<Vec3> normals;
  normals.reserve(samples.size());
  for (const Sample& s : samples) normals.push_back(domain.closestBoundaryPoint(s.p).normal);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    double width = reach;
    Vec3 across{0, 0, 0};
    near.around(s.p, [&](std::size_t bucket) {
      for (std::uint32_t j : members[bucket]) {
        const Sample& t = samples[j];
        double d = distance(s.p, t.p);
        if (!(d < width)) continue;
        bool apart = !(s.entity < faces && t.entity < faces && touching[s.entity * faces + t.entity]);
        // Across a curved wall or hole: the other sample lies along the
        // normal and faces the other way.
        bool facing = dot(normals[i], normals[j]) < -0.5 && std::abs(dot(t.p - s.p, normals[i])) > 0.7 * d;
        if (apart || facing) {
          width = d;
          across = t.p;
        }
      }
    });
    // At the sample and half way across: the field is the wall's through it.
    if (width < reach)
      for (const Vec3& p : {s.p, 0.5 * (s.p + across)})
        sources.push_back({p, SizingField::kAcross * width, s.entity, Refinement::Reason::Thin});
  }
}

// The grid's interpolation raises the field between its nodes by up to
// K·√3 times a cell (half the finest size): a loop asks for this much less
// than it allows, so that the field along it stays within what it allows.
constexpr double kLoopMargin = 0.75;

// Along each closed edge that needs less than h, and over the curved face
// it bounds.
void loopSources(const Domain& domain, double h, std::vector<Source>& sources) {
  const BoundaryTriangulation& b = domain.boundary();
  std::map<std::uint32_t, std::pair<double, Refinement::Reason>> faceSize;
  for (const Loop& loop : closedLoops(b)) {
    if (!(loop.allowed() < h)) continue;
    auto reason = loop.rod ? Refinement::Reason::Rod : Refinement::Reason::Hole;
    double size = kLoopMargin * loop.allowed();
    for (std::uint32_t v : b.curves[loop.curve].points) sources.push_back({b.points[v], size, loop.face, reason});
    auto [it, added] = faceSize.try_emplace(loop.face, size, reason);
    if (!added && size < it->second.first) it->second = {size, reason};
  }
  for (const Sample& s : domain.faceSamples())
    if (auto it = faceSize.find(s.entity); it != faceSize.end())
      sources.push_back({s.p, it->second.first, s.entity, it->second.second});
}

// Whether a design face's names include the one a local size gives.
bool names(const std::vector<std::string>& faceNames, const LocalSize& local) {
  for (const std::string& n : faceNames) {
    if (local.feature ? n.starts_with(local.name + ".") : (n == local.name || n.starts_with(local.name + "#")))
      return true;
  }
  return false;
}

void localSources(const Domain& domain, const std::vector<LocalSize>& localSizes, double h,
                  std::vector<Source>& sources) {
  const BoundaryTriangulation& b = domain.boundary();
  for (const LocalSize& local : localSizes) {
    if (!(local.size < h)) continue;
    std::vector<bool> named(b.faceNames.size(), false);
    for (std::size_t f = 0; f < b.faceNames.size(); ++f) named[f] = names(b.faceNames[f], local);
    for (const Sample& s : domain.faceSamples())
      if (s.entity < named.size() && named[s.entity])
        sources.push_back({s.p, local.size, s.entity, Refinement::Reason::Asked});
  }
}

constexpr std::size_t kMaxGridNodes = 4000000;

}  // namespace

std::vector<Loop> closedLoops(const BoundaryTriangulation& b) {
  EdgeTriangles edgeTriangles;
  for (std::uint32_t t = 0; t < b.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) edgeTriangles[std::minmax(b.triangles[t][k], b.triangles[t][(k + 1) % 3])].push_back(t);
  std::vector<Loop> loops;
  for (std::uint32_t c = 0; c < b.curves.size(); ++c)
    if (b.curves[c].closed()) loops.push_back(loopOf(b, c, edgeTriangles));
  return loops;
}

SizingField::SizingField(const Domain& domain, double h, const std::vector<LocalSize>& localSizes) : h_(h) {
  std::vector<Source> sources;
  wallSources(domain, h, sources);
  loopSources(domain, h, sources);
  for (Source& s : sources) s.size = std::max(s.size, kFloor * h);
  localSources(domain, localSizes, h, sources);
  if (sources.empty()) return;
  std::map<std::uint32_t, Refinement> finest;
  for (Source& s : sources) {
    smallest_ = std::min(smallest_, s.size);
    auto [it, added] = finest.try_emplace(s.face, Refinement{s.face, s.size, s.reason});
    if (!added && s.size < it->second.size) it->second = {s.face, s.size, s.reason};
  }
  for (const auto& [face, r] : finest) refinements_.push_back(r);
  std::sort(refinements_.begin(), refinements_.end(),
            [](const Refinement& a, const Refinement& b) { return a.size != b.size ? a.size < b.size : a.face < b.face; });

  // A grid of half the finest size (coarser when that would hold too many
  // nodes), one cell beyond the box on every side.
  Box3 box = domain.box();
  double volume = 1;
  for (int j = 0; j < 3; ++j) volume *= box.size()[j] + smallest_;
  cell_ = std::max(0.5 * smallest_, std::cbrt(volume / static_cast<double>(kMaxGridNodes)));
  for (int j = 0; j < 3; ++j) {
    origin_[j] = box.min[j] - cell_;
    n_[j] = static_cast<std::size_t>(std::ceil((box.size()[j] + 2 * cell_) / cell_)) + 1;
  }
  values_.assign(n_[0] * n_[1] * n_[2], static_cast<float>(h));
  auto index = [this](std::size_t x, std::size_t y, std::size_t z) { return (z * n_[1] + y) * n_[0] + x; };
  // Each source sets the grid nodes within two cells exactly.
  for (const Source& s : sources) {
    std::array<long long, 3> c{};
    for (int j = 0; j < 3; ++j) c[j] = static_cast<long long>(std::floor((s.p[j] - origin_[j]) / cell_));
    for (long long z = c[2] - 1; z <= c[2] + 2; ++z)
      for (long long y = c[1] - 1; y <= c[1] + 2; ++y)
        for (long long x = c[0] - 1; x <= c[0] + 2; ++x) {
          if (x < 0 || y < 0 || z < 0 || x >= static_cast<long long>(n_[0]) || y >= static_cast<long long>(n_[1]) ||
              z >= static_cast<long long>(n_[2]))
            continue;
          Vec3 g{origin_[0] + x * cell_, origin_[1] + y * cell_, origin_[2] + z * cell_};
          float& v = values_[index(x, y, z)];
          v = std::min(v, static_cast<float>(s.size + kGradient * distance(g, s.p)));
        }
  }
  // Then the rest by a chamfer transform: two raster sweeps over the 26
  // neighbours, forward and back, each taking a neighbour's value plus K
  // times the step.
  for (int pass = 0; pass < 2; ++pass)
    for (int direction : {1, -1}) {
      auto step = [&](std::size_t x, std::size_t y, std::size_t z) {
        float& v = values_[index(x, y, z)];
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              // Only the neighbours the sweep has visited: before in raster order.
              int order = (dz * 3 + dy) * 3 + dx;
              if (order * direction >= 0) continue;
              long long nx = static_cast<long long>(x) + dx, ny = static_cast<long long>(y) + dy,
                        nz = static_cast<long long>(z) + dz;
              if (nx < 0 || ny < 0 || nz < 0 || nx >= static_cast<long long>(n_[0]) ||
                  ny >= static_cast<long long>(n_[1]) || nz >= static_cast<long long>(n_[2]))
                continue;
              double length = cell_ * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
              v = std::min(v, static_cast<float>(values_[index(nx, ny, nz)] + kGradient * length));
            }
      };
      if (direction > 0) {
        for (std::size_t z = 0; z < n_[2]; ++z)
          for (std::size_t y = 0; y < n_[1]; ++y)
            for (std::size_t x = 0; x < n_[0]; ++x) step(x, y, z);
      } else {
        for (std::size_t z = n_[2]; z-- > 0;)
          for (std::size_t y = n_[1]; y-- > 0;)
            for (std::size_t x = n_[0]; x-- > 0;) step(x, y, z);
      }
    }
}

double SizingField::operator()(const Vec3& x) const {
  if (values_.empty()) return h_;
  std::array<std::size_t, 3> c{};
  std::array<double, 3> t{};
  for (int j = 0; j < 3; ++j) {
    double u = std::clamp((x[j] - origin_[j]) / cell_, 0.0, static_cast<double>(n_[j] - 1) - 1e-9);
    c[j] = static_cast<std::size_t>(u);
    t[j] = u - static_cast<double>(c[j]);
  }
  double mu = 0;
  for (int k = 0; k < 8; ++k) {
    std::size_t x0 = c[0] + (k & 1), y0 = c[1] + ((k >> 1) & 1), z0 = c[2] + ((k >> 2) & 1);
    double w = ((k & 1) ? t[0] : 1 - t[0]) * (((k >> 1) & 1) ? t[1] : 1 - t[1]) * (((k >> 2) & 1) ? t[2] : 1 - t[2]);
    mu += w * values_[(z0 * n_[1] + y0) * n_[0] + x0];
  }
  return std::min(h_, mu);
}

}  // namespace featc::mesh
