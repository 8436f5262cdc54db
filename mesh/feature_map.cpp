#include "mesh/feature_map.hpp"

namespace featc::mesh {

Vec3 FeatureMap::forward(const Vec3& p) const { return rotate(rotation, p) + shift; }
Vec3 FeatureMap::backward(const Vec3& p) const { return rotate(transposed(rotation), p - shift); }

std::vector<FeatureMap> featureMaps(const kernel::Model& before, const kernel::Placement& beforeAt,
                                    const kernel::Model& after, const kernel::Placement& afterAt) {
  std::vector<FeatureMap> maps;
  for (std::uint32_t i = 0; i < after.features.size(); ++i) {
    auto old = before.findFeature(after.features[i].name);
    if (!old) continue;
    const Frame& from = beforeAt.frame(*old);
    const Frame& to = afterAt.frame(kernel::FeatureId{i});
    FeatureMap m{*old, kernel::FeatureId{i}};
    m.rotation = multiply(to.rotation, transposed(from.rotation));
    m.shift = to.origin - rotate(m.rotation, from.origin);
    maps.push_back(m);
  }
  for (std::size_t i = 0; i < maps.size(); ++i) {
    maps[i].origin = i;
    for (std::size_t j = 0; j < i; ++j)
      if (maps[j].rotation == maps[i].rotation && distance(maps[j].shift, maps[i].shift) == 0) {
        maps[i].origin = maps[j].origin;
        break;
      }
  }
  return maps;
}

bool sameFeatures(const kernel::Model& a, const kernel::Placement& aAt, const kernel::Model& b,
                  const kernel::Placement& bAt) {
  if (a.features.size() != b.features.size()) return false;
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    const kernel::Feature &f = a.features[i], &g = b.features[i];
    if (f.name != g.name || f.kind != g.kind || f.args.size() != g.args.size()) return false;
    for (std::size_t k = 0; k < f.args.size(); ++k)
      if (f.args[k].name != g.args[k].name || f.args[k].value != g.args[k].value) return false;
    if (aAt.frames[i].rotation != bAt.frames[i].rotation || aAt.frames[i].origin != bAt.frames[i].origin) return false;
  }
  return true;
}

}  // namespace featc::mesh
