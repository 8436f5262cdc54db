// libFuzzer target: any text given to readFrd must come back as results or
// a reason, never as a crash, a hang, a leak or an exception. Results it
// accepts go through featureResults, as after a solve, and must keep what
// writeResultsVtu relies on (a value per node, every element's nodes known);
// a broken one traps, so that libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "solve/results.hpp"

namespace {

using namespace featc::solve;

void checkResults(const FrdResults& r) {
  std::size_t n = r.nodeNumbers.size();
  if (r.points.size() != n || r.displacement.size() != n) __builtin_trap();
  if (!r.stress.empty() && r.stress.size() != n) __builtin_trap();
  for (const auto& [number, index] : r.nodeIndex)
    if (index >= n || r.nodeNumbers[index] != number) __builtin_trap();
  for (const FrdElement& e : r.elements)
    for (std::uint32_t node : e.nodes)
      if (!r.nodeIndex.count(node)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string error;
  auto results = readFrd(in, error);
  if (!results) {
    if (error.empty()) __builtin_trap();
    return 0;
  }
  checkResults(*results);
  // Every element of one feature, as a deck of one part numbers them.
  std::vector<std::uint32_t> elementFeature(results->elements.size(), 0);
  featureResults(*results, elementFeature, {"part"});
  return 0;
}
