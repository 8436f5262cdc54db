// CalculiX's results read back from its ASCII .frd file: the mesh it solved
// (shells and beams expanded into the solids CalculiX computes them as, so
// that stresses on a shell's faces are there), the displacements and the
// stresses at its nodes; per feature the largest displacement and von Mises
// stress; and a VTU of both fields for ParaView.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/geometry.hpp"

namespace featc::solve {

struct FrdElement {
  std::uint32_t number = 0;  // the deck's element number
  int type = 0;              // the .frd element type (6: 10-node tet, 5: 15-node wedge, 4: 20-node brick, ...)
  std::vector<std::uint32_t> nodes;  // node numbers, in the .frd's order
};

struct FrdResults {
  std::vector<std::uint32_t> nodeNumbers;
  std::vector<Vec3> points;  // per node, as nodeNumbers
  std::unordered_map<std::uint32_t, std::size_t> nodeIndex;  // node number -> index
  std::vector<FrdElement> elements;  // each naming nodes of nodeNumbers only
  std::vector<Vec3> displacement;       // per node; empty without a DISP block
  std::vector<std::array<double, 6>> stress;  // per node: xx yy zz xy yz zx; empty without STRESS
};

// The last DISP and STRESS blocks of an .frd file; nullopt with `error` set
// when the file cannot be read or is not what CalculiX writes.
std::optional<FrdResults> readFrd(const std::string& path, std::string& error);

// The same of an .frd's text in `in`, with `error` set to what is wrong
// (without the file's name) when it is not what CalculiX writes.
std::optional<FrdResults> readFrd(std::istream& in, std::string& error);

double vonMises(const std::array<double, 6>& s);

struct FeatureResult {
  std::string feature;
  double maxDisplacement = 0;  // largest displacement magnitude at its nodes
  double maxVonMises = 0;      // largest von Mises stress at its nodes
};

// Per feature (in feature order, those with elements) over the nodes of its
// elements; `elementFeature` is indexed by element number - 1.
std::vector<FeatureResult> featureResults(const FrdResults& results,
                                          const std::vector<std::uint32_t>& elementFeature,
                                          const std::vector<std::string>& featureNames);

// The solved mesh as VTK XML with point data `displacement` and `von_mises`
// and cell data `feature`, through a temporary file and a rename; an error
// message on failure.
std::optional<std::string> writeResultsVtu(const FrdResults& results,
                                           const std::vector<std::uint32_t>& elementFeature,
                                           const std::string& path);

}  // namespace featc::solve
