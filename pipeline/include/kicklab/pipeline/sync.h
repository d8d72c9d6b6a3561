#pragma once
// `replay sync`: finds each robot log's clock mapping onto its game's video from automatic
// anchors (whistles in the video's audio, GameController events, the log's whistle percepts and
// game-state changes; "video starts at READY" last) or from manual sync points, and stores it.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/pipeline/sync_model.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::pipeline {

class MediaLocator;

/// The moments of a robot log that anchors are made of: frames whose WhistlePercept reports a
/// whistle (first frame of each run) and game.state changes ("state:<element>").
core::Result<std::vector<LogMoment>> readLogMoments(const std::filesystem::path& log);

/// Whistles in a video's audio track, as video moments (kind "whistle").
core::Result<std::vector<VideoMoment>> detectVideoWhistles(const std::filesystem::path& video);
/// Whistles in the audio of a video recorded as chapter files (in recording order), on the
/// recording's joined clock (video/recording.h); one file is the same as above.
core::Result<std::vector<VideoMoment>> detectVideoWhistles(
    const std::vector<std::filesystem::path>& chapters);

struct SyncOptions {
  std::string game;  ///< only this game (name); "" = all games
  double whistleLatency =
      0.067;  ///< s from a whistle's start to the robot's detection frame (2 cycles)
  /// s from a whistle to the operator's GameController entry (PLAYING, goal), on average
  double operatorDelay = 0.65;
  std::function<void(const std::string&)> report;  ///< progress and problems, one line each
  /// false: a log whose stored result is clearly better (a manual sync, or one resting on more
  /// video whistles or anchors, or with a far smaller residual) keeps it (RobotSync::kept).
  /// true: every new result is stored.
  bool replaceBetter = false;
  /// Where the video chapters, GameController logs and robot logs are found (`--media`,
  /// media.h); nullptr = at their stored paths. Not owned. One not found is reported like an
  /// unreadable one (a robot log: RobotSync::error).
  MediaLocator* media = nullptr;
};

struct RobotSync {
  std::int64_t robotLogId = 0;
  std::string gameName;
  std::string logPath;
  int playerNumber = 0;
  std::optional<SyncResult> result;  ///< empty when it failed; the stored one when kept
  std::string error;                 ///< why it failed, one line
  /// Not empty when the new result was not stored because the stored one is better: one line
  /// naming the log and both results' figures.
  std::string kept;
  /// Not empty when the game's GameController log could not be used (unreadable, or none of
  /// several fits): the one line said about it; the fit went on without it, an input problem.
  std::string gcProblem;
};

/// Synchronises every robot log of the selected games and stores each result in the database.
/// A log that cannot be synchronised is reported in its RobotSync and does not stop the others.
core::Result<std::vector<RobotSync>> syncGames(db::Database& db, const SyncOptions& options);

/// Largest log or video time of a manual sync point (s).
inline constexpr double kMaxPointSeconds = 1e6;

/// Why manual sync points cannot be used ("" when they can): a time that is not finite or not in
/// [0, kMaxPointSeconds], a point given twice, or two points that share a log time or a video
/// time (contradictory: no clock mapping passes through both). The line names the points.
std::string checkManualPoints(const std::vector<std::pair<double, double>>& points);

/// Manual sync points (log seconds, video seconds) for one robot log: one fixes the offset, two
/// or more also the drift. Stored with method "manual" (it replaces any stored result). Error
/// when the log id is not in the database or checkManualPoints() refuses the points; nothing is
/// stored then.
core::Result<SyncResult> syncManually(db::Database& db, std::int64_t robotLogId,
                                      const std::vector<std::pair<double, double>>& points);

/// The JSON of a sync result's anchors (kind, log_s, video_s, residual_ms, used, weight).
std::string anchorsToJson(const SyncResult& r);
/// The anchors back from that JSON (as stored in db::SyncResult::anchorsJson); an entry without
/// kind, log_s or video_s is skipped, text that is not a JSON array gives none.
std::vector<SyncAnchor> anchorsFromJson(const std::string& json);

}  // namespace kicklab::pipeline
