#pragma once
// What the views need from one robot log over time: the believed robot pose and ball per
// behavior frame, game-state bands, the whistles the robot heard and the first READY (for the
// "video starts at READY" rule).
// A LogTrack is an immutable value once loaded; share it between threads freely.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/geometry.h"
#include "kicklab/core/result.h"

namespace kicklab::app {

struct TrackSample {
  std::int64_t timeMs = 0;  ///< robot clock, ms
  core::Pose2D robot;       ///< believed pose (field, m, rad)
  bool ballKnown = false;
  core::Vec2 ball = core::Vec2::Zero();  ///< believed ball (field, m)
};

/// One interval of constant game state ("initial", "ready", "set", "playing", ...).
struct StateBand {
  std::int64_t beginMs = 0, endMs = 0;  ///< robot clock, ms
  std::string state;
};

struct LogTrack {
  std::vector<TrackSample> samples;      ///< in time order
  std::vector<StateBand> bands;          ///< in time order, not overlapping
  std::vector<std::int64_t> whistlesMs;  ///< robot clock, ms: each whistle the robot heard
  std::optional<std::int64_t> firstReadyMs;

  /// The last sample at or before `timeMs` (the first one before the log starts); nullptr when
  /// there are no samples.
  const TrackSample* at(std::int64_t timeMs) const;
};

/// Reads the log (one pass of logparsing's analyzeLog). Slow for big logs: call it off the GUI
/// thread. Errors: the file cannot be opened; decoding problems only drop frames.
core::Result<LogTrack> loadLogTrack(const std::filesystem::path& log);

}  // namespace kicklab::app
