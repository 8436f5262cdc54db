// `featc diff`: the feature difference of two scripts on the command line.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "cli/commands.hpp"
#include "tests/support/cli.hpp"

using namespace featc;

namespace {

constexpr double kPi = std::numbers::pi;

using test::Run;
using test::runCli;

std::string diffCase(const std::string& name) {
  return std::string(FEATC_SOURCE_DIR) + "/tests/diff_cases/" + name;
}

std::filesystem::path temporary(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("featc_diff_" + std::to_string(::getpid()) + "_" + name);
}

const nlohmann::json& featureOf(const nlohmann::json& doc, const std::string& name) {
  for (const auto& f : doc["features"])
    if (f["name"] == name) return f;
  FAIL("no feature " << name);
  return doc;
}

}  // namespace

TEST_CASE("featc diff --json gives each feature's volumes by classification", "[cli]") {
  Run r = runCli({"diff", diffCase("fig5_11_original.feat"), diffCase("fig5_11_modified.feat"),
                  "--json"});
  REQUIRE(r.code == 0);
  auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["units"] == "mm");
  CHECK(doc["alignment"] == "origin");
  const auto& f2 = featureOf(doc, "F2");
  CHECK(f2["status"] == "changed");
  CHECK(f2["volume"]["persistent_identical"].get<double>() == Approx(4000 - 375 * kPi).epsilon(1e-9));
  CHECK(f2["volume"]["persistent_different"].get<double>() == Approx(375 * kPi).epsilon(1e-9));
  CHECK(f2["volume"]["new"].get<double>() == Approx(2000).epsilon(1e-9));
  CHECK(f2["volume"]["old"].get<double>() == 0);
  CHECK(f2["volume_by_classification"]["persistent-different: modified to additive"].get<double>() ==
        Approx(125 * kPi).epsilon(1e-9));
  const auto& f1 = featureOf(doc, "F1");
  CHECK(f1["faces"]["modified_to_boundary"]["area"].get<double>() == Approx(200).epsilon(1e-9));
  CHECK(f1["faces"]["modified_to_non_boundary"]["area"].get<double>() ==
        Approx(400 - 12.5 * kPi).epsilon(1e-9));
  CHECK(f1["persistent_identical_additive"].get<double>() == Approx(120000 - 500 * kPi).epsilon(1e-9));
  CHECK(doc["combined"]["new_volume"].get<double>() == Approx(2000 + 125 * kPi).epsilon(1e-9));
}

TEST_CASE("featc diff reports added and removed features", "[cli]") {
  Run forward = runCli({"diff", diffCase("fig5_8_original.feat"), diffCase("fig5_8_modified.feat"),
                        "--json"});
  Run reverse = runCli({"diff", diffCase("fig5_8_modified.feat"), diffCase("fig5_8_original.feat"),
                        "--json"});
  REQUIRE(forward.code == 0);
  REQUIRE(reverse.code == 0);
  auto added = featureOf(nlohmann::json::parse(forward.out), "F3");
  auto removed = featureOf(nlohmann::json::parse(reverse.out), "F3");
  CHECK(added["status"] == "added");
  CHECK(added["volume"]["new"] == 4000);
  CHECK(removed["status"] == "removed");
  CHECK(removed["volume"]["old"] == 4000);
}

TEST_CASE("featc diff prints a table and the changed faces", "[cli]") {
  Run r = runCli({"diff", diffCase("fig5_7_original.feat"), diffCase("fig5_7_modified.feat")});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("F1              changed    120000") != std::string::npos);
  CHECK(r.out.find("F1: modified to boundary 1 (area 400), modified to non-boundary 1 (area 400)") !=
        std::string::npos);
  CHECK(r.out.find("copycells (volume 124000), 0 newcells (volume 0)") != std::string::npos);
}

TEST_CASE("featc diff --align centre overlays on the feature centres", "[cli]") {
  Run r = runCli({"diff", diffCase("fig5_9_original.feat"), diffCase("fig5_9_modified.feat"),
                  "--align", "centre", "--json"});
  REQUIRE(r.code == 0);
  auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["alignment"] == "centre");
  CHECK(featureOf(doc, "F2")["volume"]["new"] == 1000);
}

TEST_CASE("featc diff -o writes a VTU coloured by classification", "[cli]") {
  auto path = temporary("fig5_12.vtu");
  Run r = runCli({"diff", diffCase("fig5_12_original.feat"), diffCase("fig5_12_modified.feat"),
                  "-o", path.string()});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("wrote " + path.string()) != std::string::npos);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  CHECK(text.find("<CellData Scalars=\"classification\">") != std::string::npos);
  CHECK(text.find("Name=\"dimension\"") != std::string::npos);
  CHECK(text.find("NumberOfCells=\"0\"") == std::string::npos);
}

TEST_CASE("featc diff usage errors exit with 2, script errors with 1", "[cli]") {
  std::string a = diffCase("fig5_7_original.feat"), b = diffCase("fig5_7_modified.feat");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  for (const auto& c : std::vector<Case>{
           {{"diff", a}, "needs ORIGINAL and MODIFIED files, got 1"},
           {{"diff", a, b, "--fast"}, "unknown option '--fast'"},
           {{"diff", a, b, "-o", "x.stl"}, "written as .vtu"},
           {{"diff", a, b, "--align", "corner"}, "--align takes 'origin' or 'centre'"},
           {{"diff", a, "/nonexistent/x.feat"}, "cannot read '/nonexistent/x.feat'"}}) {
    CAPTURE(c.args);
    Run r = runCli(c.args);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.says) != std::string::npos);
    CHECK(r.err.find("Try 'featc diff --help'.") != std::string::npos);
  }
  auto broken = temporary("broken.feat");
  std::ofstream(broken) << "block a(width = 1, length = 1, height = 0);\n";
  Run r = runCli({"diff", a, broken.string()});
  std::filesystem::remove(broken);
  CHECK(r.code == 1);
  CHECK(r.err.find("broken.feat:1:") != std::string::npos);
  CHECK(r.out.empty());

  Run missing = runCli({"diff", a, b, "-o", "/nonexistent-dir/d.vtu"});
  CHECK(missing.code == 1);
  CHECK(missing.err.find("cannot write '/nonexistent-dir/d.vtu'") != std::string::npos);
}

TEST_CASE("featc diff handles one-feature and empty scripts", "[cli]") {
  auto one = temporary("one.feat"), wider = temporary("wider.feat"), empty = temporary("empty.feat");
  std::ofstream(one) << "block a(width = 10, length = 10, height = 10);\n";
  std::ofstream(wider) << "block a(width = 12, length = 10, height = 10);\n";
  std::ofstream(empty) << "# nothing\n";
  Run same = runCli({"diff", one.string(), one.string(), "--json"});
  Run grown = runCli({"diff", one.string(), wider.string(), "--json"});
  Run added = runCli({"diff", empty.string(), one.string(), "--json"});
  Run nothing = runCli({"diff", empty.string(), empty.string(), "--json"});
  for (const auto& path : {one, wider, empty}) std::filesystem::remove(path);
  for (const Run* r : {&same, &grown, &added, &nothing}) REQUIRE(r->code == 0);
  CHECK(featureOf(nlohmann::json::parse(same.out), "a")["status"] == "unchanged");
  auto a = featureOf(nlohmann::json::parse(grown.out), "a");
  CHECK(a["volume"]["persistent_identical"] == 1000);
  CHECK(a["volume"]["new"] == 200);
  CHECK(featureOf(nlohmann::json::parse(added.out), "a")["volume"]["new"] == 1000);
  CHECK(nlohmann::json::parse(nothing.out)["features"].empty());
}
