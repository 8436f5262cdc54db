// Golden tests: the real featc over examples/, tests/golden/names/ and
// tests/golden/errors/, its output against the *.expected files that
// tests/golden/bless.sh writes.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kSource = FEATC_SOURCE_DIR;

// Runs featc from the source directory, so that paths print as in the README.
featc::test::ProcessOutput runFromSource(const std::string& args, bool withStderr, const std::string& input = "") {
  return featc::test::runFeatcProcess(kSource, args, {.inputFile = input, .withStderr = withStderr});
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Equal but for numbers, which may differ by 1e-9 relative: the last digits
// of an OCCT volume are not part of the contract.
void requireSameJson(const json& actual, const json& expected, const std::string& where) {
  INFO(where);
  if (expected.is_number() && actual.is_number()) {
    double a = actual.get<double>(), e = expected.get<double>();
    CHECK(std::abs(a - e) <= 1e-9 * std::max(1.0, std::abs(e)));
    return;
  }
  REQUIRE(actual.type() == expected.type());
  if (expected.is_object()) {
    std::vector<std::string> actualKeys, expectedKeys;
    for (const auto& [k, v] : actual.items()) actualKeys.push_back(k);
    for (const auto& [k, v] : expected.items()) expectedKeys.push_back(k);
    REQUIRE(actualKeys == expectedKeys);
    for (const auto& [k, v] : expected.items()) requireSameJson(actual[k], v, where + "." + k);
  } else if (expected.is_array()) {
    REQUIRE(actual.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
      requireSameJson(actual[i], expected[i], where + "[" + std::to_string(i) + "]");
  } else {
    CHECK(actual == expected);
  }
}

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every example's --json output matches its golden file", "[cli][golden]") {
  auto examples = filesIn(kSource / "examples", ".feat");
  REQUIRE(examples.size() >= 5);
  for (const auto& example : examples) {
    for (const std::string view : {"design", "analysis"}) {
      std::string name = example.stem().string() + "." + view + ".json";
      auto out = runFromSource("run examples/" + example.filename().string() + " --view " + view + " --json",
                       false);
      INFO(name);
      REQUIRE(out.code == 0);
      auto expected = json::parse(readFile(kSource / "tests/golden" / name));
      requireSameJson(json::parse(out.text), expected, name);
    }
  }
}

TEST_CASE("every error case prints its golden diagnostics", "[cli][golden]") {
  auto cases = filesIn(kSource / "tests/golden/errors", ".feat");
  REQUIRE(cases.size() >= 5);
  for (const auto& script : cases) {
    auto relative = fs::relative(script, kSource).string();
    auto out = runFromSource("check " + relative, true);
    INFO(relative);
    std::string actual = out.text + "exit: " + std::to_string(out.code) + "\n";
    CHECK(actual == readFile(fs::path(script).replace_extension(".expected")));
  }
}

TEST_CASE("the faces of a hole, a split top, coincident faces, a notch and an adjusted plate's edges are named as the script names them",
          "[cli][golden][names]") {
  auto cases = filesIn(kSource / "tests/golden/names", ".feat");
  REQUIRE(cases.size() >= 3);
  for (const auto& script : cases)
    for (const std::string view : {"design", "analysis"}) {
      auto relative = fs::relative(script, kSource).string();
      auto out = runFromSource("run " + relative + " --view " + view + " --faces", true);
      INFO(relative << " " << view);
      CHECK(out.code == 0);
      CHECK(out.text == readFile(fs::path(script).replace_extension("." + view + ".expected")));
    }
}

TEST_CASE("featc repl remeshes after an edit, driven through standard input", "[cli][golden][remesh]") {
  auto out = runFromSource("repl examples/rib.feat", true, "tests/golden/repl/rib_remesh.txt");
  CHECK(out.code == 0);
  INFO(out.text);
  CHECK_THAT(out.text, Catch::StartsWith("examples/rib.feat: ") && Catch::Contains("rib_h = 20\nremeshed: ") &&
                           Catch::Contains("undone: rib_h = 20 (now 25)\nremeshed: ") &&
                           Catch::Contains("the last full mesh took "));
}

TEST_CASE("featc repl reads its commands from standard input", "[cli][golden]") {
  auto out = runFromSource("repl examples/bed.feat", true, "tests/golden/repl/bed_session.txt");
  CHECK(out.code == 1);  // its last edit fails on purpose
  CHECK(out.text ==
        "analysis head.width = 900 by W = 920 (exact, 6 derivations)\n"
        "t = 25\n"
        "  param t: 20 -> 25\n"
        "  param W: 900 -> 920\n"
        "  head.width: design 900 -> 920, analysis 880 -> 895\n"
        "  head.length: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n"
        "  rail_l.width: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n"
        "  rail_l.length: design 1960 -> 1950, analysis 1980 -> 1975\n"
        "  rail_l.height: design 200 -> 200, analysis 190 -> 187.5\n"
        "  rail_r.width: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n"
        "  rail_r.length: design 1960 -> 1950, analysis 1980 -> 1975\n"
        "  rail_r.height: design 200 -> 200, analysis 190 -> 187.5\n"
        "  foot.width: design 900 -> 920, analysis 880 -> 895\n"
        "  foot.length: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n"
        "  base.width: design 860 -> 870, analysis 880 -> 895\n"
        "  base.length: design 1960 -> 1950, analysis 1980 -> 1975\n"
        "  base.height: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n"
        "undone: t = 25 (now 20)\n"
        "t = 20\nh = 200\nH = 450\nL = 2000\nW = 920\nz0 = 150\n"
        "error: the edit was not made: 'nope' is not a model parameter\n");
}
