#include "mesh/detail/feature_map.hpp"

namespace featc::mesh {

Vec3 SubdomainMap::forward(const Vec3& p) const { return rotate(rotation, p) + shift; }
Vec3 SubdomainMap::backward(const Vec3& p) const { return rotate(transposed(rotation), p - shift); }

std::vector<FeatureMap> featureMaps(const DomainChange& change) {
  std::vector<FeatureMap> maps;
  for (const SubdomainMap& m : change.maps) maps.push_back({m});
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

}  // namespace featc::mesh
