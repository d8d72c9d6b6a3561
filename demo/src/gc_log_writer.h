#pragma once
// Writes a GameController 3 log (YAML, one document per entry, DESIGN.md §4) of a simulated half.

#include <filesystem>
#include <string>

#include "kicklab/core/result.h"
#include "kicklab/core/sim/game.h"

namespace kicklab::demo {

struct GcLogClock {
  double startTime = 0.0;      ///< true time at which the GameController started (s)
  std::string wallClockStart;  ///< RFC 3339 wall clock at GameController start
};

/// Metadata first, then in the order the operator entered them: per state change an !action
/// (what the operator or referee did) and the resulting !gameState; goals as !action goal
/// {side}; each entered set play after an out as !action startSetPlay {side, setPlay}; each
/// entered pushing foul as !action penalize {side, player, call: foul} (GC3 starts the pushing
/// free kick from it). Timestamps {secs, nanos} since GC start.
core::Status writeGcLog(const std::filesystem::path& path, const core::sim::GameSimulator& game,
                        const GcLogClock& clock, const std::string& homeTeam,
                        const std::string& awayTeam);

}  // namespace kicklab::demo
