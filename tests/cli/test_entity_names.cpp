// No numbered entity reaches a user: every example through every command and
// every mesh format, and the remesh and difference of the edited examples,
// name faces as the script does (`rail_r.right`), in their messages and in
// every file they write.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/names.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kExamples = std::string(FEATC_SOURCE_DIR) + "/examples/";

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `featc ARGS` in `dir` and checks its messages.
void runAndCheck(const featc::test::TempDir& dir, const std::string& args) {
  auto run = featc::test::runFeatcProcess(dir.path, args);
  INFO("featc " << args << "\n" << run.text);
  CHECK(run.code != -1);
  CHECK(featc::test::numberedEntity(run.text) == std::nullopt);
}

}  // namespace

TEST_CASE("no message or file of any command names a face or edge by its number", "[cli][names][slow]") {
  const featc::test::TempDir dir("featc_entity_names");
  for (const std::string name : {"bed", "bracket", "pins", "rib", "table"}) {
    std::string script = kExamples + name + ".feat";
    runAndCheck(dir, "check " + script);
    runAndCheck(dir, "run " + script + " --faces");
    for (const std::string view : {"design", "analysis"}) {
      runAndCheck(dir, "run " + script + " --view " + view + " --json");
      // A small mesh, so that some fail and their failures are read too.
      for (const std::string format : {"msh", "vtu", "mesh"})
        runAndCheck(dir, "mesh " + script + " --view " + view + " --nodes 4000 -o " + name + "." + view + "." + format);
    }
    runAndCheck(dir, "run " + script + " --view analysis --mesh -o " + name + ".inp");
  }
  std::string remesh = kExamples + "remesh/";
  runAndCheck(dir, "mesh " + remesh + "tool1_a.feat --nodes 4000 -o tool1.msh");
  runAndCheck(dir, "mesh " + remesh + "tool1_b.feat --from " + remesh + "tool1_a.feat --nodes 4000 -o tool1.msh");
  runAndCheck(dir, "diff " + remesh + "tool1_a.feat " + remesh + "tool1_b.feat -o tool1_diff.vtu");
  runAndCheck(dir, "diff " + remesh + "tool2_a.feat " + remesh + "tool2_b.feat --json");
  // The error cases' golden diagnostics (tests/golden/errors), as `check` prints them.
  for (const auto& entry : fs::directory_iterator(std::string(FEATC_SOURCE_DIR) + "/tests/golden/errors"))
    if (entry.path().extension() == ".feat") runAndCheck(dir, "check " + entry.path().string());
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path)) {
    if (entry.path().extension() == ".featc-cache") continue;
    INFO(entry.path().filename().string());
    CHECK(featc::test::numberedEntity(contents(entry.path())) == std::nullopt);
    ++files;
  }
  CHECK(files >= 29);  // the meshes that did not fail (with .names), the decks, the difference
}
