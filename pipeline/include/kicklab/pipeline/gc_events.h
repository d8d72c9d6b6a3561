#pragma once
// GameController events on the video clock. The GameController log has its own clock; it is
// mapped onto the video by pairing its whistled events (PLAYING starts, goals) with whistles
// found in the video's audio (offset voting), or, without whistles, by "the video starts at
// READY".

#include <filesystem>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/pipeline/sync_model.h"

namespace kicklab::pipeline {

/// One GameController event on its own clock.
struct GcEvent {
  double time = 0.0;  ///< s since the GameController log's start
  std::string kind;   ///< "ready", "set", "playing", "finished", "initial", "standby", "goal"
};

/// A GameController log placed on the video clock.
struct GcPlacement {
  /// Every event as "gc:<kind>" at the video time the operator entered it.
  std::vector<VideoMoment> moments;
  int whistlesPaired = 0;  ///< whistled events (PLAYING, goal, FINISHED) paired with a whistle
  /// s, 95 % bound of the GameController → video offset: 1.96 × the spread of the operator's
  /// reaction over the paired whistles (at least 0.2 s) / sqrt(n); 0.3 s for one whistle; 0
  /// when the placement rests on READY only.
  double uncertainty = 0.0;
  std::string basis;  ///< one line: what the placement rests on
  /// s: the log's time resolution. The Java GameController writes whole seconds, truncated
  /// (tests/logparsing/data/java-gc/FORMAT.md §2): an event is up to 1 s after its entry's time,
  /// so a robot's state change comes up to the packet interval plus 1 s after it. 0 for
  /// GameController 3 logs (nanoseconds).
  double resolution = 0.0;
  /// The GameController log's malformed entries or lines (skipped), one line each with its place.
  std::vector<std::string> problems;
};

/// The operator's mean reaction from a whistle to the click on PLAYING, goal or FINISHED (s).
inline constexpr double kDefaultOperatorDelay = 0.65;

/// Maps `events` onto the video clock. `whistles` are the video's whistle moments; a whistled
/// event is entered `operatorDelay` s (on average) after its whistle. Without two paired
/// whistles the video is taken to start at the first READY. Error when there is no
/// GameController event at all. `resolution`: the log's (log::gcLogResolution); an event
/// logged at t was entered in [t, t + resolution), on average half of it later, so each moment
/// is placed where its logged time (the cut-off second) falls on the video: up to `resolution`
/// before the entry (GcPlacement::resolution).
core::Result<GcPlacement> mapGcEvents(const std::vector<GcEvent>& events,
                                      const std::vector<VideoMoment>& whistles,
                                      double operatorDelay = kDefaultOperatorDelay,
                                      double resolution = 0.0);

/// Reads a GameController log (GameController 3 YAML or the older text log) and maps it.
core::Result<GcPlacement> gameControllerMoments(const std::filesystem::path& gcLog,
                                                const std::vector<VideoMoment>& whistles,
                                                double operatorDelay = kDefaultOperatorDelay);

}  // namespace kicklab::pipeline
