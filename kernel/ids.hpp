// The kernel's typed handles (base/ids.hpp): features, parameters and
// constraints, by their index in the model.
#pragma once

#include "base/ids.hpp"

namespace featc::kernel {

using FeatureId = Id<struct FeatureTag>;
using ParamId = Id<struct ParamTag>;
using ConstraintId = Id<struct ConstraintTag>;

}  // namespace featc::kernel
