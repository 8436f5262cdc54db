// The structural problem of an evaluated script's analysis view, for the
// CalculiX hand-off (solve/): each feature's part, the materials, and the
// supports and loads on the regions of the entities they name.
#pragma once

#include "session/evaluation.hpp"
#include "solve/problem.hpp"

namespace featc::session {

// Of an evaluation whose analysis view is complete (no errors).
solve::Problem problemOf(const Evaluation& evaluation);

}  // namespace featc::session
