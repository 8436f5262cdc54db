// The REPL driven through its input stream, as a script or a test drives
// `featc repl FILE < commands`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/repl.hpp"
#include "session/session.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/text.hpp"

using namespace featc;
namespace fs = std::filesystem;

namespace {

struct Transcript {
  int code;
  std::string out, err;
};

Transcript repl(const std::string& path, const std::string& commands) {
  std::istringstream in(commands);
  std::ostringstream out, err;
  int code = cli::runRepl(path, in, out, err, /*interactive=*/false);
  return {code, out.str(), err.str()};
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scratch copy of an example, so that `save` can write over it.
std::string copyOfExample(const std::string& name) {
  fs::path path = test::processScratch().file(name);
  fs::copy_file(fs::path(FEATC_SOURCE_DIR) / "examples" / name, path,
                fs::copy_options::overwrite_existing);
  return path.string();
}

double designValue(const session::Session& s, const std::string& feature, const std::string& arg) {
  return s.current().model.feature(*s.current().model.findFeature(feature)).arg(arg);
}

std::shared_ptr<const SourceFile> sourceOf(const std::string& path) {
  return std::make_shared<const SourceFile>(SourceFile{path, readFile(path)});
}

std::shared_ptr<const SourceFile> exampleSource(const std::string& name) {
  return sourceOf(std::string(FEATC_SOURCE_DIR) + "/examples/" + name);
}

}  // namespace

TEST_CASE("a design edit re-derives both views", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"), "set t = 30\nshow analysis --json\nquit!\n");
  INFO(t.err);
  CHECK(t.err.empty());
  // The base plate's mid-surface moves up with half the new thickness.
  CHECK(t.out.find("\"t\": 30") != std::string::npos);
  CHECK(t.out.find("[\n          15,\n          15,\n          165\n        ]") != std::string::npos);
}

TEST_CASE("an analysis edit solves for the parameter the value depends on", "[cli][repl]") {
  session::Session s(exampleSource("bed.feat"));
  REQUIRE(s.loaded());
  auto edit = s.setAnalysis("head.width", 900, std::nullopt);
  INFO(cli::rejectionText(edit));
  REQUIRE(edit.applied);
  CHECK(cli::analysisEditText("head.width", 900, *edit.solution).find("by W = 920 (exact") != std::string::npos);
  CHECK(designValue(s, "head", "width") == 920);
  CHECK(designValue(s, "foot", "width") == 920);  // W drives both
}

TEST_CASE("a dropped dimension is edited in the analysis view", "[cli][repl]") {
  session::Session s(exampleSource("bed.feat"));
  auto edit = s.setAnalysis("base.height", 25, std::nullopt);
  REQUIRE(edit.applied);
  CHECK(s.current().model.params[0].value == 25);  // t
}

TEST_CASE("an ambiguous or impossible analysis edit changes nothing and says why",
          "[cli][repl]") {
  session::Session s(exampleSource("bed.feat"));
  auto ambiguous = s.setAnalysis("rail_l.length", 2000, std::nullopt);
  CHECK_FALSE(ambiguous.applied);
  CHECK(cli::rejectionText(ambiguous).find("depends on L, t: say which with 'via NAME'") !=
        std::string::npos);
  auto negative = s.setAnalysis("head.width", -100, std::nullopt);
  CHECK_FALSE(negative.applied);
  auto unknown = s.setAnalysis("head.depth", 3, std::nullopt);
  CHECK_FALSE(unknown.applied);
  auto badVia = s.setAnalysis("head.width", 900, std::string("nope"));
  CHECK_FALSE(badVia.applied);
  CHECK(cli::rejectionText(badVia).find("'nope' is not a model parameter") != std::string::npos);
  CHECK_FALSE(s.hasUnsavedEdits());
  CHECK(cli::changesText(s.changes()) == "no changes\n");
}

TEST_CASE("via names the parameter to solve for", "[cli][repl]") {
  session::Session s(exampleSource("bed.feat"));
  auto edit = s.setAnalysis("rail_l.length", 2000, std::string("L"));
  INFO(cli::rejectionText(edit));
  REQUIRE(edit.applied);
  // The rail runs between the head's and foot's mid-surfaces: L - 2t + t.
  CHECK(s.current().model.params[3].value == Approx(2020).epsilon(1e-12));
}

TEST_CASE("an analysis edit and its inverse restore every design value", "[cli][repl]") {
  session::Session s(exampleSource("bed.feat"));
  auto before = s.current().model;
  REQUIRE(s.setAnalysis("rail_l.height", 250, std::nullopt).applied);  // via h
  CHECK(s.current().model.params[1].value == 260);
  REQUIRE(s.setAnalysis("rail_l.height", 190, std::nullopt).applied);
  for (std::size_t p = 0; p < before.params.size(); ++p)
    CHECK(s.current().model.params[p].value == before.params[p].value);
  for (std::size_t f = 0; f < before.features.size(); ++f)
    for (std::size_t a = 0; a < before.features[f].args.size(); ++a)
      CHECK(s.current().model.features[f].args[a].value == before.features[f].args[a].value);
}

TEST_CASE("undo and redo step through the edits", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"),
                "set W = 1000\nset t = 25\nundo\nparams\nundo\nundo\nredo\nredo\nredo\nparams\nquit!\n");
  CHECK(t.out.find("t = 20\nh = 200\nH = 450\nL = 2000\nW = 1000\n") != std::string::npos);
  CHECK(t.out.find("t = 25\nh = 200\nH = 450\nL = 2000\nW = 1000\n") != std::string::npos);
  CHECK(t.err == "error: nothing to undo\nerror: nothing to redo\n");
}

TEST_CASE("an error in one command never ends the session", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"),
                "bogus\nset\nset nope = 1\nset t = 1 +\nset t = -1\nshow sideways\n"
                "show analysis --values odd\nexport /nonexistent/dir/x.step\nset t = 22\nparams\n");
  // Read from a stream, the session runs to the end and then fails.
  CHECK(t.code == cli::kExitScriptError);
  CHECK(t.err.find("error: unknown command 'bogus' (try 'help')") != std::string::npos);
  CHECK(t.err.find("no parameter or feature argument 'nope'") != std::string::npos);
  CHECK(t.err.find("'head.length' must be positive, got -1") != std::string::npos);
  CHECK(t.err.find("--values takes adjusted, annotated or design") != std::string::npos);
  CHECK(t.err.find("cannot write '/nonexistent/dir/x.step'") != std::string::npos);
  CHECK(t.out.find("t = 22") != std::string::npos);
}

TEST_CASE("save writes the edits into the script, keeping comments and layout",
          "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  std::string before = readFile(path);
  auto t = repl(path,
                "set t = 25\nset head.height = H + 50\nset analysis foot.width = 1000\nsave\n");
  INFO(t.err);
  REQUIRE(t.err.empty());
  std::string after = readFile(path);
  std::string expected = before;
  expected = test::edited(expected, "param t  = 20;     # board thickness", "param t  = 25;     # board thickness");
  expected = test::edited(expected, "param W  = 900;    # outer width", "param W  = 1025;    # outer width");
  expected = test::edited(expected, "block head(width = W, length = t, height = H);",
                          "block head(width = W, length = t, height = H + 50);");
  CHECK(after == expected);
  for (const auto& name : test::processScratch().entries())
    CHECK(name.find(".tmp") == std::string::npos);
  // The saved script is the new start: nothing left unsaved.
  auto again = repl(path, "changes\n");
  CHECK(again.out == "no changes\n");
}

TEST_CASE("save FILE writes elsewhere and leaves the script alone", "[cli][repl]") {
  std::string path = copyOfExample("rib.feat");
  std::string before = readFile(path);
  std::string other = test::processScratch().file("rib_copy.feat");
  auto t = repl(path, "set w = 120\nsave " + other + "\nquit!\n");
  REQUIRE(t.err.empty());
  CHECK(readFile(path) == before);
  CHECK(readFile(other).find("param w = 120;      # block width (x)") != std::string::npos);
}

TEST_CASE("show prints the three presentations of the analysis values", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"),
                "show analysis\nshow analysis --values annotated\nshow analysis --values design\n");
  CHECK(t.out.find("width=880 length=0 (20 dropped) height=450") != std::string::npos);
  CHECK(t.out.find("width=900-10-10 length=20 height=450") != std::string::npos);
  CHECK(t.out.find("width=900 length=20 height=450") != std::string::npos);
}

TEST_CASE("show --json prints the featc run --json document", "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  auto t = repl(path, "show analysis --json\n");
  std::ostringstream out, err;
  cli::runFeatc({"run", path, "--view", "analysis", "--json"}, out, err);
  CHECK(t.out == out.str());
}

TEST_CASE("a script with syntax errors does not start a session", "[cli][repl]") {
  auto path = test::processScratch().file("unparsed.feat");
  std::ofstream(path) << "block a(width = 1 length = 1, height = 1);\n";
  auto t = repl(path, "params\n");
  CHECK(t.code == cli::kExitScriptError);
  CHECK(t.out.empty());
  CHECK_THAT(t.err, Catch::Contains("unparsed.feat:1:19: error: ") &&
                        Catch::Contains("has syntax errors; the REPL edits a script that parses: fix them in an "
                                        "editor"));
  CHECK(repl("/nonexistent.feat", "").code == cli::kExitUsage);
}

TEST_CASE("a script with a bad dimension opens, shows it, and set repairs it", "[cli][repl]") {
  auto path = test::processScratch().file("bad_dimension.feat");
  std::ofstream(path) << "block a(width = -1, length = 0, height = 1);\n";
  auto t = repl(path, "set a.width = 2\nset a.length = 3\nshow design\nsave\n");
  INFO(t.err);
  CHECK(t.code == 0);
  // The errors at opening, each edit's errors left, then none.
  CHECK_THAT(t.err, Catch::Contains("bad_dimension.feat:1:9: error: 'a.width' must be positive, got -1"));
  CHECK_THAT(t.err, Catch::Contains("note: 'set' can repair the errors above"));
  CHECK_THAT(t.err, Catch::Contains("the script still has errors:\n") &&
                        Catch::Contains("'a.length' must be positive, got 0"));
  CHECK_THAT(t.out, Catch::Contains("a.length = 3\nthe script has no errors now\n") &&
                        Catch::Contains("volume 6"));
  CHECK(readFile(path) == "block a(width = 2, length = 3, height = 1);\n");
}

TEST_CASE("a script with a cycle of parameters opens and set breaks the cycle", "[cli][repl]") {
  auto path = test::processScratch().file("cycle.feat");
  std::ofstream(path) << "param a = b;\nparam b = a;\nblock x(width = a, length = 1, height = 1);\n";
  auto t = repl(path, "params\nset b = 3\nparams\nquit!\n");
  CHECK(t.code == cli::kExitScriptError);  // the first params is refused
  CHECK_THAT(t.err, Catch::Contains("cycle") && Catch::Contains("error: the design view cannot be derived; the "
                                                                 "script's errors:\n"));
  CHECK_THAT(t.out, Catch::EndsWith("b = 3\nthe script has no errors now\na = 3\nb = 3\n"));
}

TEST_CASE("a script with an unknown face opens; what needs a view says why it cannot", "[cli][repl]") {
  auto path = test::processScratch().file("unknown_face.feat");
  std::ofstream(path) << "block a(width = 10, length = 10, height = 10);\n"
                         "block b(width = 5, length = 5, height = 5);\nattach b.bottom to a.roof;\n";
  auto t = repl(path, "show design\nexport x.step\nmesh\nset analysis a.width = 3\nchanges\nset a.width = 12\n"
                      "changes\nquit!\n");
  CHECK(t.code == cli::kExitScriptError);
  CHECK_THAT(t.err, Catch::Contains("unknown_face.feat:3:22: error: ") && Catch::Contains("roof"));
  CHECK_THAT(t.err, Catch::Contains("error: the design view cannot be derived; the script's errors:\n"));
  CHECK_THAT(t.err,
             Catch::Contains("error: the design view of '" + path + "' cannot be derived: the script has errors"));
  CHECK_THAT(t.err, Catch::Contains("error: the edit was not made: the analysis view cannot be derived"));
  CHECK_THAT(t.out, Catch::StartsWith("no changes\na.width = 12\n") &&
                        Catch::EndsWith("  a.width: design 10 -> 12\n"));
  // `set` cannot rename a face: the script fixed in an editor is read again, with the edit.
  session::Session s(sourceOf(path));
  REQUIRE(s.setDesign("a.width", "12").applied);
  CHECK_FALSE(s.loaded());
  std::ofstream(path) << "block a(width = 10, length = 10, height = 10);\n"
                         "block b(width = 5, length = 5, height = 5);\nattach b.bottom to a.top;\n";
  auto reloaded = s.reload();
  REQUIRE(reloaded.reloaded);
  CHECK(s.loaded());
  CHECK(reloaded.reapplied == std::vector<std::string>{"a.width"});
  CHECK(designValue(s, "a", "width") == 12);
}

TEST_CASE("an edit that creates conflicting adjustments changes nothing", "[cli][repl]") {
  // Two plates of one thickness stand on a block: both move its top by the
  // same half thickness. Different thicknesses would pull it two ways.
  auto source = std::make_shared<const SourceFile>(SourceFile{
      "plates.feat",
      "param tb = 10;\nparam tc = 10;\n"
      "block a(width = 100, length = 40, height = 20);\n"
      "block b(width = 30, length = 40, height = tb);\n"
      "attach b.bottom to a.top; position b.left to a.left = 0; position b.front to a.front = 0;\n"
      "block c(width = 30, length = 40, height = tc);\n"
      "attach c.bottom to a.top; position c.right to a.right = 0; position c.front to a.front = 0;\n"
      "analysis { plate b; plate c; }\n"});
  session::Session s(source);
  REQUIRE(s.loaded());
  auto edit = s.setDesign("tc", "20");
  CHECK_FALSE(edit.applied);
  CHECK(cli::rejectionText(edit).find("conflicting adjustments of 'a.top'") != std::string::npos);
  CHECK(s.current().model.params[1].value == 10);
  CHECK_FALSE(s.hasUnsavedEdits());
  CHECK(s.setDesign("tb", "20").applied == false);
  REQUIRE(s.setAnalysis("b.height", 12, std::nullopt).applied == false);  // tb alone: conflict too
}

TEST_CASE("set analysis ... via NAME takes a parameter whose name holds 'via'", "[cli][repl]") {
  std::string script = test::processScratch().file("via.feat");
  std::ofstream(script) << "param via_h = 10;\nparam w = 20;\nblock b(width = w, length = 10, height = via_h * 2);\n";
  auto t = repl(script, "set analysis b.height = 30 via via_h\nparams\nquit!\n");
  INFO(t.err);
  CHECK(t.code == 0);
  CHECK(t.out.find("by via_h = 15 (exact") != std::string::npos);
  CHECK(t.out.find("via_h = 15\n") != std::string::npos);
}

TEST_CASE("a remesh without a kept mesh says so and changes nothing", "[cli][repl]") {
  session::Session s(exampleSource("rib.feat"));
  REQUIRE(s.loaded());
  auto outcome = s.remeshCurrent();
  CHECK_FALSE(outcome.applied);
  CHECK(cli::meshOutcomeText(outcome, "rib.feat") == "there is no mesh to remesh: mesh the view first");
}

TEST_CASE("from standard input, the end of the input with unsaved edits fails and leaves the script",
          "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  std::string before = readFile(path);
  auto t = repl(path, "set t = 25\n");
  CHECK(t.code == cli::kExitScriptError);
  CHECK(t.err == "error: the edits are not saved: 'save' writes them into " + path + ", 'quit!' discards them\n");
  CHECK(readFile(path) == before);
}

TEST_CASE("from standard input, quit with unsaved edits fails and runs nothing after it", "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  std::string before = readFile(path);
  auto t = repl(path, "set t = 25\nquit\nparams\n");
  CHECK(t.code == cli::kExitScriptError);
  CHECK(t.out == "t = 25\n");
  CHECK_THAT(t.err, Catch::Contains("the edits are not saved"));
  CHECK(readFile(path) == before);
  // Saved, or with nothing edited, quit exits 0.
  CHECK(repl(path, "set t = 25\nsave\nquit\nparams\n").code == 0);
  CHECK(repl(path, "params\nquit\n").code == 0);
}

TEST_CASE("quit! discards unsaved edits and exits 0", "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  std::string before = readFile(path);
  auto t = repl(path, "set t = 25\nquit!\nparams\n");
  CHECK(t.code == 0);
  CHECK(t.err.empty());
  CHECK(t.out == "t = 25\n");
  CHECK(readFile(path) == before);
}

TEST_CASE("undo and redo say which edit they undid or redid", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"),
                "set t = 25\nset head.height = H + 50\nset analysis head.width = 900\nundo\nundo\nundo\nredo\n"
                "quit!\n");
  INFO(t.err);
  CHECK_THAT(t.out, Catch::EndsWith("undone: W = 925 (now 900)\n"
                                    "undone: head.height = H + 50 (now H)\n"
                                    "undone: t = 25 (now 20)\n"
                                    "redone: t = 25 (was 20)\n"));
}

TEST_CASE("an exactly solved value is saved as params and changes show it", "[cli][repl]") {
  // The linear solve lands a hair off 100010; the value kept is the one a
  // person would type, which gives the analysis height exactly.
  std::string path = copyOfExample("bed.feat");
  auto t = repl(path, "set analysis rail_l.height = 100000\nparams\nchanges\nsave\n");
  INFO(t.err);
  REQUIRE(t.code == 0);
  CHECK_THAT(t.out, Catch::StartsWith("analysis rail_l.height = 100000 by h = 100010 (exact, ") &&
                        Catch::Contains("\nh = 100010\n") && Catch::Contains("  param h: 200 -> 100010\n") &&
                        Catch::Contains("  rail_l.height: design 200 -> 100010, analysis 190 -> 100000\n"));
  CHECK(readFile(path).find("param h  = 100010;    # side rail height") != std::string::npos);
}

TEST_CASE("a solved value reads the same in params, changes and the saved script", "[cli][repl]") {
  // The analysis value w^2/10 is not linear in w: the optimiser solves it,
  // and w is saved as the shortest decimal that still gives 30.
  std::string path = test::processScratch().file("square.feat");
  std::ofstream(path) << "param w = 20;\nblock b(width = w, length = 10, height = w * w / 10);\n";
  auto t = repl(path, "set analysis b.height = 30\nparams\nchanges\nsave\n");
  INFO(t.err);
  REQUIRE(t.code == 0);
  std::string saved = readFile(path);
  auto begin = saved.find("param w = ") + 10;
  std::string value = saved.substr(begin, saved.find(';') - begin);
  CHECK(value.size() < 13);  // fewer than the 12 digits of the optimiser's value
  CHECK(std::abs(std::stod(value) * std::stod(value) / 10 - 30) <= 1e-9 * 30);
  CHECK_THAT(t.out, Catch::Contains("by w = " + value + " (nlopt") && Catch::Contains("\nw = " + value + "\n") &&
                        Catch::Contains("  param w: 20 -> " + value + "\n"));
}

TEST_CASE("changes shows a dropped dimension set in the analysis view", "[cli][repl]") {
  auto t = repl(copyOfExample("bed.feat"), "set analysis base.height = 25\nchanges\nquit!\n");
  CHECK_THAT(t.out, Catch::Contains("  base.height: design 20 -> 25, analysis 20 (dropped) -> 25 (dropped)\n") &&
                        Catch::Contains("  base.width: design 860 -> 850, analysis 880 -> 875\n"));
}

TEST_CASE("save refuses to overwrite a change another editor made, unless forced", "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  session::Session s(sourceOf(path));
  REQUIRE(s.setDesign("t", "25").applied);
  std::string read = readFile(path);
  std::string theirs = test::edited(read, "param L  = 2000;", "param L  = 20000;");
  std::ofstream(path) << theirs;
  auto refused = s.save(std::nullopt);
  REQUIRE(refused.conflict);
  CHECK_FALSE(refused.saved());
  CHECK(readFile(path) == theirs);
  CHECK(s.hasUnsavedEdits());
  std::string text = cli::conflictText(*refused.conflict);
  // The first line that differs, as each text has it.
  CHECK(text == "'" + path + "' was changed by another editor since the REPL read it (line 6: 'param L  = 20000;   "
                "# outer length' on disk, 'param L  = 2000;   # outer length' when read); nothing was written. "
                "'save --force' overwrites that change, 'reload' reads it and re-applies this session's edits, "
                "'save FILE' writes elsewhere");
  // A line added at the end differs from the end of the text read.
  std::ofstream(path) << read << "# and one more line\n";
  auto appended = s.save(std::nullopt);
  REQUIRE(appended.conflict);
  CHECK_THAT(cli::conflictText(*appended.conflict),
             Catch::Contains("(line 45: '# and one more line' on disk, the end of the file when read)"));
  std::ofstream(path) << theirs;
  // Elsewhere is no conflict; --force writes over their change.
  std::string other = test::processScratch().file("bed_elsewhere.feat");
  CHECK(s.save(other).saved());
  REQUIRE(s.save(std::nullopt, /*force=*/true).saved());
  CHECK(readFile(path).find("param t  = 25;") != std::string::npos);
  CHECK(readFile(path).find("param L  = 2000;") != std::string::npos);
  CHECK_FALSE(s.hasUnsavedEdits());
}

TEST_CASE("reload re-applies the edits that still apply and says why the others do not", "[cli][repl]") {
  std::string path = copyOfExample("bed.feat");
  session::Session s(sourceOf(path));
  for (auto [target, value] : {std::pair{"t", "25"}, {"head.height", "H + 50"}, {"z0", "160"}, {"L", "2100"}})
    REQUIRE(s.setDesign(target, value).applied);
  // Another editor renames z0, changes the head's height and makes the
  // foot's height 0 at t = 25.
  std::string theirs = readFile(path);
  for (auto [from, to] : {std::pair{"param z0 = 150;", "param zb = 150;"}, {"= z0;", "= zb;"}, {"= z0;", "= zb;"},
                          {"block head(width = W, length = t, height = H);",
                           "block head(width = W, length = t, height = 400);"},
                          {"param H  = 450;", "param H  = 450 - 18*t;"}})
    theirs = test::edited(theirs, from, to);
  std::ofstream(path) << theirs;
  auto outcome = s.reload();
  INFO(outcome.problem);
  REQUIRE(outcome.reloaded);
  CHECK(outcome.reapplied == std::vector<std::string>{"L"});
  std::string text = cli::reloadText(path, outcome);
  CHECK_THAT(text, Catch::StartsWith("reloaded " + path + "; re-applied L\n") &&
                       Catch::Contains("not re-applied: head.height = H + 50 (the other editor made it 400)\n") &&
                       Catch::Contains("not re-applied: t = 25 (it gives the errors below)\n") &&
                       Catch::Contains("'foot.height' must be positive, got 0") &&
                       Catch::Contains("not re-applied: z0 = 160 (the script has no 'z0' now)\n"));
  CHECK(designValue(s, "head", "height") == 400);
  CHECK(s.current().model.params[0].value == 20);  // t as the file has it
  CHECK(cli::changesText(s.changes()).find("  param L: 2000 -> 2100\n") == 0);
  // The reloaded text is the new start: saving finds no conflict.
  CHECK(s.save(std::nullopt).saved());
}

TEST_CASE("reload of a file that no longer reads or parses changes nothing", "[cli][repl]") {
  std::string path = copyOfExample("rib.feat");
  session::Session s(sourceOf(path));
  REQUIRE(s.setDesign("w", "120").applied);
  std::ofstream(path) << "param w = ;\n";
  auto unparsed = s.reload();
  CHECK_FALSE(unparsed.reloaded);
  CHECK(unparsed.problem == "'" + path + "' has syntax errors now; the session is as it was");
  CHECK(unparsed.diagnostics.hasErrors());
  std::filesystem::remove(path);
  auto missing = s.reload();
  CHECK_FALSE(missing.reloaded);
  CHECK_THAT(missing.problem, Catch::StartsWith("cannot read '" + path + "'"));
  CHECK(s.hasUnsavedEdits());
  CHECK(s.current().model.params[s.current().model.findParam("w")->v].value == 120);
}

TEST_CASE("save and reload with the wrong arguments say how they are used", "[cli][repl]") {
  std::string path = copyOfExample("rib.feat");
  std::string before = readFile(path);
  auto t = repl(path, "set w = 120\nsave a.feat b.feat\nreload now\nparams\n");
  CHECK(t.code == cli::kExitScriptError);
  CHECK_THAT(t.err, Catch::StartsWith("error: save [--force] [FILE]\nerror: reload takes no arguments\n"));
  CHECK_THAT(t.out, Catch::Contains("w = 120\n"));  // the session went on, with its edit
  CHECK(readFile(path) == before);
  CHECK_FALSE(fs::exists("a.feat"));
}

TEST_CASE("show --faces lists a view's named faces, of one feature or entity, and refuses an unknown name",
          "[cli][repl][names]") {
  auto t = repl(copyOfExample("bed.feat"),
                "show design --faces rail_l.top\nset t = 30\nshow design --faces rail_l.top\n"
                "show analysis --faces head\nshow design --faces nothing.top\nshow design --faces --json\nquit!\n");
  // One row for the rail's top (t wide, L - 2t long), before and after the edit.
  CHECK(t.out.find("rail_l.top  39200") != std::string::npos);
  CHECK(t.out.find("rail_l.top  58200") != std::string::npos);
  CHECK(t.out.find("rail_l.back") == std::string::npos);
  // The head plate's named edges, split where the rails and base meet it.
  CHECK(t.out.find("head.left#1 = rail_l.front") != std::string::npos);
  CHECK(t.out.find("head.bottom") != std::string::npos);
  CHECK(t.out.find("rail_r.top") == std::string::npos);
  CHECK(t.err.find("error: no face, edge or end point of the design view is named 'nothing.top'") != std::string::npos);
  CHECK(t.err.find("error: --faces is for the text report: --json lists each feature's faces") != std::string::npos);
}
