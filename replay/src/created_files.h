#pragma once
// What a database-creating command (import, labels import, db copy) would leave behind: a run
// that fails removes exactly what it created, never a database that existed before.

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "kicklab/db/database.h"

namespace kicklab::cli {

/// A database file that did not exist before this run, with its -wal/-shm/-journal companions;
/// or a server database (postgresql://) that had no table before this run. When the database
/// existed, nothing is listed (its -wal may belong to another process); a server database is
/// never removed, only given back its empty schema (db::uninitialiseServer, which keeps it
/// initialised once anything but the initialisation is stored).
class CreatedFiles {
 public:
  explicit CreatedFiles(const std::string& db) {
    if (db == ":memory:") return;
    if (db::isServerUri(db)) {
      const auto empty = db::serverDatabaseIsEmpty(db);  // unreachable: the command says so
      if (empty && *empty) emptyServer_ = db;
      return;
    }
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(db, ec))) return;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) files_.emplace_back(db + suffix);
  }
  void remove() const {
    for (const auto& p : files_) {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
    if (!emptyServer_.empty()) (void)db::uninitialiseServer(emptyServer_);
  }

 private:
  std::vector<std::filesystem::path> files_;
  std::string emptyServer_;  ///< a server database that had no table before this run
};

}  // namespace kicklab::cli
