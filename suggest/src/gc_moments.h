#pragma once
// Internal: the GameController log's events as the rules read them (GcMoment), on its clock.

#include <vector>

#include "kicklab/log/gc_log.h"
#include "kicklab/suggest/evidence.h"

namespace kicklab::suggest::detail {

/// Goals, set plays, penalties and state changes, in time order; other entries are dropped.
std::vector<GcMoment> gcMoments(const std::vector<log::GcEvent>& events);

}  // namespace kicklab::suggest::detail
