// Verification against closed forms: the scripts in tests/data/solve/
// run through the real pipeline — parse, analysis view, mesh, CalculiX deck,
// ccx, .frd — and the deflection they report is compared with beam theory
// and Kirchhoff's plate solutions.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solve/results.hpp"
#include "solve/run.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace featc::test {
namespace {

constexpr double kE = 210000, kNu = 0.3;

std::string script(const std::string& name) { return std::string(FEATC_SOURCE_DIR) + "/tests/data/solve/" + name; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `featc run SCRIPT --view analysis --mesh --solve --json` with its deck in
// `dir`; the --json document.
nlohmann::json solve(const std::string& name, const TempDir& dir) {
  auto r = runCli({"run", script(name), "--view", "analysis", "--mesh", "--solve", "--json", "-o",
                   dir.file("job.inp")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  return nlohmann::json::parse(r.out);
}

double maxDisplacement(const nlohmann::json& doc, const std::string& feature) {
  for (const auto& r : doc.at("results"))
    if (r.at("feature") == feature) return r.at("max_displacement").get<double>();
  FAIL("no result for " << feature);
  return 0;
}

// The cantilever of the three scripts: 200 x 20 x 4 mm, 100 N at its tip.
double cantileverDeflection() {
  double inertia = 20 * std::pow(4.0, 3) / 12;
  return 100 * std::pow(200.0, 3) / (3 * kE * inertia);
}

double relativeError(double value, double exact) { return std::abs(value - exact) / exact; }

TEST_CASE("a cantilever kept 3D (C3D10) deflects within 5 % of beam theory", "[solve][slow]") {
  TempDir dir("featc_solve");
  auto doc = solve("cantilever_solid.feat", dir);
  double w = maxDisplacement(doc, "bar");
  INFO("tip deflection " << w << ", beam theory " << cantileverDeflection());
  CHECK(relativeError(w, cantileverDeflection()) < 0.05);
  CHECK(doc.at("mesh").at("tets").get<int>() > 0);
  CHECK(readFile(dir.file("job.inp")).find("TYPE=C3D10") != std::string::npos);
}

TEST_CASE("a cantilever plate (S6) deflects within 3 % of beam theory", "[solve]") {
  TempDir dir("featc_solve");
  auto doc = solve("cantilever_plate.feat", dir);
  double w = maxDisplacement(doc, "bar");
  INFO("tip deflection " << w << ", beam theory " << cantileverDeflection());
  CHECK(relativeError(w, cantileverDeflection()) < 0.03);
  std::string deck = readFile(dir.file("job.inp"));
  CHECK(deck.find("TYPE=S6") != std::string::npos);
  CHECK(deck.find("*SHELL SECTION, ELSET=E0_bar, MATERIAL=M0_steel\n4\n") != std::string::npos);
}

TEST_CASE("a cantilever beam (B32R) deflects within 3 % of beam theory", "[solve]") {
  TempDir dir("featc_solve");
  auto doc = solve("cantilever_beam.feat", dir);
  double w = maxDisplacement(doc, "bar");
  INFO("tip deflection " << w << ", beam theory " << cantileverDeflection());
  CHECK(relativeError(w, cantileverDeflection()) < 0.03);
  // The cross-section the beam dropped: 20 along world y (its 1-direction), 4 along z.
  CHECK(readFile(dir.file("job.inp")).find("SECTION=RECT\n20, 4\n0, 1, 0\n") != std::string::npos);
}

TEST_CASE("a round cantilever beam (CIRC section) deflects within 3 % of beam theory", "[solve]") {
  TempDir dir("featc_solve");
  auto doc = solve("cantilever_rod.feat", dir);
  double exact = 100 * std::pow(200.0, 3) / (3 * kE * M_PI * std::pow(5.0, 4) / 4);
  double w = maxDisplacement(doc, "bar");
  INFO("tip deflection " << w << ", beam theory " << exact);
  CHECK(relativeError(w, exact) < 0.03);
  // CalculiX's CIRC takes the diameters of the section.
  CHECK(readFile(dir.file("job.inp")).find("SECTION=CIRC\n10, 10\n") != std::string::npos);
}

double plateStiffness(double thickness) { return kE * std::pow(thickness, 3) / (12 * (1 - kNu * kNu)); }

// The z displacement of largest magnitude in a result file.
double largestZ(const std::string& frdPath) {
  std::string error;
  auto frd = solve::readFrd(frdPath, error);
  REQUIRE(frd);
  double z = 0;
  for (const auto& u : frd->displacement)
    if (std::abs(u[2]) > std::abs(z)) z = u[2];
  return z;
}

TEST_CASE("a clamped square plate under pressure deflects within 5 % of Kirchhoff's solution",
          "[solve]") {
  TempDir dir("featc_solve");
  auto doc = solve("square_plate.feat", dir);
  double exact = 0.00126 * 0.01 * std::pow(100.0, 4) / plateStiffness(1);
  double w = maxDisplacement(doc, "sheet");
  INFO("centre deflection " << w << ", Kirchhoff " << exact);
  CHECK(relativeError(w, exact) < 0.05);
  // A pressure on the top pushes down.
  CHECK(largestZ(dir.file("job.frd")) < 0);
}

// The language's `fix` holds rotations too; a simply supported plate holds
// only its edges' displacements, so the test drops the deck's holds of
// rotations (DOFs 4-6, node by node) and runs ccx on it itself.
TEST_CASE("a simply supported square plate under pressure deflects within 5 % of Kirchhoff's solution",
          "[solve]") {
  TempDir dir("featc_solve");
  auto r = runCli({"run", script("square_plate.feat"), "--view", "analysis", "--mesh", "-o", dir.file("job.inp")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::string deck = readFile(dir.file("job.inp"));
  std::size_t rotations = 0;
  for (std::size_t at = deck.find(", 4, 6\n"); at != std::string::npos; at = deck.find(", 4, 6\n", at)) {
    std::size_t line = deck.rfind('\n', at) + 1;
    deck.erase(line, at + 7 - line);
    at = line;
    ++rotations;
  }
  REQUIRE(rotations > 0);
  std::ofstream(dir.file("hinged.inp")) << deck;
  auto run = solve::runCalculix(dir.file("hinged.inp"));
  INFO(run.message);
  REQUIRE(run.ok);
  double exact = 0.00406 * 0.01 * std::pow(100.0, 4) / plateStiffness(1);
  double w = -largestZ(run.frd.string());
  INFO("centre deflection " << w << ", Kirchhoff " << exact);
  CHECK(relativeError(w, exact) < 0.05);
}

}  // namespace
}  // namespace featc::test
