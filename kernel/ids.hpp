// Typed integer handles: cross-module references are ids, never pointers.
#pragma once

#include <cstdint>

namespace featc::kernel {

template <class Tag>
struct Id {
  std::uint32_t v = UINT32_MAX;
  bool valid() const { return v != UINT32_MAX; }
  friend bool operator==(Id, Id) = default;
  friend auto operator<=>(Id, Id) = default;
};

using FeatureId = Id<struct FeatureTag>;
using ParamId = Id<struct ParamTag>;
using ConstraintId = Id<struct ConstraintTag>;

}  // namespace featc::kernel
