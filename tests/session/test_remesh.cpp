// Remeshing after an edit (thesis chapter 6, mesh::remeshSolid over the
// domains session/ builds): an unchanged model gives the same mesh,
// a translated feature's nodes are reused in its new place, the remeshed
// mesh passes every check of a full mesh, the free-set expansion rule, and
// the density change and error paths.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "mesh/remesh.hpp"
#include "tests/session/checks.hpp"
#include "tests/session/helpers.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

// simple: a top block at x on a base `baseWidth` long.
std::string simpleAt(double x, double baseWidth = 100) {
  return "units mm;\n"
         "block base(width = " + std::to_string(baseWidth) + ", length = 60, height = 20);\n"
         "block top(width = 30, length = 20, height = 15);\n"
         "attach top.bottom to base.top;\n"
         "position top.left to base.left = " +
         std::to_string(x) +
         ";\n"
         "position top.front to base.front = 15;\n";
}

// Whether p is exactly a node of `mesh`.
bool isNodeOf(const TetMesh& mesh, const Vec3& p) {
  for (const Vec3& q : mesh.points)
    if (distance(p, q) < 1e-9) return true;
  return false;
}

RemeshResult remeshOf(const test::Design& before, const TetMesh& mesh, const test::Design& after,
                      MeshOptions options = {}) {
  return remeshSolid(mesh, after.domain(), test::changeOf(before, after), options);
}

struct Remeshed {
  MeshResult full;  // of the original
  RemeshResult r;   // of the modified model, from it
};

// The original meshed at 4,000 nodes, and the modified model remeshed from it.
Remeshed remeshedAt4000(const test::Design& before, const test::Design& after) {
  Remeshed out{test::meshOf(before, 4000), {}};
  REQUIRE(out.full.mesh);
  MeshOptions options;
  options.vtm.nodes = 4000;
  out.r = remeshOf(before, *out.full.mesh, after, options);
  INFO(test::messageOf(out.r));
  REQUIRE(out.r.mesh);
  return out;
}

}  // namespace

TEST_CASE("remeshing an unchanged model reuses every node and gives the same mesh", "[mesh][remesh]") {
  auto d = test::designOf(test::simpleScript());
  auto full = test::meshOf(d, 2000);
  REQUIRE(full.mesh);
  auto again = test::designOf(test::simpleScript());
  auto r = remeshOf(d, *full.mesh, again, [] {
    MeshOptions o;
    o.vtm.nodes = 2000;
    return o;
  }());
  REQUIRE(r.mesh);
  CHECK(r.remesh.unchanged);
  CHECK(r.remesh.reused == full.mesh->points.size());
  CHECK(r.remesh.moved == 0);
  CHECK(r.remesh.created == 0);
  CHECK(r.mesh->fingerprint() == full.mesh->fingerprint());
}

TEST_CASE("a translated feature's nodes are reused in its new place, and the mesh passes every check",
          "[mesh][remesh]") {
  auto a = test::designOf(simpleAt(20));
  auto b = test::designOf(simpleAt(50));
  auto [full, r] = remeshedAt4000(a, b);
  CHECK_FALSE(r.remesh.fromScratch);
  CHECK_FALSE(r.remesh.unchanged);
  test::checkMesh(b, r);

  // The reused nodes are original nodes, either where they were (the base)
  // or moved with the top block by (30, 0, 0), up to the rounding of the
  // map; the improvement stage may then have moved some of them.
  std::size_t inPlace = 0, translated = 0;
  for (const Vec3& p : r.mesh->points) {
    if (isNodeOf(*full.mesh, p)) ++inPlace;
    else if (isNodeOf(*full.mesh, Vec3{p[0] - 30, p[1], p[2]})) ++translated;
  }
  CHECK(inPlace + translated + r.stats.moves.moved >= r.remesh.reused);
  CHECK(inPlace + translated <= r.remesh.reused + 16);  // and the corners
  CHECK(translated > 20);   // the top block's inner nodes
  CHECK(inPlace > 2000);    // the base away from both footprints
  CHECK(r.remesh.moved > 0);
  CHECK(r.remesh.reused + r.remesh.moved + r.remesh.created == r.mesh->points.size());
  CHECK(r.remesh.activeSamples > 0);
  CHECK(r.remesh.activeSamples + r.remesh.borderSamples < r.stats.faceSamples + r.stats.edgeSamples);
  // Thesis 6.8: the previous mesh's elements stay where their nodes did.
  CHECK(r.remesh.spliced);
  CHECK(r.remesh.keptTets > r.mesh->tets.size() / 2);
}

TEST_CASE("the nodes far from a translated feature stay where they were", "[mesh][remesh]") {
  // A long base, so that most of its top face lies far from both of the
  // block's footprints (x in 40-70 before, 70-100 after).
  auto [full, r] = remeshedAt4000(test::designOf(simpleAt(40, 200)), test::designOf(simpleAt(70, 200)));
  // The free set is the nodes near the change and two layers more; the
  // improvement moves only nodes of new elements. Beyond that every node is
  // a copy in place, however the previous mesh placed its nodes near the
  // base's top face (which changed, but not there).
  double far = 6 * r.stats.spacing;
  std::size_t away = 0, inPlace = 0;
  for (const Vec3& p : r.mesh->points) {
    if (p[0] > 40 - far && p[0] < 100 + far) continue;
    ++away;
    if (isNodeOf(*full.mesh, p)) ++inPlace;
  }
  CHECK(away > 1000);
  CHECK(inPlace == away);
}

TEST_CASE("an enlarged pin (tool1-ab) remeshes and passes every check", "[mesh][remesh][slow]") {
  auto a = test::designOf(test::example("remesh/tool1_a"));
  auto b = test::designOf(test::example("remesh/tool1_b"));
  auto full = test::meshOf(a, 10000);
  REQUIRE(full.mesh);
  MeshOptions options;
  options.vtm.nodes = 10000;
  auto r = remeshOf(a, *full.mesh, b, options);
  test::checkMesh(b, r);
  CHECK(r.remesh.reused > r.remesh.moved);
  CHECK(r.remesh.spliced);
}

// A script with `from` in its text replaced by `to`, remeshed from the
// original's full mesh of `nodes` nodes (checked as a full mesh is), and
// meshed from scratch at the same spacing; `graded` or at a uniform one.
struct EditAtSpacing {
  RemeshResult remesh;
  MeshResult fresh;
  std::size_t previousNodes = 0;  // the original's full mesh's
};
EditAtSpacing editAtSpacing(const std::string& text, const std::string& from, const std::string& to,
                            std::size_t nodes, bool graded = true) {
  auto a = test::designOf(text);
  auto b = test::designOf(test::edited(text, from, to));
  auto full = test::meshOf(a, nodes, 1, graded);
  REQUIRE(full.mesh);
  MeshOptions options;
  options.size = full.stats.spacing;
  options.vtm.graded = graded;
  EditAtSpacing edit{remeshOf(a, *full.mesh, b, options), meshSolid(b.domain(), options), full.mesh->points.size()};
  test::checkMesh(b, edit.remesh);
  INFO(edit.remesh.remesh.whyFromScratch);
  REQUIRE_FALSE(edit.remesh.remesh.fromScratch);
  REQUIRE(edit.fresh.mesh);
  return edit;
}

// The remesh's node count within 1 % of the mesh from scratch's, and its q
// mean within 0.01 of its.
void checkCountAndMean(const RemeshResult& r, const MeshResult& fresh) {
  double nodes = static_cast<double>(r.mesh->points.size());
  CHECK(std::abs(nodes / static_cast<double>(fresh.mesh->points.size()) - 1) < 0.01);
  CHECK(r.quality.qMean > fresh.quality.qMean - 0.01);
}

TEST_CASE("a face moved out by half a spacing keeps the full mesh's boundary density and quality",
          "[mesh][remesh]") {
  // The bracket's walls 10 -> 11.5 thick: the foot's top and the leg's back
  // move out by 0.51 h. Their copied boundary nodes lie just inside, and the
  // thin newcells beside them are filled only away from them, so the new
  // faces do not crowd (docs/decisions/0013).
  auto [r, fresh, previousNodes] = editAtSpacing(test::example("bracket"), "param t = 10;", "param t = 11.5;", 6000);
  CHECK(r.mesh->boundaryTriangles.size() < 1.1 * fresh.mesh->boundaryTriangles.size());
  CHECK(r.quality.qMean > fresh.quality.qMean - 0.01);
  CHECK(r.mesh->points.size() > 0.85 * fresh.mesh->points.size());
}

TEST_CASE("a hole enlarged by a tenth of a spacing keeps the full mesh's node count and quality",
          "[mesh][remesh]") {
  // The pins' holes 3 -> 3.3 in radius: their walls move into the material
  // by 0.11 h, which cuts away the copied boundary nodes they had. The bare
  // walls are seeded, and the interior copies beside the seeds dropped to a
  // mesh from scratch's count (docs/decisions/0015).
  auto [r, fresh, previousNodes] = editAtSpacing(test::example("pins"), "param rh = 3;", "param rh = 3.3;", 12000);
  checkCountAndMean(r, fresh);
}

TEST_CASE("a block grown by three spacings gets its new top at the full mesh's density", "[mesh][remesh]") {
  // 20 -> 30 high at 4,000 nodes (h = 3.59): the top 10 is a newcell. Its
  // faces are seeded as a mesh from scratch seeds its boundary, not left to
  // the fill nodes the samples would pull onto them (docs/decisions/0018).
  auto [r, fresh, previousNodes] = editAtSpacing("units mm;\nparam t = 20;\nblock body(width = 100, length = 60, height = t);\n",
                                  "param t = 20;", "param t = 30;", 4000);
  auto onTop = [](const TetMesh& m) {
    return std::count_if(m.points.begin(), m.points.end(), [](const Vec3& p) { return std::abs(p[2] - 30) < 1e-9; });
  };
  CHECK(static_cast<double>(onTop(*r.mesh)) < 1.08 * static_cast<double>(onTop(*fresh.mesh)));
  CHECK(r.quality.qMean > fresh.quality.qMean - 0.005);
}

TEST_CASE("the bed's rails and base, moved, keep the previous mesh's node count where its boards are thinner "
          "than a spacing",
          "[mesh][remesh]") {
  // At 12,000 nodes (h = 20.35) the boards are 0.98 h thick, and a mesh from
  // scratch fills them with their boundary seeds, short of the volume's
  // count. The rails and base 15 lower leave the volume as it was; the
  // remesh aims at the previous mesh's density, not the volume's count,
  // which would squeeze nodes between the seeds (docs/decisions/0020). At a
  // uniform spacing; the sizing field's count is the next test's.
  auto [r, fresh, previousNodes] = editAtSpacing(test::example("bed"), "param z0 = 150;", "param z0 = 135;", 12000, false);
  checkCountAndMean(r, fresh);
}

TEST_CASE("the bed's rails and base, moved, remesh along the sizing field of its boards", "[mesh][remesh]") {
  // At the bed's own size (h = 25) the field refines its 20-thick boards to
  // a spacing of 20: the copies keep it, the fill and the count follow it.
  auto [r, fresh, previousNodes] = editAtSpacing(test::example("bed"), "param z0 = 150;", "param z0 = 135;", 6476);
  CHECK_FALSE(r.stats.refinements.empty());
  // The previous mesh's density (a mesh from scratch misses the field's
  // count by a few per cent either way).
  double nodes = static_cast<double>(r.mesh->points.size());
  CHECK(r.remesh.reused > 0.9 * nodes);
  CHECK(std::abs(nodes / static_cast<double>(previousNodes) - 1) < 0.02);
  CHECK(r.quality.qMean > fresh.quality.qMean - 0.01);
  CHECK(r.quality.qMin > 0.3);
}

// A plate 100 x 100 of this thickness.
test::Design plate(const std::string& thickness) {
  return test::designOf("units mm;\nblock plate(width = 100, length = 100, height = " + thickness + ");\n");
}

TEST_CASE("a plate thickened by a twentieth of a spacing remeshes without slivers", "[mesh][remesh]") {
  // A plate 30 -> 30.25 at 3,000 nodes (h = 5.0): the top's nodes, moved by
  // 0.05 h, keep their copies, within kTolerance of the new face, 0.25
  // inside it. Those copies go onto the boundary; left inside, beside seeds
  // and free nodes projected onto the face, they would make slivers
  // (docs/decisions/0019).
  std::string text = "units mm;\nblock plate(width = 100, length = 100, height = 30);\n";
  auto [r, fresh, previousNodes] = editAtSpacing(text, "height = 30", "height = 30.25", 3000);
  CHECK(0.25 / r.stats.spacing == Approx(0.05).epsilon(0.1));
  CHECK(r.remesh.reused > 0.8 * static_cast<double>(previousNodes));
  CHECK(r.quality.qMin > 0.25);
  CHECK(r.quality.qMean > fresh.quality.qMean - 0.01);
}

TEST_CASE("a wall thinned by a large share is meshed from scratch: its boundary spacing changed",
          "[mesh][remesh]") {
  // A plate 5.6 spacings thick thinned by 60 %: at the same spacing its
  // faces hold a larger share of its nodes, 6 % farther apart, while the
  // copies keep the previous spacing. Thinned by 10 % it is remeshed.
  auto a = plate("30");
  auto full = test::meshOf(a, 3000);
  REQUIRE(full.mesh);
  MeshOptions options;
  options.size = full.stats.spacing;
  auto b = plate("12");
  auto thinner = remeshOf(a, *full.mesh, b, options);
  REQUIRE(thinner.mesh);
  CHECK(thinner.remesh.fromScratch);
  CHECK(thinner.remesh.whyFromScratch == "the boundary's node spacing changed (walls changed thickness)");
  CHECK(thinner.mesh->fingerprint() ==
        meshSolid(b.domain(), options).mesh->fingerprint());
  auto slightly = remeshOf(a, *full.mesh, plate("27"), options);
  REQUIRE(slightly.mesh);
  CHECK_FALSE(slightly.remesh.fromScratch);
  CHECK(slightly.remesh.reused > 0);
}

TEST_CASE("a change that reaches nearly every node is meshed from scratch", "[mesh][remesh]") {
  // A plate 2.7 spacings thick thinned by 10 %: its top face moves, and the
  // free set's two expansions cover the whole plate.
  auto a = plate("10");
  auto full = test::meshOf(a, 3000);
  REQUIRE(full.mesh);
  MeshOptions options;
  options.size = full.stats.spacing;
  auto b = plate("9");
  auto r = remeshOf(a, *full.mesh, b, options);
  REQUIRE(r.mesh);
  CHECK(r.remesh.fromScratch);
  CHECK(r.remesh.whyFromScratch == "the change reaches nearly every node");
  CHECK(r.mesh->fingerprint() == meshSolid(b.domain(), options).mesh->fingerprint());
}

TEST_CASE("a chain of edits, each remeshed from the last, keeps the density asked for at first",
          "[mesh][remesh]") {
  // The bracket's leg shortened from 70 to 50 and grown back, 4 at a time,
  // at 6,000 nodes: each growth fills a newcell only 0.6h away from the
  // copies. Every remesh keeps the spacing the first mesh was made at, so
  // the misses of each remesh's count do not add up (docs/decisions/0017).
  std::string text = test::example("bracket");
  auto legOf = [&text](int b) {
    return test::designOf(test::edited(text, "param b = 70;", "param b = " + std::to_string(b) + ";"));
  };
  auto before = legOf(70);
  auto first = test::meshOf(before, 6000);
  REQUIRE(first.mesh);
  MeshOptions options;
  options.size = first.stats.spacing;
  MeshResult last = first;
  for (int b : {66, 62, 58, 54, 50, 54, 58, 62, 66, 70}) {
    auto after = legOf(b);
    auto r = remeshOf(before, *last.mesh, after, options);
    INFO("b = " << b << ": " << test::messageOf(r));
    REQUIRE(r.mesh);
    REQUIRE_FALSE(r.remesh.fromScratch);
    CHECK(r.stats.spacing == first.stats.spacing);
    last = r;
    before = std::move(after);
  }
  test::checkMesh(before, last);
  auto fresh = meshSolid(before.domain(), options);
  REQUIRE(fresh.mesh);
  double nodes = static_cast<double>(last.mesh->points.size());
  CHECK(std::abs(nodes / static_cast<double>(fresh.mesh->points.size()) - 1) < 0.015);
  CHECK(last.quality.qMean > fresh.quality.qMean - 0.01);
}

TEST_CASE("another node density meshes from scratch", "[mesh][remesh]") {
  auto a = test::designOf(simpleAt(20));
  auto b = test::designOf(simpleAt(50));
  auto full = test::meshOf(a, 1500);
  REQUIRE(full.mesh);
  MeshOptions options;
  options.vtm.nodes = 3000;  // spacing 0.79 of the previous one
  auto r = remeshOf(a, *full.mesh, b, options);
  REQUIRE(r.mesh);
  CHECK(r.remesh.fromScratch);
  CHECK(r.remesh.reused == 0);
  CHECK(r.remesh.created == r.mesh->points.size());
  CHECK(r.mesh->fingerprint() == test::meshOf(b, 3000).mesh->fingerprint());
}

TEST_CASE("remeshing fails clearly without a previous mesh, its spacing or material", "[mesh][remesh]") {
  auto a = test::designOf(simpleAt(20));
  auto b = test::designOf(simpleAt(50));
  TetMesh empty;
  auto r = remeshOf(a, empty, b);
  CHECK_FALSE(r.mesh);
  CHECK(test::messageOf(r) == "the previous mesh has no elements");

  auto full = test::meshOf(a, 1500);
  REQUIRE(full.mesh);
  auto cut = test::designOf("units mm;\nblock b(width = 10, length = 10, height = 10);\n"
                            "slot s(width = 12, length = 12, height = 12);\n"
                            "position s.left to b.left = -1;\nposition s.front to b.front = -1;\n"
                            "position s.bottom to b.bottom = -1;\n");
  REQUIRE(cut.solid.isEmpty());
  auto none = remeshOf(a, *full.mesh, cut);
  CHECK_FALSE(none.mesh);
  CHECK(test::messageOf(none) == "the design has no material to mesh");

  TetMesh unsized = *full.mesh;
  unsized.spacing = 0;
  auto noSpacing = remeshOf(a, unsized, b);
  CHECK_FALSE(noSpacing.mesh);
  CHECK(test::messageOf(noSpacing) == "the previous mesh has no node spacing");

  MeshOptions bad;
  bad.size = -1;
  auto negative = remeshOf(a, *full.mesh, b, bad);
  CHECK_FALSE(negative.mesh);
  CHECK(test::messageOf(negative) == "the mesh size must be positive");
}

