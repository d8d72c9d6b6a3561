#pragma once
// Finds a stored media file (a video chapter, a robot log, a GameController log) on this
// machine (issue 17): the database, shared by a team on one server, knows each file by its
// path on the machine that imported it, its size and its content hash (fileFingerprint);
// each machine keeps its own copy of the game folders under a media folder (`--media DIR`,
// the app's "media/dir" setting).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::db {
struct VideoChapter;
struct RobotLog;
struct GameFile;
}  // namespace kicklab::db

namespace kicklab::pipeline {

/// A media file as the database knows it.
struct MediaRef {
  std::string path;            ///< where it was imported (absolute, on the importing machine)
  std::int64_t sizeBytes = 0;  ///< 0 = unknown (stored before schema v7)
  std::string hash;            ///< fileFingerprint; "" = unknown
};

MediaRef mediaRef(const db::VideoChapter& chapter);
MediaRef mediaRef(const db::RobotLog& log);
MediaRef mediaRef(const db::GameFile& file);

/// Resolves MediaRefs to local files. Rules, in order:
///  1. the stored path, when it is a regular file of the stored size (when known) and hash
///     (when known);
///  2. with a media folder: the one file below it (recursively, symlinked folders followed)
///     of the stored size whose fingerprint is the stored hash; only files of that size are
///     hashed, each at most once per locator. With the size known but no hash (videos stored
///     before v7): a file of that size and the stored file name. With the size unknown (rows
///     stored before v7): rule 1 only;
///  3. else an error, one line naming the file, its size and where it looked.
/// The folder is listed once, at the first look-up that needs it. Not thread-safe: one locator
/// per thread (copies share nothing).
class MediaLocator {
 public:
  /// Stored paths only (no media folder).
  MediaLocator() = default;

  /// A locator that also looks below `dir`. Error (one line) when `dir` does not exist or is
  /// not a folder.
  static core::Result<MediaLocator> open(const std::filesystem::path& dir);

  /// The local file for `ref` (rules above).
  core::Result<std::string> locate(const MediaRef& ref);

  /// The media folder; empty when none.
  const std::filesystem::path& folder() const { return dir_; }

  /// Files hashed so far, stored paths included (to show that only size candidates are).
  int hashedFiles() const {
    std::set<std::filesystem::path> files;
    for (const auto& [key, same] : verdicts_) files.insert(key.first);
    return static_cast<int>(files.size());
  }

 private:
  /// Whether `file` holds what the stored `hash` says (base::sameContent), each pair read once.
  core::Result<bool> holds(const std::filesystem::path& file, const std::string& hash);
  void listFolder();

  std::filesystem::path dir_;
  bool listed_ = false;
  std::multimap<std::int64_t, std::filesystem::path> bySize_;  ///< files below dir_, by size
  std::map<std::pair<std::filesystem::path, std::string>, bool> verdicts_;  ///< holds() so far
};

}  // namespace kicklab::pipeline
