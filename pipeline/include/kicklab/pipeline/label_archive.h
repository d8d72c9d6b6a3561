#pragma once
// A label archive imported before its robot logs (labels/io.h: the labeling tool's merged
// labeledData.json of a game half that is not stored) keeps its events on stand-in robot logs
// of the game, path "labels-archive/<game>-<half>/<NN>", known by time, type, pose and ball.
// Once the game's robot logs are imported, each stand-in is joined to the imported log it
// belongs to, so that every kick is stored once, with its labels on the log's own event.

#include <cstdint>
#include <string>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::pipeline {

/// How far (ms) the labeling tool's time of an event may be from the log's first-frame
/// FrameInfo.time: one frame at 30 frames/s. Label import matches by the same rule.
inline constexpr double kToolTimeToleranceMs = 1000.0 / 30.0;

/// The path prefix of a label archive's stand-in robot logs.
inline constexpr const char* kLabelArchivePrefix = "labels-archive/";

/// Joins the game's stand-in logs to its imported robot logs: a stand-in whose labeled events
/// all name events of one imported log (same action; the first frame's FrameInfo.time within
/// 1/30 s, or, for an archive in frame numbers, the same first frame) gives them its
/// annotations (Database::moveAnnotations) and is removed (Database::removeRobotLog); one
/// without labels is removed once the game has an imported log. One line per stand-in: joined
/// and how many annotations moved, removed, or kept and why (no imported log fits; an
/// annotator labeled the same kick on both, and the two are kept apart).
core::Result<std::vector<std::string>> joinLabelArchive(db::Database& db, std::int64_t gameId);

}  // namespace kicklab::pipeline
