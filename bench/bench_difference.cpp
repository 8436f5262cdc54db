// The feature difference and combined modified model of a generated
// 100-feature model after moving one feature (goal: under a second), and the
// exact point query (goal: over a million points per second).
//
//   bench_difference [FEATURES]     default 100
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <sstream>
#include <string>

#include "grammar/parse.hpp"
#include "kernel/cellular.hpp"
#include "kernel/difference.hpp"
#include "kernel/placement.hpp"
#include "mesh/detail/subdomain_query.hpp"
#include "session/solid_domain.hpp"

#include "build_info.hpp"  // generated: the commit it is built from

using namespace featc;
using namespace featc::kernel;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Processor time of this process: on a machine shared with other jobs the
// wall time also counts their turns.
double cpuSecondsSince(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// A base plate with a square grid of spots, each carrying in turn a boss
// block, a pin or a through hole; feature `moved` sits `shift` further along x.
std::string generatedScript(int features, int moved, double shift) {
  int spots = features - 1;
  int perRow = static_cast<int>(std::ceil(std::sqrt(spots)));
  double pitch = 100;
  std::ostringstream s;
  s << "block base(width = " << perRow * pitch << ", length = " << perRow * pitch
    << ", height = 20);\n";
  for (int k = 0; k < spots; ++k) {
    double x = (k % perRow) * pitch + 30 + (k + 1 == moved ? shift : 0);
    double y = (k / perRow) * pitch + 30;
    std::string name = "f" + std::to_string(k + 1);
    switch (k % 3) {
      case 0:
        s << "block " << name << "(width = 30, length = 20, height = 15);\n"
          << "attach " << name << ".bottom to base.top;\n"
          << "position " << name << ".left to base.left = " << x << ";\n"
          << "position " << name << ".front to base.front = " << y << ";\n";
        break;
      case 1:
        s << "cylinder " << name << "(radius = 10, height = 25);\n"
          << "attach " << name << ".bottom to base.top;\n"
          << "position " << name << ".axis to base.left = " << x + 10 << ";\n"
          << "position " << name << ".axis to base.front = " << y + 10 << ";\n";
        break;
      default:
        s << "hole " << name << "(radius = 6, height = 20);\n"
          << "attach " << name << ".bottom to base.bottom aligned;\n"
          << "position " << name << ".axis to base.left = " << x + 10 << ";\n"
          << "position " << name << ".axis to base.front = " << y + 10 << ";\n";
    }
  }
  return s.str();
}

struct Placed {
  Model model;
  Placement placement;
};

Placed place(const std::string& text) {
  auto parsed = grammar::parseScript(
      std::make_shared<const SourceFile>(SourceFile{"generated.feat", text}));
  auto built = buildModel(parsed.script);
  auto placed = solvePlacement(built.model);
  if (parsed.diagnostics.hasErrors() || built.diagnostics.hasErrors() ||
      placed.diagnostics.hasErrors()) {
    std::fprintf(stderr, "the generated script does not place\n");
    std::exit(1);
  }
  return {std::move(built.model), std::move(placed.placement)};
}

void benchDifference(const Placed& original, const Placed& modified) {
  constexpr int kRuns = 3;
  double best = 1e300, bestCpu = 1e300;
  for (int run = 0; run < kRuns; ++run) {
    Clock::time_point start = Clock::now();
    std::clock_t cpuStart = std::clock();
    auto difference = computeDifference(original.model, original.placement, modified.model,
                                        modified.placement);
    double differenceSeconds = secondsSince(start);
    if (!difference.difference) {
      std::fprintf(stderr, "the difference failed\n");
      std::exit(1);
    }
    auto combined = combineModified(*difference.difference, modified.model, modified.placement);
    double total = secondsSince(start);
    double cpu = cpuSecondsSince(cpuStart);
    if (!combined.combined) {
      std::fprintf(stderr, "the combined model failed\n");
      std::exit(1);
    }
    std::size_t overlaid = std::count_if(difference.difference->features.begin(),
                                         difference.difference->features.end(),
                                         [](const FeatureDifference& d) { return !d.unchanged; });
    std::printf("run %d: difference %.3f s (%zu of %zu features overlaid), + combined %.3f s "
                "(cpu %.3f s), %zu copycells, %zu newcells\n",
                run + 1, differenceSeconds, overlaid, difference.difference->features.size(),
                total, cpu, combined.combined->copycells.size(), combined.combined->newcells.size());
    best = std::min(best, total);
    bestCpu = std::min(bestCpu, cpu);
  }
  std::printf("difference + combined model, best of %d: %.3f s wall, %.3f s cpu (goal < 1 s: %s)\n",
              kRuns, best, bestCpu, best < 1 ? "met" : bestCpu < 1 ? "met in cpu time" : "missed");
}

void benchPointQuery(const Placed& modified) {
  constexpr std::size_t kPoints = 2'000'000;
  Box3 all = worldBox(modified.model.features[0], modified.placement.frames[0]);
  std::mt19937 random(1);
  std::vector<Vec3> points(kPoints);
  for (auto& p : points)
    for (int a = 0; a < 3; ++a)
      p[a] = std::uniform_real_distribution<double>(all.min[a], all.max[a] + 30)(random);
  mesh::SubdomainQuery query(session::designSubdomains(modified.model, modified.placement));
  Clock::time_point start = Clock::now();
  std::size_t material = 0;
  for (const auto& p : points) material += query.natureAt(p) == mesh::Nature::Additive;
  double natureRate = kPoints / secondsSince(start);
  start = Clock::now();
  std::vector<mesh::SubdomainId> owners;
  std::size_t owned = 0;
  for (const auto& p : points) {
    query.owners(p, owners);
    owned += owners.size();
  }
  double ownersRate = kPoints / secondsSince(start);
  std::printf("point query: nature %.2f M points/s, owners %.2f M points/s "
              "(%zu of %zu points in material, %zu owners; goal > 1 M/s: %s)\n",
              natureRate / 1e6, ownersRate / 1e6, material, kPoints, owned,
              std::min(natureRate, ownersRate) > 1e6 ? "met" : "missed");
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("bench_difference, built from %s\n\n", kBuiltFrom);
  int features = argc > 1 ? std::atoi(argv[1]) : 100;
  if (features < 2) {
    std::fprintf(stderr, "usage: bench_difference [FEATURES >= 2]\n");
    return 2;
  }
  int moved = 1 + (features - 1) / 2;  // a feature in the middle of the plate
  Placed original = place(generatedScript(features, moved, 0));
  Placed modified = place(generatedScript(features, moved, 25));
  std::printf("%d features, f%d moved 25 along x\n", features, moved);
  benchDifference(original, modified);
  benchPointQuery(modified);
  return 0;
}
