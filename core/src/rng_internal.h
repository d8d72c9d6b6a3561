#pragma once
// Bulk raw draws for the sample loops: one call per chunk instead of one per value (Rng::next()
// lives in rng.cpp and is not inlined across files).

#include <cstdint>

#include "kicklab/core/rng.h"

namespace kicklab::core::detail {

/// out[i] = rng.next() for i in [0, n): exactly the values n calls of next() would give.
void fillRaw(Rng& rng, std::uint64_t* out, int n);

}  // namespace kicklab::core::detail
