#pragma once
// What `replay inspect` shows about one game.log: frames, time span, gaps, representations,
// the behavior's agents and options, kick events and problems.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/log/behavior_definition.h"
#include "kicklab/log/kick_events.h"
#include "kicklab/log/kick_rules.h"
#include "kicklab/log/log_reader.h"

namespace kicklab::log {

struct RepresentationStats {
  std::string name;
  std::uint64_t count = 0;  ///< entries
  std::uint64_t bytes = 0;  ///< payload bytes
  std::uint32_t minSize = 0, maxSize = 0;
};

/// Consecutive frames whose frame numbers jump by more than the log's usual step.
struct FrameGap {
  std::uint32_t afterFrame = 0, beforeFrame = 0;
  std::uint32_t missingFrames = 0;         ///< (beforeFrame - afterFrame) / step - 1
  std::optional<std::int64_t> durationMs;  ///< FrameInfo time difference, when both decode
};

/// A change of the logged game.state (KickLab's element name, enum_names.h).
struct GameStateChange {
  std::uint32_t frame = 0;
  std::uint32_t timeMs = 0;  ///< robot clock
  std::string state;
};

struct LogSummary {
  std::string file;
  std::uint64_t fileSize = 0;
  std::uint64_t validBytes = 0;  ///< bytes covered by indexed frames
  std::size_t frameCount = 0;
  std::uint32_t firstFrame = 0, lastFrame = 0;
  std::optional<std::uint32_t> firstTimeMs, lastTimeMs;  ///< FrameInfo of first/last frame
  std::uint32_t frameStep = 1;                           ///< most common frame-number difference
  std::vector<FrameGap> gaps;
  std::vector<RepresentationStats> representations;  ///< in order of first appearance
  std::size_t behaviorFrames = 0;
  std::size_t behaviorCompletes = 0;    ///< BehaviorStateComplete entries
  std::vector<AgentDefinition> agents;  ///< of the last BehaviorStateComplete
  std::vector<OptionDefinition> options;
  std::vector<GameStateChange> gameStates;  ///< the first logged state, then every change
  std::vector<std::uint32_t> whistlesMs;    ///< heardWhistles(): robot clock, ms
  std::vector<KickEvent> events;
  std::vector<LogProblem> problems;
};

LogSummary summarizeLog(const LogReader& reader, const KickRules& rules);

/// Human-readable report; at most `maxGaps` gaps and every event.
std::string formatLogSummary(const LogSummary& summary, std::size_t maxGaps = 20);
/// The same as one JSON object (2-space indent), every gap included.
std::string logSummaryJson(const LogSummary& summary);

}  // namespace kicklab::log
