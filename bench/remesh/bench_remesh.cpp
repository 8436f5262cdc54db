// Remeshing against meshing from scratch (thesis Table 6.1) on the
// six cases of Figure 6.7 (examples/remesh/): for each case, node target and
// iteration count, the original is meshed, the modified model is remeshed
// from it at the same density, and then meshed from scratch aiming at the
// remesh's node count (as the thesis does). Prints a markdown table: times, remesh/full, nodes
// reused / moved / new, the previous elements kept (thesis 6.8; "-" when the
// whole mesh had to be extracted again), and both meshes' quality. Times are wall seconds and
// processor seconds (std::clock): the machine is shared, and the processor
// time is the steadier measure of the work. With --repeat K each is timed K
// times and reports its fastest run (the meshes are the same every
// time): a slower run measures the other work on the machine as well.
//
//   bench_remesh [--targets 15000,100000] [--iterations 5,10] [--cases simple,tool1-ab,...] [--repeat K]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "build_info.hpp"  // generated: the commit it is built from
#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"
#include "session/evaluation.hpp"
#include "session/heap.hpp"
#include "session/solid_domain.hpp"

using namespace featc;

namespace {

struct Case {
  std::string name, original, modified;  // example files under examples/remesh/
};

const std::vector<Case> kCases{{"simple", "simple_a", "simple_b"}, {"tool1-ab", "tool1_a", "tool1_b"},
                               {"tool1-ac", "tool1_a", "tool1_c"}, {"tool2-ab", "tool2_a", "tool2_b"},
                               {"tool2-bc", "tool2_b", "tool2_c"}, {"tool3", "tool3_a", "tool3_b"}};

session::Evaluation evaluated(const std::string& name) {
  std::string path = FEATC_SOURCE_DIR "/examples/remesh/" + name + ".feat";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  auto source = std::make_shared<const SourceFile>(SourceFile{name + ".feat", text.str()});
  auto e = session::evaluateScript(source, {.overrides = {}, .buildGeometry = true});
  if (!e.design) throw std::runtime_error(path + ": the design does not build");
  return e;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  return parts;
}

mesh::MeshOptions optionsFor(std::size_t nodes, int iterations) {
  mesh::MeshOptions o;
  o.vtm.nodes = nodes;
  o.vtm.iterations = iterations;
  return o;
}

// Processor seconds since `start`.
double cpuSince(std::clock_t start) { return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

template <class Result>
struct Timed {
  Result result;
  double cpu = 0;  // processor seconds
};

// The run of `repeat` with the fewest wall seconds.
template <class Run>
auto fastestOf(int repeat, Run run) {
  std::optional<Timed<decltype(run())>> best;
  for (int r = 0; r < repeat; ++r) {
    std::clock_t start = std::clock();
    auto result = run();
    double cpu = cpuSince(start);
    if (!result.mesh) return Timed<decltype(run())>{std::move(result), cpu};
    if (!best || result.stats.seconds < best->result.stats.seconds) best = {std::move(result), cpu};
  }
  return std::move(*best);
}

std::string quality(const mesh::QualityReport& q) {
  char text[128];
  std::snprintf(text, sizeof text, "%.3f / %.3f / %.3f | %.1f / %.1f", q.qMin, q.qP1, q.qMean, q.dihedralMin,
                q.dihedralMax);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  featc::session::setUpHeapForMeshing();  // as featc does
  std::vector<std::size_t> targets{15000, 100000};
  std::vector<int> iterations{5, 10};
  std::vector<std::string> names;
  for (const Case& c : kCases) names.push_back(c.name);
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--targets" && i + 1 < argc) {
      targets.clear();
      for (const auto& t : split(argv[++i])) targets.push_back(std::stoul(t));
    } else if (a == "--iterations" && i + 1 < argc) {
      iterations.clear();
      for (const auto& t : split(argv[++i])) iterations.push_back(std::stoi(t));
    } else if (a == "--cases" && i + 1 < argc) {
      names = split(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc && std::atoi(argv[i + 1]) > 0) {
      repeat = std::atoi(argv[++i]);
    } else {
      std::cerr << "usage: bench_remesh [--targets 15000,100000] [--iterations 5,10] [--cases simple,tool1-ab,...] "
                   "[--repeat N]\n";
      return 2;
    }
  }
  std::printf("bench_remesh, built from %s\n\n", kBuiltFrom);
  std::printf("| case | target | it. | full nodes | full s (cpu) | remesh nodes | remesh s (cpu) | %% wall (cpu) "
              "| reused | moved | new | kept elements | full q min / p1 / mean | full dih min / max "
              "| remesh q min / p1 / mean | remesh dih min / max |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (std::size_t target : targets)
    for (const std::string& name : names) {
      auto c = std::find_if(kCases.begin(), kCases.end(), [&](const Case& k) { return k.name == name; });
      if (c == kCases.end()) {
        std::cerr << "unknown case " << name << "\n";
        return 2;
      }
      auto a = evaluated(c->original);
      auto b = evaluated(c->modified);
      for (int k : iterations) {
        session::SolidDomain original(*a.design, session::designSubdomains(a.model, a.placement));
        session::SolidDomain modified(*b.design, session::designSubdomains(b.model, b.placement));
        auto change = session::designChange(a.model, a.placement, b.model, b.placement);
        auto previous = mesh::meshSolid(original, optionsFor(target, k));
        if (!previous.mesh) {
          std::printf("| %s | %zu | %d | original failed: %s |\n", name.c_str(), target, k,
                      previous.failure->message.c_str());
          continue;
        }
        // At the previous density, as the thesis remeshes (tool3's base grows
        // 75 %: at the same node count it would be meshed from scratch).
        auto same = optionsFor(target, k);
        same.size = previous.stats.spacing;
        auto [remeshed, remeshCpu] = fastestOf(repeat, [&] {
          return mesh::remeshSolid(*previous.mesh, modified, change, same);
        });
        if (!remeshed.mesh) {
          std::printf("| %s | %zu | %d | remesh failed: %s |\n", name.c_str(), target, k, remeshed.failure->message.c_str());
          continue;
        }
        auto [full, fullCpu] = fastestOf(repeat, [&] {
          return mesh::meshSolid(modified, optionsFor(remeshed.mesh->points.size(), k));
        });
        if (!full.mesh) {
          std::printf("| %s | %zu | %d | full mesh failed: %s |\n", name.c_str(), target, k, full.failure->message.c_str());
          continue;
        }
        std::string kept = remeshed.remesh.spliced ? std::to_string(remeshed.remesh.keptTets) + " of " +
                                                         std::to_string(remeshed.mesh->tets.size())
                                                   : "-";
        std::printf("| %s | %zu | %d | %zu | %.2f (%.2f) | %zu | %.2f (%.2f) | %.1f (%.1f) | %zu | %zu | %zu | %s | %s | %s |\n",
                    name.c_str(), target, k, full.mesh->points.size(), full.stats.seconds, fullCpu,
                    remeshed.mesh->points.size(), remeshed.stats.seconds, remeshCpu,
                    100 * remeshed.stats.seconds / full.stats.seconds, 100 * remeshCpu / fullCpu,
                    remeshed.remesh.reused, remeshed.remesh.moved, remeshed.remesh.created, kept.c_str(),
                    quality(full.quality).c_str(), quality(remeshed.quality).c_str());
        std::fprintf(stderr, "%s %zu %d remesh stages:", name.c_str(), target, k);
        for (const auto& s : remeshed.stats.stages)
          std::fprintf(stderr, " %s %.2f%s", std::string(mesh::toString(s.stage)).c_str(), s.seconds,
                       s.stage == mesh::Stage::Splice ? (" (" + s.what + ")").c_str() : "");
        std::fprintf(stderr, " | nodes in the local optimisation per iteration:");
        for (const auto& it : remeshed.stats.iterations) std::fprintf(stderr, " %zu", it.nodes);
        std::fprintf(stderr, " | full stages:");
        for (const auto& s : full.stats.stages)
          std::fprintf(stderr, " %s %.2f", std::string(mesh::toString(s.stage)).c_str(), s.seconds);
        std::fprintf(stderr, "\n");
        std::fflush(stdout);
      }
    }
  return 0;
}
