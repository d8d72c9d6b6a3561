#pragma once
// GameController events on the video clock. The GameController log has its own clock; it is
// mapped onto the video by pairing its whistled events (PLAYING starts, goals) with whistles
// found in the video's audio (offset voting), or, without whistles, by "the video starts at
// READY".

#include <filesystem>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/replay/sync_model.h"

namespace kicklab::replay {

/// One GameController event on its own clock.
struct GcEvent {
  double time = 0.0;  ///< s since the GameController log's start
  std::string kind;   ///< "ready", "set", "playing", "finished", "initial", "standby", "goal"
};

/// Maps `events` onto the video clock as moments "gc:<kind>". `whistles` are the video's
/// whistle moments. Error when there is no GameController event at all.
core::Result<std::vector<VideoMoment>> mapGcEvents(const std::vector<GcEvent>& events,
                                                   const std::vector<VideoMoment>& whistles);

/// Reads a GameController log (GameController 3 YAML or the older text log) and maps it.
core::Result<std::vector<VideoMoment>> gameControllerMoments(
    const std::filesystem::path& gcLog, const std::vector<VideoMoment>& whistles);

}  // namespace kicklab::replay
