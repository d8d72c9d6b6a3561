#pragma once
// Internal to import: reading the files of a folder's games before (and while) they are stored
// (issue 28). Nothing here writes to the database.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kicklab/core/result.h"
#include "kicklab/db/records.h"
#include "kicklab/log/kick_events.h"
#include "kicklab/log/kick_rules.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/video/video_check.h"

namespace kicklab::pipeline::detail {

// What reading one robot log found, before anything is stored.
struct ReadLog {
  std::string error;                  ///< not empty: the log is skipped for this reason
  std::vector<std::string> problems;  ///< damaged places, one line each
  db::RobotLog record;                ///< all but gameId
  std::vector<log::KickEvent> events;
  std::size_t frames = 0;
};

// What reading one video file found: its check, and what identifies it on another machine.
struct ReadVideo {
  std::optional<core::Result<video::VideoCheck>> check;
  std::string error;  ///< size, mtime or hash could not be read
  std::int64_t sizeBytes = 0, mtimeNs = 0;
  std::string hash;
};

// What reading one GameController log found.
struct ReadGcLog {
  std::string error;
  std::int64_t sizeBytes = 0;
  std::string hash;
};

/// Reads every file of `games` on ImportOptions::threads worker threads, on a thread of its own,
/// while the caller stores the games in the folder's order: waitFor(g) returns once every file
/// of game g is read, so that storing overlaps reading. Files are handed out game by game in the
/// folder's order; within a game its robot logs (the largest first), then its videos (which wait
/// for the media module that importGames began loading), then its GameController logs. Each
/// result has its own slot: what is stored does not depend on which thread read what, or when.
/// ImportOptions::progress is called from the reading threads, one call at a time. Destroying
/// the reader stops handing out files and waits for those being read.
class FolderReader {
 public:
  FolderReader(const std::vector<DiscoveredGame>& games, const log::KickRules& rules,
               const ImportOptions& options);
  ~FolderReader();
  FolderReader(const FolderReader&) = delete;
  FolderReader& operator=(const FolderReader&) = delete;

  /// Waits until every file of game `g` has been read.
  void waitFor(std::size_t g);

  /// What reading them found; valid once waitFor(g) returned. The robot log's may be moved from.
  ReadLog& robotLog(std::size_t g, std::size_t i) { return logs_[g][i]; }
  const ReadVideo& video(std::size_t g, const std::string& path) const;
  const ReadGcLog& gcLog(std::size_t g, std::size_t i) const { return gcLogs_[g][i]; }

 private:
  struct Item {
    int kind;  // 0 robot log, 1 video, 2 GameController log
    std::size_t game, index;
    std::filesystem::path path;
    std::uint64_t bytes;
  };
  void read(const log::KickRules& rules, const ImportOptions& options);

  std::vector<Item> items_;
  std::vector<std::vector<ReadLog>> logs_;                // [game][log]
  std::vector<std::map<std::string, ReadVideo>> videos_;  // [game] by path
  std::vector<std::vector<ReadGcLog>> gcLogs_;            // [game][log]
  std::mutex mutex_;
  std::condition_variable readGame_;
  std::vector<std::size_t> left_;  // [game] files not yet read; guarded by mutex_
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace kicklab::pipeline::detail
