// Test helpers: a script from a string, run through parse -> model -> placement.
#pragma once

#include <memory>
#include <string>

#include "grammar/parse.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"

namespace featc::test {

inline std::shared_ptr<const SourceFile> source(std::string text, std::string path = "test.feat") {
  return std::make_shared<const SourceFile>(SourceFile{std::move(path), std::move(text)});
}

struct Built {
  kernel::Model model;
  kernel::Placement placement;
  Diagnostics diagnostics;  // of every stage that ran
  bool placed = false;
};

// Stops at the first stage with errors, like the command line.
inline Built build(std::string text) {
  Built b;
  auto parsed = grammar::parseScript(source(std::move(text)));
  b.diagnostics.append(parsed.diagnostics);
  if (b.diagnostics.hasErrors()) return b;
  auto model = kernel::buildModel(parsed.script);
  b.model = std::move(model.model);
  b.diagnostics.append(model.diagnostics);
  if (b.diagnostics.hasErrors()) return b;
  auto placement = kernel::solvePlacement(b.model);
  b.placement = std::move(placement.placement);
  b.diagnostics.append(placement.diagnostics);
  b.placed = !b.diagnostics.hasErrors();
  return b;
}

// The only diagnostic of `severity`; fails the test when there is not exactly one.
inline const Diagnostic& only(const Diagnostics& diagnostics, Severity severity) {
  const Diagnostic* found = nullptr;
  int count = 0;
  for (const auto& d : diagnostics.all())
    if (d.severity == severity) {
      found = &d;
      ++count;
    }
  if (count != 1)
    throw std::runtime_error("expected exactly one diagnostic, got " + std::to_string(count) +
                             (found ? ": " + found->message : std::string()));
  return *found;
}

inline std::string at(const Diagnostic& d) {
  return std::to_string(d.range.begin.line) + ":" + std::to_string(d.range.begin.col);
}

}  // namespace featc::test
