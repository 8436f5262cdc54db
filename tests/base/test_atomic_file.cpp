// Writing result files: through symlinks, keeping a file's mode, refusing a
// read-only file, and never leaving half a file or a temporary behind.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/atomic_file.hpp"
#include "tests/support/temp_dir.hpp"

using namespace featc;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<std::string> writeText(const std::string& path, const std::string& text) {
  return writeAtomically(path, [&](std::ostream& out) { out << text; });
}

fs::perms permsOf(const fs::path& path) { return fs::status(path).permissions(); }

}  // namespace

TEST_CASE("a write through a symlink replaces the file it points at and keeps the link", "[base]") {
  test::TempDir dir("featc_atomic_link");
  std::string real = dir.file("real.feat"), link = dir.file("link.feat");
  std::ofstream(real) << "old\n";
  fs::create_symlink("real.feat", link);
  REQUIRE_FALSE(writeText(link, "new\n"));
  CHECK(fs::is_symlink(link));
  CHECK(readFile(real) == "new\n");
  CHECK(readFile(link) == "new\n");
}

TEST_CASE("a write keeps the file's mode", "[base]") {
  test::TempDir dir("featc_atomic_mode");
  std::string path = dir.file("private.feat");
  std::ofstream(path) << "old\n";
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  REQUIRE_FALSE(writeText(path, "new\n"));
  CHECK(permsOf(path) == (fs::perms::owner_read | fs::perms::owner_write));
  CHECK(readFile(path) == "new\n");
}

TEST_CASE("a read-only file is refused and left as it was, whoever writes", "[base]") {
  test::TempDir dir("featc_atomic_readonly");
  std::string path = dir.file("kept.feat");
  std::ofstream(path) << "kept\n";
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  auto problem = writeText(path, "lost\n");
  REQUIRE(problem);
  CHECK(*problem == "cannot write '" + path + "': it is read-only");
  CHECK(readFile(path) == "kept\n");
  // Through a link, the message names the file behind it.
  std::string link = dir.file("link.feat");
  fs::create_symlink("kept.feat", link);
  auto throughLink = writeText(link, "lost\n");
  REQUIRE(throughLink);
  CHECK(*throughLink == "cannot write '" + link + "' (a link to '" + path + "'): it is read-only");
  CHECK(readFile(path) == "kept\n");
  fs::permissions(path, fs::perms::owner_write, fs::perm_options::add);
}

TEST_CASE("a failed write leaves the good file and no temporary", "[base]") {
  test::TempDir dir("featc_atomic_fail");
  std::string path = dir.file("good.txt");
  std::ofstream(path) << "good\n";
  auto problem = writeThroughTemporary(path, [](const std::string&) -> std::optional<std::string> {
    return "the writer gave up";
  });
  REQUIRE(problem);
  CHECK(*problem == "cannot write '" + path + "': the writer gave up");
  CHECK(readFile(path) == "good\n");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path)) files += entry.is_regular_file();
  CHECK(files == 1);
  CHECK(writeText(dir.file("no/such/dir/x.txt"), "x").has_value());
}
