#pragma once
// Internal: the GameController log's events as the rules read them (GcMoment), on its clock.

#include <vector>

#include "kicklab/log/gc_log.h"
#include "kicklab/suggest/evidence.h"

namespace kicklab::suggest::detail {

/// Goals, set plays, penalties and state changes, in time order; other entries are dropped.
/// `resolution` (s) is the log's (log::gcLogResolution): an entry logged at t was made in
/// [t, t + resolution) (the Java program cuts to whole seconds), so its moment is the middle of
/// that, and its slack half of it plus kClockFitSlack; 0: the time as logged, no slack.
std::vector<GcMoment> gcMoments(const std::vector<log::GcEvent>& events, double resolution);

/// s: how far the robot clocks fitted to a log of whole seconds may be off the mean (the median
/// of a half's 5-15 state-change lags, each lag + truncation spread over 1.5 s).
inline constexpr double kClockFitSlack = 0.15;

}  // namespace kicklab::suggest::detail
