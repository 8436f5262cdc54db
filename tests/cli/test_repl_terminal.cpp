// The REPL at a terminal: featc driven through a pseudo-terminal, keys in
// and its screen read back, for what a pipe cannot show (readline, Ctrl-C,
// Ctrl-D, history, completion).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/temp_dir.hpp"
#include "tests/support/terminal.hpp"
#include "tests/support/text.hpp"

using namespace featc;
namespace fs = std::filesystem;

namespace {

constexpr const char* kCtrlC = "\x03";
constexpr const char* kCtrlD = "\x04";
constexpr const char* kUp = "\x1b[A";

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scratch copy of an example in `dir`, and a home for the history.
std::string copyOfExample(const test::TempDir& dir, const std::string& name) {
  fs::copy_file(fs::path(FEATC_SOURCE_DIR) / "examples" / name, dir.file(name));
  return dir.file(name);
}

// Waits for featc to draw `text`; on failure, shows what it drew.
void expectShown(test::Terminal& terminal, const std::string& text) {
  bool shown = terminal.waitFor(text);
  INFO("featc drew:\n" << terminal.output());
  REQUIRE(shown);
}

}  // namespace

TEST_CASE("at a terminal Ctrl-C cancels the line being typed, not the session", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_ctrl_c");
  test::Terminal terminal({"repl", copyOfExample(dir, "bed.feat")}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("set t = 99");
  // Echoed, so readline has read it: a Ctrl-C the terminal turns into a
  // signal first would leave the keys for the next line.
  expectShown(terminal, "set t = 99");
  terminal.type(kCtrlC);
  expectShown(terminal, "featc> ");
  terminal.type("params\n");
  expectShown(terminal, "t = 20\r\n");
  terminal.type("quit\n");
  CHECK(terminal.exitCode() == 0);
}

TEST_CASE("at a terminal Ctrl-D with unsaved edits asks as quit does", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_ctrl_d");
  std::string script = copyOfExample(dir, "bed.feat");
  std::string before = readFile(script);
  test::Terminal terminal({"repl", script}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("set t = 25\n");
  expectShown(terminal, "featc> ");
  terminal.type(kCtrlD);
  expectShown(terminal, "the edits are not saved; quit anyway? [y/N] ");
  terminal.type("n\n");
  expectShown(terminal, "featc> ");
  terminal.type("params\n");
  expectShown(terminal, "t = 25\r\n");  // the session went on, with its edit
  // A Ctrl-D typed before readline takes the terminal again would be the
  // line discipline's end of file, which readline never sees.
  expectShown(terminal, "featc> ");
  // Ctrl-C at the question is a no, too.
  terminal.type(kCtrlD);
  expectShown(terminal, "the edits are not saved; quit anyway? [y/N] ");
  terminal.type(kCtrlC);
  expectShown(terminal, "featc> ");
  terminal.type("params\n");
  expectShown(terminal, "t = 25\r\n");
  terminal.type("quit\n");
  expectShown(terminal, "the edits are not saved; quit anyway? [y/N] ");
  terminal.type("y\n");
  CHECK(terminal.exitCode() == 0);
  CHECK(readFile(script) == before);
}

TEST_CASE("at a terminal Ctrl-D without edits and quit! end the session at once", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_quit");
  std::string script = copyOfExample(dir, "rib.feat");
  {
    test::Terminal terminal({"repl", script}, dir.path.string());
    expectShown(terminal, "featc> ");
    terminal.type(kCtrlD);
    CHECK(terminal.exitCode() == 0);
  }
  test::Terminal terminal({"repl", script}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("set w = 120\nquit!\n");
  CHECK(terminal.exitCode() == 0);
  CHECK(terminal.output().find("quit anyway?") == std::string::npos);
}

TEST_CASE("at a terminal Ctrl-C stops a running mesh and the session goes on", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_mesh");
  test::Terminal terminal({"repl", copyOfExample(dir, "rib.feat")}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("mesh --nodes 60000 --iterations 1000\n");
  expectShown(terminal, "iteration 2: ");  // VTM's loop is running
  terminal.type(kCtrlC);
  expectShown(terminal, "error: the mesh was cancelled; the kept mesh is as it was");
  expectShown(terminal, "featc> ");
  terminal.type("set w = 120\n");
  expectShown(terminal, "w = 120\r\n");
  CHECK(terminal.output().find("remeshed") == std::string::npos);  // no mesh was kept
  terminal.type("quit!\n");
  CHECK(terminal.exitCode() == 0);
}

TEST_CASE("save at a terminal refuses another editor's change until reload", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_save");
  std::string script = copyOfExample(dir, "bed.feat");
  test::Terminal terminal({"repl", script}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("set t = 25\n");
  expectShown(terminal, "featc> ");
  std::string theirs = test::edited(readFile(script), "param L  = 2000;", "param L  = 2100;");
  std::ofstream(script) << theirs;
  terminal.type("save\n");
  expectShown(terminal, "error: '" + script + "' was changed by another editor since the REPL read it");
  CHECK(readFile(script).find("param t  = 20;") != std::string::npos);
  terminal.type("reload\n");
  expectShown(terminal, "reloaded " + script + "; re-applied t\r\n");
  terminal.type("save\n");
  expectShown(terminal, "saved " + script);
  terminal.type("quit\n");
  CHECK(terminal.exitCode() == 0);
  std::string saved = readFile(script);
  CHECK(saved.find("param t  = 25;") != std::string::npos);
  CHECK(saved.find("param L  = 2100;") != std::string::npos);
}

TEST_CASE("the command history is kept across sessions in ~/.featc_history", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_history");
  std::string script = copyOfExample(dir, "rib.feat");
  {
    test::Terminal terminal({"repl", script}, dir.path.string());
    expectShown(terminal, "featc> ");
    terminal.type("params\nquit\n");
    CHECK(terminal.exitCode() == 0);
  }
  CHECK(readFile(dir.path / ".featc_history") == "params\nquit\n");
  CHECK((fs::status(dir.path / ".featc_history").permissions() & fs::perms::group_read) == fs::perms::none);
  test::Terminal terminal({"repl", script}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type(std::string(kUp) + kUp + "\n");  // the last session's params
  expectShown(terminal, "w = 100\r\n");
  terminal.type("quit\n");
  CHECK(terminal.exitCode() == 0);
}

TEST_CASE("a history that cannot be kept is a warning, and the session goes on", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_no_history");
  test::Terminal terminal({"repl", copyOfExample(dir, "rib.feat")}, (dir.path / "no" / "home").string());
  expectShown(terminal, "warning: the command history cannot be kept in '" +
                           (dir.path / "no" / "home" / ".featc_history").string() + "': No such file or directory");
  expectShown(terminal, "featc> ");
  terminal.type("params\n");
  expectShown(terminal, "w = 100\r\n");
  terminal.type("quit\n");
  CHECK(terminal.exitCode() == 0);
}

TEST_CASE("without HOME no history is kept, and nothing warns", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_no_home");
  test::Terminal terminal({"repl", copyOfExample(dir, "rib.feat")}, "");
  expectShown(terminal, "featc> ");
  terminal.type("params\n");
  expectShown(terminal, "w = 100\r\n");
  terminal.type("quit\n");
  CHECK(terminal.exitCode() == 0);
  CHECK(terminal.output().find("warning") == std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / ".featc_history"));
}

TEST_CASE("Tab completes commands, parameter names, FEATURE.ARG names and face names", "[cli][repl][terminal]") {
  test::TempDir dir("featc_terminal_completion");
  std::string script = copyOfExample(dir, "bed.feat");
  test::Terminal terminal({"repl", script}, dir.path.string());
  expectShown(terminal, "featc> ");
  terminal.type("par\t\n");
  expectShown(terminal, "z0 = 150\r\n");
  terminal.type("set hea\tle\t= 25\n");  // head. is the common prefix, then head.length
  expectShown(terminal, "head.length = 25\r\n");
  terminal.type("set h = 2*z\t\n");  // in the expression too
  expectShown(terminal, "h = 2*z0\r\n");
  terminal.type("show an\t\n");
  expectShown(terminal, "plate");
  // The view's face names: with h = 2*z0 the rails' tops are flush with the
  // boards' and merge with them into one face.
  terminal.type("show design --faces rail_r.t\t\n");
  expectShown(terminal, "head.top = rail_l.top, rail_r.top, foot.top");
  terminal.type("quit!\n");
  CHECK(terminal.exitCode() == 0);
}
