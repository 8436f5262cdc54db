#include "cli/meshing.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "cli/commands.hpp"

namespace featc::cli {

namespace {

long long integerArg(const std::string& flag, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw UsageError{flag + " takes an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                         ", not '" + text + "'"};
  return v;
}

double positiveArg(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw UsageError{flag + " takes a positive number, not '" + text + "'"};
  return v;
}

}  // namespace

bool readMeshFlag(const std::vector<std::string>& args, std::size_t& i, MeshRequest& request) {
  const std::string& flag = args[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= args.size()) throw UsageError{flag + " needs a value"};
    return args[++i];
  };
  if (flag == "--nodes") {
    request.nodes = static_cast<std::size_t>(integerArg(flag, value(), 8, 100000000));
  } else if (flag == "--size") {
    request.size = positiveArg(flag, value());
  } else if (flag == "--iterations") {
    request.iterations = static_cast<int>(integerArg(flag, value(), 0, 1000));
  } else if (flag == "--seed") {
    request.seed = static_cast<std::uint32_t>(integerArg(flag, value(), 0, 4294967295LL));
  } else if (flag == "--graded") {
    request.graded = true;
  } else {
    return false;
  }
  if (request.nodes && request.size) throw UsageError{"--nodes and --size exclude each other"};
  return true;
}

std::string cacheSettings(View view, const MeshRequest& request) {
  return std::string("view=") + (view == View::Design ? "design" : "analysis") +
         " graded=" + (request.graded ? "1" : "0") + " seed=" + std::to_string(request.seed) +
         " iterations=" + std::to_string(request.iterations);
}

mesh::MeshOptions meshOptions(const MeshRequest& request, const views::AnalysisSettings& settings) {
  mesh::MeshOptions o;
  o.vtm.iterations = request.iterations;
  o.vtm.seed = request.seed;
  o.vtm.graded = request.graded;
  if (request.nodes) {
    o.vtm.nodes = *request.nodes;
  } else if (request.size) {
    o.size = request.size;
  } else if (settings.meshNodes) {
    o.vtm.nodes = static_cast<std::size_t>(std::llround(*settings.meshNodes));
  } else if (settings.meshSize) {
    o.size = settings.meshSize;
  }
  return o;
}

mesh::RemeshResult meshDesign(Evaluation& evaluation, const mesh::MeshOptions& options,
                              const MeshedDesign* previous, const mesh::ProgressFn& progress) {
  const kernel::Solid* design = viewShape(evaluation, View::Design);
  if (!design) {
    mesh::RemeshResult failed;
    failed.error = "the design of '" + evaluation.source->path + "' was not built";
    return failed;
  }
  if (previous)
    return mesh::remeshSolid(previous->model, previous->placement, previous->mesh, *design, evaluation.model,
                             evaluation.placement, options, progress);
  return mesh::fromScratch<mesh::RemeshResult>(
      mesh::meshSolid(*design, evaluation.model, evaluation.placement, options, progress));
}

MeshedDesign keepMesh(const Evaluation& evaluation, const mesh::RemeshResult& result) {
  return {evaluation.model, evaluation.placement, *result.mesh};
}

std::string meshSummary(const std::string& name, const mesh::MeshResult& r) {
  const mesh::TetMesh& tm = *r.mesh;
  const mesh::QualityReport& q = r.quality;
  std::ostringstream out;
  out.precision(4);
  out << name << ": " << tm.points.size() << " nodes, " << tm.tets.size() << " tets, " << tm.boundaryTriangles.size()
      << " boundary triangles in " << r.stats.seconds << " s\n";
  out << "volume " << q.volume << " (model " << r.stats.modelVolume << ", error "
      << 100 * (q.volume - r.stats.modelVolume) / r.stats.modelVolume << " %)\n";
  out << "quality q min " << q.qMin << ", 1st percentile " << q.qP1 << ", mean " << q.qMean << "; " << q.below01
      << " below 0.1; dihedral " << q.dihedralMin << " .. " << q.dihedralMax << " degrees\n";
  out << "stages:";
  for (const auto& s : r.stats.stages) out << " " << s.name << " " << s.seconds << " s;";
  out << "\n";
  return out.str();
}

std::string remeshSummary(const mesh::RemeshStats& s) {
  std::ostringstream out;
  out.precision(4);
  if (s.unchanged) {
    out << "remeshed: nothing changed, all " << s.reused << " nodes reused";
  } else if (s.full) {
    out << "meshed from scratch: " << s.whyFull << ", " << s.fresh << " new nodes";
  } else {
    out << "remeshed: " << s.reused << " nodes reused, " << s.moved << " moved, " << s.fresh << " new";
    if (s.spliced) out << ", " << s.keptTets << " elements kept";
  }
  out << " in " << s.seconds << " s\n";
  return out.str();
}

void drawProgress(const mesh::IterationStats& s) {
  std::fprintf(stderr, "\riteration %d: %zu nodes (%zu on the boundary, %zu splits), q min %.3f mean %.3f   ",
               s.iteration, s.nodes, s.boundaryNodes, s.splits, s.qMin, s.qMean);
  std::fflush(stderr);
}

}  // namespace featc::cli
