#pragma once
// `replay import`: discovers a game folder's logs, videos and GameController logs (both layouts
// of DESIGN.md §3), indexes every robot log, extracts its kick events and stores it all in the
// database. Re-importing is idempotent (natural keys; labels are never touched).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::pipeline {

/// One game half found in a folder.
struct DiscoveredGame {
  std::string name;  ///< folder name, e.g. "RC15-demo-half1"; labeling-tool layout: "<game>"
  int half = 0;      ///< 1, 2 or 0 when the name does not tell
  std::vector<std::filesystem::path> robotLogs;  ///< game.log files
  /// Video files (.mp4 .mov .mkv .avi .mts .m2ts .ts); chapter files of one take are listed
  /// one by one here and stored as one video by importGames (video/chapters.h).
  std::vector<std::filesystem::path> videos;
  std::vector<std::filesystem::path> gcLogs;  ///< GameController logs (yaml, txt, log)
};

/// Finds games below `dir`: the log archive layout (<game>/game_logs/<robot>/game.log,
/// <game>/videos/*.mp4, <game>/gc_logs/*), where `dir` is one game or a folder of games, and the
/// older labeling-tool layout (log/<game>/<half>.mp4, log/<game>/<half>/<robotlog>/game.log).
/// Error when `dir` does not exist or holds no game.
core::Result<std::vector<DiscoveredGame>> discoverGames(const std::filesystem::path& dir);

/// How far the reading of a folder's files has come (ImportOptions::progress).
struct ImportProgress {
  int files = 0, totalFiles = 0;
  std::uint64_t bytes = 0, totalBytes = 0;
};

struct ImportOptions {
  std::string group;  ///< group tag for the games ("" keeps a stored tag)
  std::string event;  ///< competition name; "" = guessed from the game name (e.g. "RC15")
  /// Progress and problems, one line each (file and place named), e.g. to stderr; called on
  /// the calling thread, in the folder's order, whatever `threads` is. With `progress` set, the
  /// lines about stored games come once every file is read (they would break into a bar).
  std::function<void(const std::string&)> report;
  /// Files are read (indexed, analysed, checked, hashed) on this many threads; 0 = all cores.
  /// What is stored does not depend on it: the games are written in the folder's order (each
  /// once its files are read, while later ones are being read).
  int threads = 0;
  /// After each file read, from any reading thread (calls are serialised).
  std::function<void(const ImportProgress&)> progress;
};

struct ImportSummary {
  /// `videos` counts recordings: the chapter files of one camera take count once.
  int games = 0, robotLogs = 0, videos = 0, gcLogs = 0, events = 0, kicks = 0, skipped = 0;
  std::vector<std::string> problems;  ///< one line per unreadable file or damaged place
};

/// Imports every game below `dir`. Unreadable files are reported and skipped; the rest goes on.
core::Result<ImportSummary> importGames(const std::filesystem::path& dir, db::Database& db,
                                        const ImportOptions& options);

/// The player number and robot name from a log folder "<player>_<number>_<NaoXXXX>_<stamp>"
/// (or any folder name containing "_<number>_" and "Nao<digits>"); 0 / "" when absent.
void parseRobotFolder(const std::string& folder, int& number, std::string& robotName);

/// The content hash stored for a file: base::contentHash, every byte (32 hex digits; rows from
/// before issue 26 hold base::sampledFingerprint, 16 digits, and are still recognised).
core::Result<std::string> fileFingerprint(const std::filesystem::path& path);

}  // namespace kicklab::pipeline
