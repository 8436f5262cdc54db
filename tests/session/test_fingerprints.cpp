// Every example's mesh, design and analysis view at the script's own sizing
// and the default seed, pinned by its fingerprint in
// tests/golden/fingerprints.txt: a change meant to move code, not to change
// meshes, leaves every line as it is. `FEATC_BLESS=1 ctest -R fingerprint`
// rewrites the file after an intended change of the meshes.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "session/meshing.hpp"
#include "session/meshing.hpp"
#include "session/evaluation.hpp"

using namespace featc;

namespace {

const std::vector<std::string> kExamples = {
    "bed",           "bracket",       "pins",          "rib",           "table",
    "remesh/simple_a", "remesh/simple_b", "remesh/tool1_a", "remesh/tool1_b", "remesh/tool1_c",
    "remesh/tool2_a", "remesh/tool2_b", "remesh/tool2_c", "remesh/tool3_a", "remesh/tool3_b"};

std::string hex(std::uint64_t value) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << value;
  return s.str();
}

// TetMesh::fingerprint's hash over a mixed mesh's points and every element.
std::uint64_t fingerprintOf(const mesh::MixedMesh& m) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ULL;
    }
  };
  for (const auto& p : m.points)
    for (double x : p) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      mix(bits);
    }
  for (const auto& t : m.tets)
    for (auto v : t) mix(v);
  for (const auto& t : m.triangles)
    for (auto v : t) mix(v);
  for (const auto& s : m.segments)
    for (auto v : s) mix(v);
  return h;
}

std::shared_ptr<const SourceFile> exampleSource(const std::string& name) {
  std::string path = std::string(FEATC_SOURCE_DIR) + "/examples/" + name + ".feat";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return std::make_shared<const SourceFile>(SourceFile{path, text.str()});
}

// "NAME VIEW FINGERPRINT NODES" of one view's mesh, as `featc mesh --view VIEW`
// makes it without a cache; "NAME VIEW fails" when it cannot be meshed.
std::string meshLine(const std::string& name, session::View view) {
  std::string prefix = name + (view == session::View::Design ? " design " : " analysis ");
  auto e = session::evaluateScript(exampleSource(name), {.overrides = {}, .buildGeometry = true});
  REQUIRE_FALSE(session::diagnosticsOf(e, session::View::Analysis).hasErrors());
  session::MeshRequest request;
  if (view == session::View::Analysis && session::hasPlatesOrBeams(e)) {
    auto options = session::mixedMeshOptions({.nodes = request.nodes, .size = request.size, .iterations = request.iterations, .seed = request.seed}, e.abstraction.settings);
    auto result = session::meshAnalysis(e, options);
    if (!result.mesh) return prefix + "fails";
    return prefix + hex(fingerprintOf(*result.mesh)) + " " + std::to_string(result.mesh->points.size());
  }
  if (view == session::View::Analysis && session::omittedFromSolidView(e)) return prefix + "fails";
  auto result = session::meshDesign(e, session::meshOptions(request, e.abstraction.settings), nullptr);
  if (!result.mesh) return prefix + "fails";
  return prefix + hex(result.mesh->fingerprint()) + " " + std::to_string(result.mesh->points.size());
}

}  // namespace

TEST_CASE("every example meshes to its pinned fingerprint in both views", "[mesh][slow]") {
  std::ostringstream lines;
  for (const std::string& name : kExamples)
    for (session::View view : {session::View::Design, session::View::Analysis}) lines << meshLine(name, view) << "\n";
  std::filesystem::path golden = std::string(FEATC_SOURCE_DIR) + "/tests/golden/fingerprints.txt";
  if (std::getenv("FEATC_BLESS")) {
    std::ofstream(golden) << lines.str();
    WARN("rewrote " << golden.string());
  }
  std::ifstream in(golden);
  std::ostringstream expected;
  expected << in.rdbuf();
  CHECK(lines.str() == expected.str());
}
