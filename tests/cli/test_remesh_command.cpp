// Remeshing from the command line: `featc mesh` keeps its model
// and mesh in a cache beside the output and remeshes from it when the
// script was edited; --from OLD.feat remeshes from another script; --full
// meshes from scratch. The REPL remeshes after every edit once it meshed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/commands.hpp"
#include "session/meshing.hpp"
#include "cli/repl.hpp"
#include "session/session.hpp"
#include "mesh/cache.hpp"
#include "cli/mesh_report.hpp"
#include "cli/repl.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/text.hpp"

using namespace featc;
using nlohmann::json;

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run featcMesh(std::vector<std::string> args) {
  std::ostringstream out, err;
  args.insert(args.begin(), "mesh");
  int code = cli::runFeatc(args, out, err);
  return {code, out.str(), err.str()};
}

json meshJson(std::vector<std::string> args) {
  args.push_back("--json");
  Run r = featcMesh(args);
  INFO(r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// examples/rib.feat with the rib `front_offset` from the body's front.
std::string ribScript(const std::string& frontOffset) {
  return test::edited(readFile(std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat"),
                      "position rib.front to body.front = (l - rib_t) / 2;",
                      "position rib.front to body.front = " + frontOffset + ";");
}

bool volumeMatches(const json& j) {
  double model = j["model_volume"].get<double>();
  return std::abs(j["volume"].get<double>() - model) < 0.005 * model;
}

}  // namespace

TEST_CASE("meshing an edited script again remeshes from the cache beside the output", "[remesh][cli]") {
  test::TempDir dir("featc_remesh_cli");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  writeFile(script, ribScript("27"));
  json first = meshJson({script, "--nodes", "2000", "-o", out});
  CHECK_FALSE(first.contains("remesh"));
  CHECK(std::filesystem::exists(mesh::meshCachePath(out)));

  SECTION("an unchanged script reuses every node and writes the same mesh") {
    std::string before = readFile(out);
    json again = meshJson({script, "--nodes", "2000", "-o", out});
    REQUIRE(again.contains("remesh"));
    CHECK(again["remesh"]["unchanged"].get<bool>());
    CHECK(again["remesh"]["reused"] == first["nodes"]);
    CHECK(readFile(out) == before);
  }
  SECTION("a translated rib reuses most nodes") {
    writeFile(script, ribScript("10"));
    json edited = meshJson({script, "--nodes", "2000", "-o", out});
    REQUIRE(edited.contains("remesh"));
    CHECK(edited["remesh"]["from"] == mesh::meshCachePath(out));
    CHECK_FALSE(edited["remesh"]["unchanged"].get<bool>());
    CHECK(edited["remesh"]["reused"].get<int>() > edited["nodes"].get<int>() / 2);
    CHECK(edited["remesh"]["kept_elements"].get<int>() > edited["elements"]["tetra"].get<int>() / 4);
    // Only samples near the change pull: some, not all.
    int pulling = edited["remesh"]["active_samples"].get<int>() + edited["remesh"]["border_samples"].get<int>();
    CHECK(edited["remesh"]["active_samples"].get<int>() > 0);
    CHECK(pulling < edited["samples"]["face"].get<int>() + edited["samples"]["edge"].get<int>());
    CHECK(volumeMatches(edited));
    CHECK(edited["quality"]["q_min"].get<double>() >= 0.1);
  }
  SECTION("--full meshes from scratch") {
    json full = meshJson({script, "--nodes", "2000", "--full", "-o", out});
    CHECK_FALSE(full.contains("remesh"));
  }
  SECTION("a damaged cache is a warning, and the script is meshed from scratch") {
    writeFile(mesh::meshCachePath(out), "featc-mesh-cache 2\n\x01");
    Run r = featcMesh({script, "--nodes", "2000", "-o", out, "--json"});
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Catch::Contains("warning: the mesh cache") && Catch::Contains("meshing from scratch"));
    CHECK_FALSE(json::parse(r.out).contains("remesh"));
  }
  SECTION("a cache of graded sizing is not used for uniform sizing") {
    json other = meshJson({script, "--nodes", "2000", "--uniform", "-o", out});
    CHECK_FALSE(other.contains("remesh"));
  }
  SECTION("another seed or iteration count meshes from scratch") {
    std::string before = readFile(out);
    json seeded = meshJson({script, "--nodes", "2000", "--seed", "7", "-o", out});
    CHECK_FALSE(seeded.contains("remesh"));
    CHECK(readFile(out) != before);
    json longer = meshJson({script, "--nodes", "2000", "--seed", "7", "--iterations", "12", "-o", out});
    CHECK_FALSE(longer.contains("remesh"));
  }
}

TEST_CASE("a remesh whose worst element is below q 0.1 is meshed from scratch instead", "[remesh][cli]") {
  // A cache whose mesh has one tet turned inside out, far from the edit (a
  // damaged cache, as a reader could not tell): the remesh keeps that tet,
  // and its worst element sends it to the mesher from scratch. (No edit of
  // the examples reaches this fallback since copies near a face that moved
  // go onto it: docs/decisions/0019.)
  test::TempDir dir("featc_remesh_fallback");
  std::string script = dir.file("simple.feat"), out = dir.file("simple.msh"), full = dir.file("full.msh");
  std::string simple = readFile(std::string(FEATC_SOURCE_DIR) + "/examples/remesh/simple_a.feat");
  writeFile(script, simple);
  json first = meshJson({script, "--nodes", "3000", "-o", out});
  std::string size = std::to_string(first["spacing"].get<double>());
  auto cached = mesh::readMeshCache(mesh::meshCachePath(out));
  REQUIRE(std::holds_alternative<mesh::MeshCache>(cached));
  auto& cache = std::get<mesh::MeshCache>(cached);
  auto& previous = std::get<mesh::TetMesh>(cache.mesh);
  // The top block moves from x = 20 to 50 on the base (100 x 60 x 20).
  auto fromChange = [&previous](const mesh::Tet& t) { return distance(previous.points[t[0]], {50, 25, 20}); };
  auto farthest = std::max_element(previous.tets.begin(), previous.tets.end(),
                                   [&](const mesh::Tet& a, const mesh::Tet& b) { return fromChange(a) < fromChange(b); });
  std::swap((*farthest)[0], (*farthest)[1]);
  REQUIRE_FALSE(mesh::writeMeshCache(cache, mesh::meshCachePath(out)));
  writeFile(script, readFile(std::string(FEATC_SOURCE_DIR) + "/examples/remesh/simple_b.feat"));

  json edited = meshJson({script, "--size", size, "-o", out});
  REQUIRE(edited["remesh"]["from_scratch"] == true);
  CHECK_THAT(edited["remesh"]["why_from_scratch"].get<std::string>(),
             Catch::StartsWith("the remesh's worst element has q -") && Catch::EndsWith(", below 0.1"));
  CHECK(edited["remesh"]["new"] == edited["nodes"]);
  CHECK(volumeMatches(edited));
  CHECK(edited["quality"]["q_min"].get<double>() >= 0.1);
  // The mesh from scratch is the one --full makes.
  meshJson({script, "--size", size, "--full", "-o", full});
  CHECK(readFile(out) == readFile(full));
}

TEST_CASE("a mesh from scratch in place of a remesh says why", "[remesh][cli]") {
  mesh::RemeshStats stats;
  stats.fromScratch = true;
  stats.whyFromScratch = "the node density changed";
  stats.created = 5;
  stats.seconds = 1.5;
  CHECK(cli::remeshSummary(stats) == "meshed from scratch: the node density changed, 5 new nodes in 1.5 s\n");
}

TEST_CASE("featc mesh --from OLD.feat remeshes from OLD's mesh", "[remesh][cli]") {
  test::TempDir dir("featc_remesh_from");
  std::string old = dir.file("old.feat"), edited = dir.file("new.feat"), out = dir.file("new.vtu");
  writeFile(old, ribScript("27"));
  writeFile(edited, ribScript("10"));
  json j = meshJson({edited, "--from", old, "--nodes", "2000", "-o", out});
  REQUIRE(j.contains("remesh"));
  CHECK(j["remesh"]["from"] == old);
  CHECK(j["remesh"]["reused"].get<int>() > 0);
  CHECK(volumeMatches(j));

  Run text = featcMesh({edited, "--from", old, "--nodes", "2000", "-o", out});
  CHECK(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("remeshed: ") && Catch::Contains("from " + old));
}

TEST_CASE("featc mesh --from reports a bad OLD script and bad flags", "[remesh][cli]") {
  test::TempDir dir("featc_remesh_bad");
  std::string script = dir.file("rib.feat"), broken = dir.file("broken.feat"), out = dir.file("o.msh");
  writeFile(script, ribScript("27"));
  writeFile(broken, "units mm;\nblock a(width = 1, length = 2);\nblock a(width = 1, length = 2, height = 3);\n");
  Run r = featcMesh({script, "--from", broken, "--nodes", "2000", "-o", out});
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("broken.feat:"));
  CHECK(featcMesh({script, "--from", dir.file("missing.feat"), "-o", out}).code == 2);
  CHECK(featcMesh({script, "--from", script, "--full", "-o", out}).code == 2);
  CHECK(featcMesh({script, "-o", out, "--from"}).code == 2);
}

TEST_CASE("featc mesh --view analysis --from OLD.feat remeshes the bed's plates", "[remesh][cli][mixed]") {
  test::TempDir dir("featc_remesh_mixed");
  std::string bed = std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat", out = dir.file("bed.vtu");
  json same = meshJson({bed, "--view", "analysis", "--from", bed, "-o", out});
  CHECK(same["remesh"]["unchanged"] == true);
  CHECK(same["remesh"]["reused"] == same["nodes"]);
  CHECK(same["remesh"]["new"] == 0);

  std::string wider = dir.file("wider.feat");
  writeFile(wider, test::edited(readFile(bed), "param W  = 900;", "param W  = 920;"));
  json edited = meshJson({wider, "--view", "analysis", "--from", bed, "-o", out});
  const json& r = edited["remesh"];
  CHECK(r["from"] == bed);
  CHECK(r["unchanged"] == false);
  CHECK(r["from_scratch"] == false);
  CHECK(r["reused"].get<std::size_t>() > edited["nodes"].get<std::size_t>() / 2);
  CHECK(r["reused"].get<std::size_t>() + r["moved"].get<std::size_t>() + r["new"].get<std::size_t>() ==
        edited["nodes"].get<std::size_t>());
  CHECK(edited["quality"]["triangle_q_min"].get<double>() > 0.3);
  Run plain = featcMesh({wider, "--view", "analysis", "--from", bed, "-o", out});
  CHECK(plain.code == 0);
  CHECK_THAT(plain.out, Catch::Contains("remeshed: ") && Catch::Contains("from " + bed));

  std::string solids = dir.file("solids.feat");
  writeFile(solids, "units mm;\nblock a(width = 10, length = 10, height = 10);\n");
  // Solids give the plates nothing to be copied from: meshed from scratch, and said so.
  json noPlates = meshJson({wider, "--view", "analysis", "--from", solids, "-o", out});
  CHECK(noPlates["remesh"]["from_scratch"] == true);
  CHECK(noPlates["remesh"]["reused"] == 0);
  CHECK(noPlates["remesh"]["new"] == noPlates["nodes"]);
  json scratch = meshJson({wider, "--view", "analysis", "--full", "-o", out});
  CHECK(noPlates["nodes"] == scratch["nodes"]);
  CHECK(noPlates["elements"] == scratch["elements"]);
  Run plainNoPlates = featcMesh({wider, "--view", "analysis", "--from", solids, "-o", out});
  CHECK(plainNoPlates.code == 0);
  CHECK_THAT(plainNoPlates.out, Catch::Contains("meshed from scratch: the analysis view of '" + solids +
                                                "' has no plates or beams, "));
}

// examples/bed.feat with the width `W`.
std::string bedScript(const std::string& width) {
  return test::edited(readFile(std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat"), "param W  = 900;",
                      "param W  = " + width + ";");
}

TEST_CASE("meshing an edited script's analysis view again remeshes its plates from the cache", "[remesh][cli][mixed]") {
  test::TempDir dir("featc_remesh_mixed_cache");
  std::string script = dir.file("bed.feat"), original = dir.file("original.feat"), out = dir.file("bed.vtu");
  writeFile(script, bedScript("900"));
  writeFile(original, bedScript("900"));
  json first = meshJson({script, "--view", "analysis", "-o", out});
  CHECK_FALSE(first.contains("remesh"));
  REQUIRE(std::filesystem::exists(mesh::meshCachePath(out)));

  SECTION("an unchanged script gives the cached mesh itself") {
    std::string before = readFile(out);
    json again = meshJson({script, "--view", "analysis", "-o", out});
    REQUIRE(again.contains("remesh"));
    CHECK(again["remesh"]["unchanged"] == true);
    CHECK(again["remesh"]["reused"] == first["nodes"]);
    CHECK(again["quality"] == first["quality"]);
    CHECK(readFile(out) == before);
  }
  SECTION("a wider bed is remeshed from the cache as from the original script") {
    writeFile(script, bedScript("920"));
    json edited = meshJson({script, "--view", "analysis", "-o", out});
    const json& r = edited["remesh"];
    CHECK(r["from"] == mesh::meshCachePath(out));
    CHECK(r["unchanged"] == false);
    CHECK(r["from_scratch"] == false);
    CHECK(r["reused"].get<std::size_t>() > edited["nodes"].get<std::size_t>() / 2);
    std::string cached = readFile(out);
    std::string fromOriginal = dir.file("from_original.vtu");
    json same = meshJson({script, "--view", "analysis", "--from", original, "-o", fromOriginal});
    CHECK(same["remesh"]["reused"] == r["reused"]);
    CHECK(readFile(fromOriginal) == cached);

    // The cache now holds the wider bed's mesh: --from the wider script uses it.
    writeFile(original, bedScript("920"));
    json fromCache = meshJson({script, "--view", "analysis", "--from", original, "-o", out});
    CHECK(fromCache["remesh"]["unchanged"] == true);
    CHECK(readFile(out) == cached);
  }
  SECTION("--full meshes from scratch") {
    writeFile(script, bedScript("920"));
    CHECK_FALSE(meshJson({script, "--view", "analysis", "--full", "-o", out}).contains("remesh"));
  }
}

TEST_CASE("a cache of a tet mesh is not used for a mixed mesh, nor one of a mixed mesh for tets", "[remesh][cli][mixed]") {
  // examples/rib.feat: a rib 6 thick is a plate of the analysis view, 10 thick a solid.
  test::TempDir dir("featc_remesh_cache_kind");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.vtu");
  std::string text = readFile(std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat");
  auto withRib = [&text](const std::string& thickness) {
    return test::edited(text, "param rib_t = 6;", "param rib_t = " + thickness + ";");
  };
  writeFile(script, withRib("6"));
  REQUIRE(meshJson({script, "--view", "analysis", "--nodes", "3000", "-o", out})["elements"]["triangle"] > 0);
  writeFile(script, withRib("10"));
  json solid = meshJson({script, "--view", "analysis", "--nodes", "3000", "-o", out});
  CHECK(solid.contains("model_volume"));  // a tet mesh's document
  CHECK_FALSE(solid.contains("remesh"));
  writeFile(script, withRib("7"));
  json plate = meshJson({script, "--view", "analysis", "--nodes", "3000", "-o", out});
  CHECK(plate.contains("model_area"));  // a mixed mesh's document
  CHECK_FALSE(plate.contains("remesh"));
}

TEST_CASE("the analysis view's warnings are reported once", "[cli][mixed]") {
  // A small plate stacked on a large one: its mid-surface floats above the
  // other's, a gap the view cannot close.
  test::TempDir dir("featc_mixed_warnings");
  writeFile(dir.file("stacked.feat"), "plate a(width = 100, length = 100, thickness = 4);\n"
                                      "plate b(width = 20, length = 20, thickness = 2);\nattach b.bottom to a.top;\n"
                                      "position b.left to a.left = 10; position b.front to a.front = 10;\n");
  Run r = featcMesh({dir.file("stacked.feat"), "--view", "analysis", "--nodes", "3000", "-o", dir.file("stacked.vtu")});
  REQUIRE(r.code == 0);
  const std::string warning = "the analysis view cannot keep this constraint";
  auto first = r.err.find(warning);
  REQUIRE(first != std::string::npos);
  CHECK(r.err.find(warning, first + 1) == std::string::npos);
}

TEST_CASE("the REPL remeshes after every edit once it has meshed", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_repl");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  writeFile(script, ribScript("27"));
  std::istringstream in("set rib_h = 30\n"
                        "mesh --nodes 2000 -o " + out + "\n"
                        "set rib_h = 20\n"
                        "undo\n"
                        "mesh --nodes 2000 -o rib.stl\n"
                        "mesh --nodes lots\n");
  std::ostringstream outText, err;
  REQUIRE(cli::runRepl(script, in, outText, err, /*interactive=*/false) == cli::kExitScriptError);
  std::string text = outText.str();
  // No mesh yet: the first edit does not remesh.
  auto meshed = text.find("boundary triangles in");
  REQUIRE(meshed != std::string::npos);
  CHECK(text.substr(0, meshed).find("remeshed") == std::string::npos);
  // The edit and its undo each remesh, reporting reuse and the full mesh's time.
  auto after = text.substr(meshed);
  std::size_t remeshes = 0;
  for (auto at = after.find("remeshed: "); at != std::string::npos; at = after.find("remeshed: ", at + 1)) ++remeshes;
  CHECK(remeshes == 2);
  CHECK_THAT(after, Catch::Contains("nodes reused, ") && Catch::Contains("the last full mesh took "));
  CHECK(std::filesystem::exists(out));
  CHECK_THAT(err.str(), Catch::Contains("unknown mesh format of 'rib.stl'"));
  CHECK_THAT(err.str(), Catch::Contains("--nodes takes an integer"));
}

namespace {

// A session over the rib (27 from the front), written to `script`.
// What the REPL prints of a mesh or remesh.
std::string said(const session::MeshOutcome& outcome) { return cli::meshOutcomeText(outcome, "rib.feat"); }

session::Session ribSession(const std::string& script) {
  writeFile(script, ribScript("27"));
  session::Session session(std::make_shared<const SourceFile>(SourceFile{script, readFile(script)}));
  REQUIRE(session.loaded());
  return session;
}

// The same, meshed at 2,000 nodes into `out`.
session::Session meshedRib(const std::string& script, const std::string& out) {
  session::Session session = ribSession(script);
  session::MeshRequest request;
  request.nodes = 2000;
  REQUIRE(session.meshCurrent(request, out).applied);
  return session;
}

}  // namespace

TEST_CASE("undo and redo bring back each state's mesh as it was, and a saved session goes on remeshing",
          "[remesh][repl]") {
  test::TempDir dir("featc_remesh_undo");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  session::Session session = meshedRib(script, out);
  std::string original = readFile(out);

  REQUIRE(session.setDesign("rib_h", "20").applied);
  auto edited = session.remeshCurrent();
  REQUIRE(edited.applied);
  CHECK_THAT(said(edited), Catch::Contains(" moved, "));
  std::string afterEdit = readFile(out);
  CHECK(afterEdit != original);

  REQUIRE(session.undo());
  auto undone = session.remeshCurrent();
  REQUIRE(undone.applied);
  CHECK_THAT(said(undone), Catch::StartsWith("remeshed: nothing changed, all "));
  CHECK(readFile(out) == original);

  REQUIRE(session.redo());
  auto redone = session.remeshCurrent();
  REQUIRE(redone.applied);
  CHECK_THAT(said(redone), Catch::StartsWith("remeshed: nothing changed, all "));
  CHECK(readFile(out) == afterEdit);

  // Saving over the script makes it the new start; the mesh stays kept.
  REQUIRE(session.save(std::nullopt).saved());
  REQUIRE(session.hasMesh());
  REQUIRE(session.setDesign("rib_h", "25").applied);
  auto afterSave = session.remeshCurrent();
  REQUIRE(afterSave.applied);
  CHECK_THAT(said(afterSave), Catch::Contains(" moved, "));
}

TEST_CASE("the session reports each VTM iteration of a mesh and of the remeshes after edits", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_progress");
  std::string script = dir.file("rib.feat");
  session::Session session = ribSession(script);
  std::vector<int> iterations;
  session.setProgress([&](const mesh::IterationStats& s) { iterations.push_back(s.iteration); });
  session::MeshRequest request;
  request.nodes = 2000;
  request.iterations = 6;
  REQUIRE(session.meshCurrent(request, std::nullopt).applied);
  CHECK(iterations == std::vector<int>{1, 2, 3, 4, 5, 6});

  iterations.clear();
  REQUIRE(session.setDesign("rib_h", "20").applied);
  REQUIRE(session.remeshCurrent().applied);
  CHECK(iterations == std::vector<int>{1, 2, 3, 4, 5, 6});  // the local optimisation's

  // Saving over the script keeps the session's progress report with its mesh.
  iterations.clear();
  REQUIRE(session.save(std::nullopt).saved());
  REQUIRE(session.setDesign("rib_h", "25").applied);
  REQUIRE(session.remeshCurrent().applied);
  CHECK(iterations.size() == 6);
}

TEST_CASE("an edit that changes the volume much remeshes at the kept mesh's density", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_density");
  std::string script = dir.file("rib.feat");
  session::Session session = ribSession(script);
  session::MeshRequest request;
  request.nodes = 2000;
  REQUIRE(session.meshCurrent(request, std::nullopt).applied);

  // The block and the rib 30 % wider: at 2,000 nodes the spacing would be 8 % finer.
  REQUIRE(session.setDesign("w", "130").applied);
  auto wider = session.remeshCurrent();
  REQUIRE(wider.applied);
  CHECK_THAT(said(wider), Catch::StartsWith("remeshed: ") && Catch::Contains(" moved, "));
}

namespace {

// The session's analysis view meshed at `nodes` nodes into `out`: the file written.
std::string meshAnalysisView(session::Session& session, const std::string& out, std::size_t nodes) {
  REQUIRE(session.loaded());
  session::MeshRequest request;
  request.nodes = nodes;
  REQUIRE(session.meshCurrent(request, out, session::View::Analysis).applied);
  return readFile(out);
}

// The number that follows `phrase` in `message` (a time in seconds).
std::string secondsAfter(const std::string& message, const std::string& phrase) {
  auto at = message.find(phrase);
  REQUIRE(at != std::string::npos);
  at += phrase.size();
  return message.substr(at, message.find(' ', at) - at);
}

}  // namespace

TEST_CASE("an edit that turns the analysis view's last plate into a solid, and back, meshes it by the other mesher",
          "[remesh][repl][mixed]") {
  // examples/rib.feat: the rib (6 / 25) is a plate under the ratio 0.3; 10 thick it is a solid.
  test::TempDir dir("featc_remesh_repl_switch");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.vtu");
  writeFile(script, readFile(std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat"));
  session::Session session(std::make_shared<const SourceFile>(SourceFile{script, readFile(script)}));
  std::string plate = meshAnalysisView(session, out, 3000);

  REQUIRE(session.setDesign("rib_t", "10").applied);
  auto solid = session.remeshCurrent();
  REQUIRE(solid.applied);
  CHECK_THAT(said(solid), Catch::StartsWith("meshed from scratch (the analysis view has no plates or beams now)") &&
                                Catch::Contains(" tets, q min "));
  CHECK(readFile(out) != plate);
  // The mesh from scratch is the one later remeshes compare with.
  std::string scratch = secondsAfter(said(solid), "plates or beams now) in ");
  CHECK(secondsAfter(said(solid), "the last full mesh took ") == scratch);

  REQUIRE(session.setDesign("rib_h", "30").applied);  // still a solid: the design's remesh
  auto taller = session.remeshCurrent();
  REQUIRE(taller.applied);
  CHECK_THAT(said(taller), Catch::StartsWith("remeshed: ") && Catch::Contains(" moved, "));
  CHECK(secondsAfter(said(taller), "the last full mesh took ") == scratch);

  REQUIRE(session.setDesign("rib_t", "7").applied);  // a plate again
  auto back = session.remeshCurrent();
  REQUIRE(back.applied);
  CHECK_THAT(said(back), Catch::StartsWith("meshed from scratch (the analysis view has plates or beams now)") &&
                               Catch::Contains(" triangles, "));
  CHECK(secondsAfter(said(back), "the last full mesh took ") == secondsAfter(said(back), "plates or beams now) in "));

  REQUIRE(session.setDesign("rib_h", "28").applied);  // and the mixed mesh remeshes
  auto lower = session.remeshCurrent();
  REQUIRE(lower.applied);
  CHECK_THAT(said(lower), Catch::StartsWith("remeshed: ") && Catch::Contains(" triangles, "));

  for (int i = 0; i < 4; ++i) {
    REQUIRE(session.undo());
    REQUIRE(session.remeshCurrent().applied);
  }
  CHECK(readFile(out) == plate);
}

TEST_CASE("an edit that leaves the analysis view solids with an omitted feature is refused, the last mesh kept",
          "[remesh][repl][mixed]") {
  // The rib's analysis view with a hole omitted: meshed by the mixed mesher
  // while the rib is a plate; a solid rib leaves solids with an omission.
  test::TempDir dir("featc_remesh_repl_omitted");
  std::string text = readFile(std::string(FEATC_SOURCE_DIR) + "/examples/rib.feat");
  text = test::edited(text, "analysis {",
                      "hole bore(radius = 2, height = t);\nattach bore.top to body.top aligned;\n"
                      "position bore.axis to body.left = 20;\nposition bore.axis to body.front = 10;\n\nanalysis {\n  omit bore;");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.vtu");
  writeFile(script, text);
  session::Session session(std::make_shared<const SourceFile>(SourceFile{script, readFile(script)}));
  std::string plate = meshAnalysisView(session, out, 2000);
  REQUIRE(session.setDesign("rib_t", "10").applied);
  auto refused = session.remeshCurrent();
  CHECK_FALSE(refused.applied);
  CHECK_THAT(said(refused), Catch::StartsWith("the remesh failed: ") && Catch::Contains("feature 'bore'"));
  CHECK(readFile(out) == plate);
}

TEST_CASE("the REPL's mesh -o keeps the cache that featc mesh of the same output remeshes from", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_repl_cache");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  session::Session session = meshedRib(script, out);
  REQUIRE(std::filesystem::exists(mesh::meshCachePath(out)));
  REQUIRE(session.setDesign("rib_h", "20").applied);
  REQUIRE(session.remeshCurrent().applied);
  std::string edited = readFile(out);

  SECTION("the cache holds the edited script: saved, it is unchanged") {
    REQUIRE(session.save(std::nullopt).saved());
    json again = meshJson({script, "--nodes", "2000", "-o", out});
    REQUIRE(again.contains("remesh"));
    CHECK(again["remesh"]["from"] == mesh::meshCachePath(out));
    CHECK(again["remesh"]["unchanged"] == true);
    CHECK(readFile(out) == edited);
  }
  SECTION("unsaved, the script on disk is remeshed from the edited one") {
    json back = meshJson({script, "--nodes", "2000", "-o", out});
    REQUIRE(back.contains("remesh"));
    CHECK(back["remesh"]["unchanged"] == false);
    CHECK(back["remesh"]["reused"].get<int>() > back["nodes"].get<int>() / 2);
    CHECK(volumeMatches(back));
  }
  SECTION("a cache that cannot be written is a warning; the mesh is written") {
    std::filesystem::remove(mesh::meshCachePath(out));
    std::filesystem::create_directories(mesh::meshCachePath(out) + "/in_the_way");
    REQUIRE(session.setDesign("rib_h", "25").applied);
    auto remeshed = session.remeshCurrent();
    REQUIRE(remeshed.applied);
    CHECK_THAT(said(remeshed), Catch::Contains("wrote " + out + "\nwarning: ") &&
                                     Catch::Contains("(the next featc mesh of " + out + " meshes from scratch)"));
    CHECK(readFile(out) != edited);
  }
}

TEST_CASE("featc mesh warns when it cannot write the cache, and writes the mesh", "[remesh][cli]") {
  test::TempDir dir("featc_remesh_cache_blocked");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  writeFile(script, ribScript("27"));
  std::filesystem::create_directories(mesh::meshCachePath(out) + "/in_the_way");
  Run r = featcMesh({script, "--nodes", "2000", "-o", out});
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("featc: warning: ") && Catch::Contains("(the next run meshes from scratch)"));
  CHECK(std::filesystem::file_size(out) > 0);
}

TEST_CASE("the REPL meshes the bed's analysis view and remeshes its plates after an edit", "[remesh][repl][mixed]") {
  test::TempDir dir("featc_remesh_repl_mixed");
  std::string script = dir.file("bed.feat"), out = dir.file("bed.vtu");
  writeFile(script, readFile(std::string(FEATC_SOURCE_DIR) + "/examples/bed.feat"));
  session::Session session(std::make_shared<const SourceFile>(SourceFile{script, readFile(script)}));
  REQUIRE(session.loaded());
  auto meshed = session.meshCurrent({}, out, session::View::Analysis);
  REQUIRE(meshed.applied);
  CHECK_THAT(said(meshed), Catch::Contains(" triangles, ") && Catch::Contains("triangle quality min "));
  std::string original = readFile(out);

  REQUIRE(session.setDesign("W", "950").applied);
  auto wider = session.remeshCurrent();
  REQUIRE(wider.applied);
  CHECK_THAT(said(wider), Catch::StartsWith("remeshed: ") && Catch::Contains(" moved, ") &&
                                Catch::Contains(" triangles, ") && Catch::Contains("the last full mesh took "));
  CHECK(readFile(out) != original);

  REQUIRE(session.undo());
  auto undone = session.remeshCurrent();
  REQUIRE(undone.applied);
  CHECK_THAT(said(undone), Catch::StartsWith("remeshed: nothing changed, all "));
  CHECK(readFile(out) == original);
  // The session left the cache of its mixed mesh beside the output.
  json again = meshJson({script, "--view", "analysis", "-o", out});
  CHECK(again["remesh"]["unchanged"] == true);
  CHECK(readFile(out) == original);

  SECTION("an analysis view of solids that omits a feature is refused") {
    std::string solids = dir.file("solids.feat");
    writeFile(solids, "units mm;\nblock a(width = 10, length = 10, height = 10);\n"
                      "block b(width = 2, length = 2, height = 2);\nattach b.bottom to a.top;\n"
                      "analysis { omit b; }\n");
    session::Session other(std::make_shared<const SourceFile>(SourceFile{solids, readFile(solids)}));
    REQUIRE(other.loaded());
    auto refused = other.meshCurrent({}, std::nullopt, session::View::Analysis);
    CHECK_FALSE(refused.applied);
    CHECK_THAT(said(refused), Catch::Contains("omitted feature 'b' and has no plates or beams"));
    CHECK_FALSE(other.hasMesh());
  }
  SECTION("through standard input, and naming a view it does not know") {
    std::istringstream in("mesh --view plates\nexport x.step --view plates\nmesh --view analysis\nset W = 950\n");
    std::ostringstream outText, err;
    REQUIRE(cli::runRepl(script, in, outText, err, /*interactive=*/false) == cli::kExitScriptError);
    CHECK_THAT(err.str(), Catch::Contains("--view takes 'design' or 'analysis', not 'plates'"));
    CHECK(outText.str().find("wrote") == std::string::npos);
    CHECK_THAT(outText.str(), Catch::Contains(" triangles, ") && Catch::Contains("W = 950\nremeshed: ") &&
                                  Catch::Contains("triangle q min "));
  }
}

TEST_CASE("an interruption stops a mesh or a remesh, and the kept mesh is as it was", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_interrupted");
  std::string script = dir.file("rib.feat"), out = dir.file("rib.msh");
  session::Session session = ribSession(script);
  bool interrupt = true;
  session.setInterruption([&interrupt] { return interrupt; });
  session::MeshRequest request;
  request.nodes = 2000;
  auto stopped = session.meshCurrent(request, out);
  CHECK(stopped.cancelled);
  CHECK_FALSE(stopped.applied);
  CHECK_FALSE(session.hasMesh());
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(cli::meshOutcomeText(stopped, script) == "the mesh was cancelled; the kept mesh is as it was");

  interrupt = false;
  REQUIRE(session.meshCurrent(request, out).applied);
  std::string kept = readFile(out);
  REQUIRE(session.setDesign("rib_h", "20").applied);
  interrupt = true;
  auto remesh = session.remeshCurrent();
  CHECK(remesh.cancelled);
  CHECK(cli::meshOutcomeText(remesh, script) ==
        "the remesh was cancelled; the edit stays, and the next remesh starts from the last mesh");
  CHECK(readFile(out) == kept);
  // The next remesh starts from the last mesh and brings it to the edit.
  interrupt = false;
  auto next = session.remeshCurrent();
  REQUIRE(next.applied);
  CHECK_THAT(said(next), Catch::Contains(" moved, "));
  CHECK(readFile(out) != kept);
}

TEST_CASE("the REPL remeshes near the hole after an edit of the parameter its local mesh size uses", "[remesh][repl]") {
  test::TempDir dir("featc_remesh_local_size");
  std::string script = dir.file("hole.feat");
  writeFile(script, "units mm;\nparam s = 2;\nblock base(width = 60, length = 40, height = 10);\n"
                    "hole hole1(radius = 4, height = 10);\nattach hole1.top to base.top aligned;\n"
                    "position hole1.axis to base.left = 30;\nposition hole1.axis to base.front = 20;\n"
                    "analysis { mesh size 4; mesh size s near hole1; }\n");
  session::Session session(std::make_shared<const SourceFile>(SourceFile{script, readFile(script)}));
  REQUIRE(session.loaded());
  REQUIRE(session.meshCurrent({}, std::nullopt, session::View::Design).applied);
  REQUIRE(session.setDesign("s", "1.5").applied);
  auto finer = session.remeshCurrent();
  REQUIRE(finer.applied);
  REQUIRE(finer.tets);
  CHECK_FALSE(finer.tets->remesh.fromScratch);
  CHECK(finer.tets->remesh.resized > 0);
  CHECK(finer.tets->mesh->localSizes.front().size == 1.5);
  CHECK_THAT(said(finer), Catch::Contains(" copies refilled where the local sizes changed the density"));
}
