// Bad inputs, one row each: what a user (or an adversary) gives featc, the
// exit code it must end with and a phrase its message must hold. Each runs
// the real executable in a directory of its own, under a time limit, and a
// failed command must leave every file in that directory as it was.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/support/names.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct File {
  enum class Kind { Text, ReadOnly, Directory, Example, Symlink };
  std::string name;
  std::string text;  // the content; for an Example, the file under examples/ to copy; for a Symlink, its target
  Kind kind = Kind::Text;
};

struct BadInput {
  std::string what;
  std::vector<File> files;  // written into the case's directory first
  std::string args;         // featc's arguments, run in that directory
  int exitCode;
  std::string phrase;       // in standard output or standard error
  std::string input = "";   // standard input: the REPL's commands
  std::string environment = "";          // NAME=VALUE words before the command
  std::string mayChange = "";            // a directory a failure may write into (a deck's)
};

const std::string kBlock = "units mm;\nblock b(width = 7, length = 11, height = 13);\n";

File script(std::string text) { return {"s.feat", std::move(text)}; }
File example(const std::string& name) { return {name, name, File::Kind::Example}; }

std::string twoBlocks(const std::string& constraint) {
  return "block a(width = 10, length = 10, height = 10);\nblock b(width = 10, length = 10, height = 10);\n" +
         constraint + "\n";
}

// The first bytes of an ELF executable, NULs included.
std::string binaryBytes() {
  std::string bytes("\x7f" "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0\x3e\0\x01\0\0\0", 24);
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  return bytes;
}

const std::vector<BadInput>& badInputs() {
  static const std::vector<BadInput> cases = {
      // Files that are not scripts.
      {"an empty file has nothing to solve", {script("")}, "run s.feat --view analysis --mesh --solve", 1,
       "the script defines no features: there is nothing to solve"},
      {"an empty file has nothing to mesh", {script("")}, "mesh s.feat -o s.msh", 1, "no material to mesh"},
      {"a binary file", {script(binaryBytes())}, "check s.feat", 1, "s.feat:1:1: error: unexpected character '\\x7F'"},
      {"a directory", {{"s.feat", "", File::Kind::Directory}}, "check s.feat", 2, "cannot read 's.feat': it is a directory"},
      {"a missing file", {}, "run missing.feat", 2, "cannot read 'missing.feat'"},
      {"a non-UTF-8 byte in a name", {script("units mm;\nblock b\xff(width = 1, length = 1, height = 1);\n")},
       "check s.feat", 1, "s.feat:2:8: error: unexpected character '\\xFF'"},
      {"a 1 MB line", {script("param a = " + [] {
                          std::string sum;
                          for (int i = 0; i < 500000; ++i) sum += "1+";
                          return sum;
                        }() + "1;\n")},
       "check s.feat", 1, "expression too long"},
      {"10,000 nested brackets", {script("param a = " + std::string(10000, '(') + "1" + std::string(10000, ')') + ";\n")},
       "check s.feat", 1, "nesting too deep"},

      // Script errors.
      {"division by zero", {script("param a = 1/0;\nblock b(width = a, length = 1, height = 1);\n")}, "check s.feat", 1,
       "s.feat:1:13: error: division by zero"},
      {"an overflowing number", {script("param a = 1e400;\n")}, "check s.feat", 1, "number '1e400' is out of range"},
      {"a zero size", {script("block b(width = 0, length = 1, height = 1);\n")}, "run s.feat", 1,
       "'b.width' must be positive, got 0"},
      {"a negative size", {script("block b(width = 1, length = -3, height = 1);\n")}, "run s.feat", 1,
       "'b.length' must be positive, got -3"},
      {"a feature constrained to itself", {script(twoBlocks("attach b.bottom to b.top;"))}, "check s.feat", 1,
       "'b' is constrained to itself"},
      {"an unknown face", {script(twoBlocks("attach b.bottom to a.roof;"))}, "check s.feat", 1,
       "block 'a' has no entity 'roof'"},
      {"a duplicate feature name", {script("block a(width = 1, length = 1, height = 1);\nblock a(width = 2, length = 1, "
                                           "height = 1);\n")},
       "check s.feat", 1, "s.feat:2:7: error: feature 'a' is already defined"},
      {"a parameter cycle", {script("param a = b + 1;\nparam b = a * 2;\nblock x(width = a, length = 1, height = 1);\n")},
       "check s.feat", 1, "cyclic definition: parameter 'a'"},
      {"a syntax error in every statement", {script("block a(width = ;\nblock b(width 1);\n")}, "check s.feat", 1,
       "s.feat:2:"},

      // Sizes and coordinates the geometry cannot hold (items 2 and 3).
      {"a block at x = 1e16", {script("block b(width = 7, length = 11, height = 13) at (1e16, 0, 0);\n")},
       "check s.feat", 1, "s.feat:1:46: error: this puts 'b' 1e+16 mm from the origin along x"},
      {"a block at x = 1e300", {script("block b(width = 7, length = 11, height = 13) at (1e300, 0, 0);\n")},
       "run s.feat -o s.step", 1, "farther than featc holds its sizes to precision"},
      {"a constraint offset that puts a feature 1e9 away",
       {script(twoBlocks("attach b.bottom to a.top; position b.left to a.left = 1e9;"))}, "check s.feat", 1,
       "s.feat:3:27: error: this puts 'b' 1e+09 mm from the origin along x"},
      {"a size of 1e-8", {script("block b(width = 1e-8, length = 11, height = 13);\n")}, "check s.feat", 1,
       "'b.width' = 1e-08 mm is below the smallest size featc models"},
      {"a size of 1e150", {script("block b(width = 1e150, length = 11, height = 13);\n")}, "run s.feat -o s.step", 1,
       "'b.width' = 1e+150 mm is above the largest size featc models"},
      {"sizes spanning 1e7", {script("block b(width = 0.001, length = 11, height = 1e4);\n")}, "check s.feat", 1,
       "'b.width' = 0.001 mm is less than 1/1e+06 of 'b.height'"},

      // Mesh sizes that imply too many nodes (item 1).
      {"a script mesh size of 1e-200",
       {script("units mm; plate p(width = 100, length = 100, thickness = 1); analysis { mesh size 1e-200; }\n")},
       "mesh s.feat --view analysis -o s.msh", 1, "more than 10 million"},
      {"--size 1e-130", {script(kBlock)}, "mesh s.feat --size 1e-130 -o s.msh", 1, "asks for about 10^308 or more nodes"},

      // Command-line values.
      {"--set of an unknown name", {script(kBlock)}, "run s.feat --set nope=3", 2,
       "--set: the script has no parameter or feature argument 'nope'"},
      {"--set without a value", {script(kBlock)}, "run s.feat --set b.width", 2, "--set takes NAME=VALUE, not 'b.width'"},
      {"--set of a broken expression", {script(kBlock)}, "run s.feat --set b.width=1+", 2, "the value is not an expression"},
      {"--set of a negative size", {script(kBlock)}, "run s.feat --set b.width=-1", 1, "'b.width' must be positive, got -1"},
      {"-o in a missing directory", {script(kBlock)}, "run s.feat -o missing/dir/s.step", 1,
       "cannot write 'missing/dir/s.step': No such file or directory"},
      {"-o beneath a regular file", {script(kBlock), {"plain", "x\n"}}, "run s.feat -o plain/s.step", 1,
       "cannot write 'plain/s.step': Not a directory"},
      {"-o onto a read-only file", {script(kBlock), {"kept.step", "not featc's\n", File::Kind::ReadOnly}},
       "run s.feat -o kept.step", 1, "cannot write 'kept.step': it is read-only"},
      {"-o of an unknown format", {script(kBlock)}, "run s.feat -o s.xyz", 2, "unknown format of 's.xyz'"},
      {"--nodes that is not a number", {script(kBlock)}, "mesh s.feat --nodes abc -o s.msh", 2,
       "--nodes takes an integer from 8 to 100000000, not 'abc'"},
      {"--nodes beyond the limit", {script(kBlock)}, "mesh s.feat --nodes 1e30 -o s.msh", 2, "not '1e30'"},
      {"--size 0", {script(kBlock)}, "mesh s.feat --size 0 -o s.msh", 2, "--size takes a positive number, not '0'"},
      {"--size nan", {script(kBlock)}, "mesh s.feat --size nan -o s.msh", 2, "not 'nan'"},
      {"--iterations -1", {script(kBlock)}, "mesh s.feat --iterations -1 -o s.msh", 2,
       "--iterations takes an integer from 0 to 1000, not '-1'"},
      {"--seed beyond 32 bits", {script(kBlock)}, "mesh s.feat --seed 99999999999999999999999 -o s.msh", 2,
       "--seed takes an integer from 0 to 4294967295"},
      {"--faces with --json", {script(kBlock)}, "run s.feat --faces --json", 2, "--json lists each feature's faces"},
      {"mesh without -o", {script(kBlock)}, "mesh s.feat", 2, "'featc mesh' needs -o OUT.msh"},
      {"an unknown command", {}, "frobnicate", 2, "unknown command 'frobnicate'"},
      {"an unknown option gets one line and a pointer to --help", {script(kBlock)}, "run s.feat --bogus", 2,
       "unknown option '--bogus' for 'featc run'\nTry 'featc run --help'.\n"},
      {"a subcommand's --help", {}, "mesh -h", 0, "usage: featc mesh FILE"},
      {"repl --help opens no file", {}, "repl --help", 0, "usage: featc repl FILE"},

      // Failures reported as JSON (item 13).
      {"mesh --json of a script error", {script("block b(width = 0, length = 1, height = 1);\n")},
       "mesh s.feat -o s.msh --json", 1, "\"severity\": \"error\""},
      {"diff --json of scripts in different units", {script(kBlock), {"m.feat", "units m;\n" + kBlock.substr(10)}},
       "diff s.feat m.feat --json", 1, "\"code\": \"different-units\""},

      // diff of scripts that are not one model before and after an edit.
      {"diff of unrelated scripts", {script(kBlock), example("bed.feat")}, "diff s.feat bed.feat", 1,
       "the scripts have no feature name in common"},

      // The analysis view and the solve (items 4, 14, 16).
      {"an analysis-only conflict still shows the design view",
       {script("block a(width = 100, length = 40, height = 20);\nblock b(width = 30, length = 40, height = 10);\n"
               "attach b.bottom to a.top; position b.left to a.left = 0; position b.front to a.front = 0;\n"
               "block c(width = 30, length = 40, height = 20);\n"
               "attach c.bottom to a.top; position c.right to a.right = 0; position c.front to a.front = 0;\n"
               "analysis { plate b; plate c; }\n")},
       "run s.feat --view design", 0, "warning: the analysis view cannot be derived: conflicting adjustments"},
      {"an analysis STL cannot hold beams", {example("table.feat")}, "run table.feat --view analysis -o t.stl", 0,
       "the beams 'leg1', 'leg2', 'leg3', 'leg4', 'stretcher' are not in 't.stl'"},
      {"--solve without a material stops before meshing",
       {script("block b(width = 70, length = 11, height = 13);\nanalysis { fix b.left; load b.right force (0, 0, 1); }\n")},
       "run s.feat --view analysis --mesh --solve", 1, "the analysis view has no material"},

      {"-o through a symlink onto a read-only file",
       {script(kBlock), {"kept.step", "not featc's\n", File::Kind::ReadOnly}, {"link.step", "kept.step", File::Kind::Symlink}},
       "run s.feat -o link.step", 1, "cannot write 'link.step' (a link to 'kept.step'): it is read-only"},
      {"a failed solve keeps its deck and removes an earlier solve's results",
       {{"cube.feat", "block cube(width = 10, length = 10, height = 10);\nanalysis { material m(E = 1000, nu = 0.3); "
                      "use m; fix cube.left;\n  load cube.right force (1, 0, 0); mesh size 5; }\n"},
        {"cube.ccx", "", File::Kind::Directory}, {"cube.ccx/cube.frd", "from an earlier solve\n"}},
       "run cube.feat --view analysis --mesh --solve", 1,
       "the deck (with the mesh) is kept: cube.ccx/cube.inp", "", "FEATC_CCX=false", "cube.ccx"},

      // The REPL fed garbage (item 5 among it).
      {"binary bytes into the REPL", {script(kBlock)}, "repl s.feat", 1, "error: unknown command", binaryBytes()},
      {"REPL commands without their arguments", {script(kBlock)}, "repl s.feat", 1, "error: nothing to undo",
       "frobnicate\nset\nset = 3\nset b.width =\nset b.width = 1/0\nset analysis b.width = 5 via\nundo\nredo\n"
       "mesh --nodes x\nshow sideways\n"},
      {"a REPL save to a missing directory", {script(kBlock)}, "repl s.feat", 1,
       "cannot write '/nonexistent-dir/x.feat'", "set b.width = 8\nsave /nonexistent-dir/x.feat\n"},
      {"a REPL quit with unsaved edits", {script(kBlock)}, "repl s.feat", 1,
       "error: the edits are not saved: 'save' writes them into s.feat, 'quit!' discards them",
       "set b.width = 8\nquit\nsave\n"},
      {"the end of the REPL's input with unsaved edits", {script(kBlock)}, "repl s.feat", 1,
       "error: the edits are not saved", "set b.width = 8\n"},
      {"REPL save and reload with extra arguments", {script(kBlock)}, "repl s.feat", 1,
       "error: reload takes no arguments", "set b.width = 8\nsave a.feat b.feat\nreload now\nquit!\n"},
      {"a REPL session on a script with a syntax error", {script("block b(width = 1 length = 1, height = 1);\n")},
       "repl s.feat", 1, "has syntax errors; the REPL edits a script that parses: fix them in an editor", "params\n"},
      {"a REPL set analysis on a script whose model has errors",
       {script("block b(width = -1, length = 1, height = 1);\n")}, "repl s.feat", 1,
       "error: the edit was not made: the analysis view cannot be derived", "set analysis b.width = 2\nshow design\n"},
      {"a parameter named via_h after 'via'",
       {script("param via_h = 10;\nblock b(width = 20, length = 10, height = via_h * 2);\n")}, "repl s.feat", 0,
       "by via_h = 15 (exact", "set analysis b.height = 30 via via_h\nundo\n"},
  };
  return cases;
}

void writeFiles(const fs::path& dir, const std::vector<File>& files) {
  for (const File& f : files) {
    fs::path path = dir / f.name;
    switch (f.kind) {
      case File::Kind::Directory: fs::create_directory(path); break;
      case File::Kind::Symlink: fs::create_symlink(f.text, path); break;
      case File::Kind::Example:
        fs::copy_file(fs::path(FEATC_SOURCE_DIR) / "examples" / f.text, path);
        break;
      case File::Kind::Text:
      case File::Kind::ReadOnly:
        std::ofstream(path, std::ios::binary) << f.text;
        if (f.kind == File::Kind::ReadOnly) fs::permissions(path, fs::perms::owner_read | fs::perms::group_read);
        break;
    }
  }
}

// Every entry under `dir` but those under `skipped`: its kind, mode and content.
std::map<std::string, std::string> snapshot(const fs::path& dir, const std::string& skipped) {
  std::map<std::string, std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    std::string name = fs::relative(entry.path(), dir).string();
    if (!skipped.empty() && name.rfind(skipped, 0) == 0) continue;
    std::string state = std::to_string(static_cast<int>(entry.symlink_status().type())) + " " +
                        std::to_string(static_cast<int>(entry.symlink_status().permissions())) + " ";
    if (entry.is_regular_file()) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream content;
      content << in.rdbuf();
      state += content.str();
    }
    entries[name] = state;
  }
  return entries;
}

}  // namespace

TEST_CASE("every bad input ends with its exit code and says what is wrong, changing no file", "[cli]") {
  REQUIRE(badInputs().size() >= 40);
  for (const BadInput& c : badInputs()) {
    featc::test::TempDir dir("featc_bad_input");
    writeFiles(dir.path, c.files);
    std::string inputFile;
    if (!c.input.empty()) {
      inputFile = dir.file("commands.txt");
      std::ofstream(inputFile, std::ios::binary) << c.input;
    }
    auto before = snapshot(dir.path, c.mayChange);
    auto run = featc::test::runFeatcProcess(dir.path, c.args, {.inputFile = inputFile, .environment = c.environment});
    INFO(c.what << ": featc " << c.args << "\n" << run.text.substr(0, 2000));
    CHECK(run.code == c.exitCode);
    CHECK(run.text.find(c.phrase) != std::string::npos);
    CHECK(featc::test::numberedEntity(run.text) == std::nullopt);
    if (c.exitCode != 0) CHECK(snapshot(dir.path, c.mayChange) == before);
  }
}
