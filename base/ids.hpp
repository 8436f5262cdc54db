// Typed integer handles: cross-module references are ids, never pointers.
// Each module names its own (kernel::FeatureId, mesh::SubdomainId, ...).
#pragma once

#include <cstdint>

namespace featc {

template <class Tag>
struct Id {
  std::uint32_t v = UINT32_MAX;
  bool valid() const { return v != UINT32_MAX; }
  friend bool operator==(Id, Id) = default;
  friend auto operator<=>(Id, Id) = default;
};

}  // namespace featc
