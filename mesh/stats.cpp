#include "mesh/stats.hpp"

namespace featc::mesh {

std::string_view toString(Stage stage) {
  switch (stage) {
    case Stage::Boundary: return "boundary";
    case Stage::Domain: return "domain";
    case Stage::Distribute: return "distribute";
    case Stage::Optimise: return "optimise";
    case Stage::Extract: return "extract";
    case Stage::Check: return "check";
    case Stage::Improve: return "improve";
    case Stage::Attributes: return "attributes";
    case Stage::Unchanged: return "unchanged";
    case Stage::Copy: return "copy";
    case Stage::Free: return "free";
    case Stage::Reuse: return "reuse";
    case Stage::Splice: return "splice";
  }
  return "stage";
}

}  // namespace featc::mesh
