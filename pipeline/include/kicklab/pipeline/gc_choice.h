#pragma once
// Which of a game's GameController logs belongs to it (issue 25). A game folder may hold more
// than one: a GameController 3 log beside an unrelated text log, or the logs of two games. Each
// is paired with the robot logs: a robot's game-state changes (READY, SET, PLAYING, FINISHED)
// come from the GameController's packets, so the log of the game has a change of the same kind
// close to every one of them, at one offset per robot clock. The log with the most robot changes
// matched is used (a tie: the GameController 3 log, whose entries have milliseconds); none is
// used when no log matches at least kMinFit of them. With one log there is nothing to choose.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/media.h"
#include "kicklab/pipeline/sync_model.h"

namespace kicklab::pipeline {

/// The share of the robot logs' state changes a GameController log must match to be used.
inline constexpr double kMinGcFit = 0.6;
/// How far (s) a robot's state change may be from the GameController entry it matches, at the
/// robot's best offset: the entry's 1 s truncation (Java logs), the packet and operator lag.
inline constexpr double kGcFitTolerance = 2.0;

struct GcLogChoice {
  std::string storedPath;      ///< as stored; "" when none is used
  std::filesystem::path path;  ///< on this machine (read it with log::readGcLog)
  /// One line for the report when there was a choice ("game G: X fits the robot logs (18 of 20
  /// state changes); Y left out (2 of 20)") or none fits; "" with one log or none.
  std::string line;
  /// The logs left out because they are not found or cannot be read, one line each (as said
  /// through `report`): an input problem of the command.
  std::vector<std::string> problems;
};

/// The game's GameController log to use. Logs not found or unreadable are said through
/// `report` (with `what` after the line: "(no GameController anchors)") and left out.
/// `robotMoments` reads a robot log's moments; called only when there are two logs or more.
core::Result<GcLogChoice> chooseGcLog(
    db::Database& db, const db::Game& game, MediaLocator& media,
    const std::function<core::Result<std::vector<LogMoment>>(const db::RobotLog&)>& robotMoments,
    const std::function<void(const std::string&)>& report, const std::string& what);

}  // namespace kicklab::pipeline
