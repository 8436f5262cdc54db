// Benchmark: on a generated 300-feature model, the time to
// re-derive both views after a design edit (goal: median under 50 ms) and
// to solve an analysis edit through nlopt (goal: under 200 ms).
//
//   cmake --build build --target bench_views && build/bench/bench_views
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "session/session.hpp"

#include "build_info.hpp"  // generated: the commit it is built from

namespace {

// Rows of boards standing on a floor plate, each board a plate abstraction
// attached to the one below, so that every derivation has adjustments to
// find and propagate. The first board's width is p^2: its analysis width is
// then not linear in p, and the analysis edit needs the optimiser.
std::string boardModel(int features) {
  std::string text = "param t = 4;\nparam p = 10;\n";
  text += "block floor(width = 4000, length = 4000, height = t);\n";
  int columns = 10;
  for (int i = 1; i < features; ++i) {
    int column = (i - 1) % columns, row = (i - 1) / columns;
    std::string name = "b" + std::to_string(i);
    std::string below = row == 0 ? "floor" : "b" + std::to_string(i - columns);
    std::string width = i == 1 ? "p^2" : std::to_string(80 + i % 7);
    text += "block " + name + "(width = " + width + ", length = t, height = 30);\n";
    text += "attach " + name + ".bottom to " + below + ".top;\n";
    text += "position " + name + ".left to floor.left = " + std::to_string(10 + 200 * column) + ";\n";
    text += "position " + name + ".front to floor.front = " + std::to_string(10 + 200 * column) + ";\n";
  }
  text += "analysis { auto ratio 0.2; }\n";
  return text;
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  std::printf("bench_views, built from %s\n\n", kBuiltFrom);
  using Clock = std::chrono::steady_clock;
  auto source = std::make_shared<const featc::SourceFile>(
      featc::SourceFile{"boards300.feat", boardModel(300)});
  featc::session::Session session(source);
  if (!session.loaded()) {
    std::fprintf(stderr, "the generated model has errors\n");
    return 1;
  }
  std::size_t adjustments = 0;
  for (const auto& f : session.current().analysis.features) adjustments += f.adjustments.size();
  std::printf("model: %zu features, %zu constraints, %zu adjustments\n",
              session.current().model.features.size(), session.current().model.constraints.size(),
              adjustments);

  std::vector<double> design;
  for (int i = 0; i < 21; ++i) {
    auto start = Clock::now();
    auto edit = session.setDesign("t", std::to_string(4 + (i % 3)));
    design.push_back(millisecondsSince(start));
    if (!edit.applied) std::fprintf(stderr, "design edit failed: %s\n", edit.problem.c_str());
  }
  std::printf("design edit, both views re-derived: median %.1f ms (min %.1f, max %.1f, %zu runs)\n",
              median(design), *std::min_element(design.begin(), design.end()),
              *std::max_element(design.begin(), design.end()), design.size());

  std::vector<double> analysis;
  for (int i = 0; i < 5; ++i) {
    auto start = Clock::now();
    auto edit = session.setAnalysis("b1.width", 150 + 10 * i, std::nullopt);
    analysis.push_back(millisecondsSince(start));
    if (edit.applied)
      std::printf("  analysis b1.width = %g by %s = %.12g (%s, %d derivations)\n", 150.0 + 10 * i,
                  edit.solution->designTarget.c_str(), edit.solution->designValue,
                  edit.solution->exact ? "exact" : "nlopt", edit.solution->evaluations);
    else
      std::printf("  analysis edit failed: %s\n", edit.problem.c_str());
  }
  std::printf("analysis edit through nlopt: median %.1f ms (min %.1f, max %.1f, %zu runs)\n",
              median(analysis), *std::min_element(analysis.begin(), analysis.end()),
              *std::max_element(analysis.begin(), analysis.end()), analysis.size());
  return 0;
}
