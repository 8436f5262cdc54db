// The correspondence between the features of an original and a modified
// model that remeshing rests on (thesis 6.3): each feature present in both
// maps its points from the original to the modified model by its rigid map
// (DomainChange). Shared by the tet remesher and the mixed remesher.
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/remesh.hpp"

namespace featc::mesh {

struct FeatureMap : SubdomainMap {
  std::size_t origin = 0;  // features with the same map share it
  std::size_t volume = 0;  // the tet remesher's: its persistent-identical additive volume, in original nodes
};

// The change's maps, in its order, each with the origin of the first map equal to it.
std::vector<FeatureMap> featureMaps(const DomainChange& change);

}  // namespace featc::mesh
