// Walks a command's arguments: flags, the values they take, and the words
// between them. A mistake is a UsageError naming the flag or the word.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.hpp"

namespace featc::cli {

class ArgReader {
 public:
  // `command` as usage errors name it: "featc mesh".
  ArgReader(const std::vector<std::string>& args, std::string command, std::size_t first = 0)
      : args_(args), command_(std::move(command)), i_(first - 1) {}

  // Advances to the next argument; false past the last.
  bool next() { return ++i_ < args_.size(); }
  const std::string& current() const { return args_[i_]; }
  bool is(std::string_view flag) const { return args_[i_] == flag; }
  bool hasValue() const { return i_ + 1 < args_.size(); }
  // The current flag's value: the argument after it.
  std::string value() {
    if (!hasValue()) throw UsageError{current() + " needs a value"};
    return args_[++i_];
  }
  // The current argument is a word (not an option); an option no case took
  // is unknown to the command.
  const std::string& word() const {
    if (current().size() > 1 && current()[0] == '-')
      throw UsageError{"unknown option '" + current() + "' for '" + command_ + "'"};
    return current();
  }
  // The current word as the command's FILE: a second one is unexpected.
  void file(std::string& into) const {
    if (!into.empty()) throw UsageError{"unexpected argument '" + word() + "'"};
    into = word();
  }

 private:
  const std::vector<std::string>& args_;
  std::string command_;
  std::size_t i_;
};

// Reads the current sizing flag (--nodes N, --size H, --iterations K,
// --seed S, --graded) into `request`. False when it is none of them;
// UsageError on a bad value.
bool readMeshFlag(ArgReader& args, session::MeshRequest& request);

}  // namespace featc::cli
