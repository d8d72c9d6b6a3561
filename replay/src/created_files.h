#pragma once
// The files a database-creating command (import, labels import) would leave behind: a run
// that fails removes exactly what it created, never a database that existed before.

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "kicklab/db/database.h"

namespace kicklab::cli {

/// A database file that did not exist before this run, with its -wal/-shm/-journal companions.
/// When the database existed, nothing is listed (its -wal may belong to another process); a
/// server database (postgresql://) is never removed.
class CreatedFiles {
 public:
  explicit CreatedFiles(const std::string& db) {
    std::error_code ec;
    if (db == ":memory:" || db::isServerUri(db) ||
        std::filesystem::exists(std::filesystem::symlink_status(db, ec)))
      return;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) files_.emplace_back(db + suffix);
  }
  void remove() const {
    for (const auto& p : files_) {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  }

 private:
  std::vector<std::filesystem::path> files_;
};

}  // namespace kicklab::cli
