#pragma once
// Database::Impl: the backend connection, the statement cache and error formatting (internal).

#include <functional>
#include <memory>
#include <string>

#include "connection.h"
#include "kicklab/db/database.h"

namespace kicklab::db {

namespace detail {
class PgConnection;
}

struct Database::Impl {
  std::unique_ptr<detail::Connection> conn;
  detail::PgConnection* pg = nullptr;  ///< conn, when it is a PostgreSQL connection
  std::string path;                    ///< the file or the URI, as given (never a password)
  bool readOnly = false;
  std::function<std::int64_t()> nowMs;
  int savepointCounter = 0;
  std::int64_t dataVersion = -1;  ///< SQLite's PRAGMA data_version at the last othersChanged()

  /// A cached prepared statement for `sql`; on failure an error naming `what`.
  Result<detail::Statement*> prepare(const std::string& sql, const std::string& what);
  /// "db: PATH: WHAT: backend message".
  Error error(const std::string& what) const;
  Error error(const std::string& what, const std::string& cause) const;
  /// Runs a statement without parameters or results (DDL, PRAGMA, BEGIN...).
  Status run(const std::string& sql, const std::string& what);
  /// Appends an audit row (inside the caller's transaction).
  Status audit(const std::string& actor, const std::string& action, const std::string& entity,
               std::int64_t entityId, const std::string& detail);
  bool inTransaction() const { return conn->inTransaction(); }
  std::int64_t changes() const { return conn->changes(); }
  detail::Dialect dialect() const { return conn->dialect(); }
};

namespace detail {
/// Row readers shared by records.cpp and annotations.cpp; `c` is the first column.
Game readGameAt(const Query& q, int c);
RobotLog readRobotLogAt(const Query& q, int c);
KickEvent readKickEventAt(const Query& q, int c);
inline constexpr const char* kGameColumnsOf =
    "g.id, g.name, g.half, g.event, g.date, g.team_a, g.team_b, g.group_tag";

/// Opens the backend `path` names and checks it before anything is written; sets `version` to
/// the stored schema version (0 for a new, empty database) and `fresh` when it holds nothing.
Result<std::unique_ptr<Database::Impl>> openSqlite(const std::string& path,
                                                   const OpenOptions& options, int& version,
                                                   bool& fresh);
Result<std::unique_ptr<Database::Impl>> openPostgres(const std::string& uri,
                                                     const OpenOptions& options, int& version,
                                                     bool& fresh);
/// The stored schema version, read inside the migration transaction.
Result<int> storedVersion(Database::Impl& impl);
/// Records `version` (and, on SQLite, the application id) inside the migration transaction.
Status storeVersion(Database::Impl& impl, int version);
}  // namespace detail

}  // namespace kicklab::db
