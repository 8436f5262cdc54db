// The features of a model as the mesher sees them: each one's extent (a box
// or a cylinder in its placed frame), whether it adds material or takes it
// away, and its name. From them the mesher decides which feature's material
// a point is (a tet's feature), and when remeshing which features hold a
// point before and after an edit (thesis 5.2's cellular model, evaluated
// per point). session/ builds them from a model; the mesher never sees one.
#pragma once

#include <string>
#include <vector>

#include "base/geometry.hpp"
#include "base/ids.hpp"

namespace featc::mesh {

// A feature, by its index in declaration order.
using SubdomainId = Id<struct SubdomainTag>;

enum class Nature { Additive, Subtractive };
enum class ExtentShape { Box, Cylinder };

struct SubdomainExtent {
  std::string name;                      // as the script names the feature
  Frame frame;                           // world = rotation * local + origin
  ExtentShape shape = ExtentShape::Box;
  Box3 local;                            // a cylinder: radius local.max[0], z in [local.min[2], local.max[2]]
  Nature nature = Nature::Additive;
  bool ownsPoints = true;                // false: it holds no point (an analysis view's plates and beams)
};

// Every feature of a model, indexed by SubdomainId.
using Subdomains = std::vector<SubdomainExtent>;

}  // namespace featc::mesh
