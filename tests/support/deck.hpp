// Reading a CalculiX deck's text in tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace featc::test {

// The data lines after `keyword` up to the next keyword line.
inline std::vector<std::string> section(const std::string& deck, const std::string& keyword) {
  std::istringstream in(deck.substr(deck.find(keyword + "\n") + keyword.size() + 1));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line) && line[0] != '*';) lines.push_back(line);
  return lines;
}


// The members of a node or element set (`*NSET, NSET=NAME`), as numbers.
inline std::vector<std::size_t> setMembers(const std::string& deck, const std::string& keyword) {
  std::vector<std::size_t> members;
  for (const auto& line : section(deck, keyword)) {
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) members.push_back(std::stoul(field));
  }
  return members;
}

inline std::vector<double> numbers(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) values.push_back(std::stod(field));
  return values;
}


}  // namespace featc::test
