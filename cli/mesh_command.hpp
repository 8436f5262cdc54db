// `featc mesh FILE [--view design|analysis] [--nodes N | --size H]
//  [--iterations K] [--seed S] [--graded] -o OUT [--report OUT.svg] [--json]`:
// the VTM tet mesh of a script's design (docs/mesh.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace featc::cli {

// args excludes "mesh". Exit codes as runFeatc: 0 ok, 1 script or meshing
// error, 2 usage (including an analysis view with plates or beams).
int runMesh(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace featc::cli
