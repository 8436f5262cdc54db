// What `featc run` prints: the --json document (the machine interface that
// tests and tools rely on) and the human table.
#pragma once

#include <string>

#include "session/evaluation.hpp"

namespace featc::cli {

// How the analysis view shows a dimension (thesis 8.3): the adjusted value
// (900), the design value with its adjustments (920 -10 -10), or the design
// value alone (920).
enum class Values { Adjusted, Annotated, Design };

std::string jsonReport(const session::Evaluation& evaluation, session::View view);
std::string textReport(const session::Evaluation& evaluation, session::View view,
                       Values values = Values::Adjusted);
// A view's named faces (`featc run --faces`), one row each: its names, its
// area, centroid and outward normal, sorted by name; for the analysis view
// (its solids' faces) also its plates' named edges and its beams' end points.
// `only` keeps the rows one of whose names is that entity (`rail_l.top`, its
// parts `rail_l.top#k` included) or of that feature (`rail_l`).
std::string facesReport(const kernel::Solid& shape, session::View view, kernel::Units units,
                        const std::string& only = "");
// Whether one of `names` is entity `only` (or a part of it, `only#k`) or of
// feature `only`; every name is when `only` is empty.
bool selects(const std::vector<std::string>& names, const std::string& only);
// Every name in `shape` without its part number, sorted: what `--faces NAME` takes.
std::vector<std::string> entityNames(const kernel::Solid& shape);

}  // namespace featc::cli
