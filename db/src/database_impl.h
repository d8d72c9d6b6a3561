#pragma once
// Database::Impl: the connection, the prepared-statement cache and error formatting (internal).

#include <functional>
#include <map>
#include <string>

#include "kicklab/db/database.h"
#include "sqlite_handle.h"

namespace kicklab::db {

struct Database::Impl {
  detail::SqliteHandle conn;
  std::string path;
  std::function<std::int64_t()> nowMs;
  std::map<std::string, detail::StatementHandle, std::less<>> cache;
  int savepointCounter = 0;

  /// A cached prepared statement for `sql`; on failure an error naming `what`.
  Result<sqlite3_stmt*> prepare(const std::string& sql, const std::string& what);
  /// "db: PATH: WHAT: sqlite message".
  Error error(const std::string& what) const;
  Error error(const std::string& what, const std::string& cause) const;
  /// Runs a statement without results (DDL, PRAGMA, BEGIN...).
  Status run(const std::string& sql, const std::string& what);
  /// Appends an audit row (inside the caller's transaction).
  Status audit(const std::string& actor, const std::string& action, const std::string& entity,
               std::int64_t entityId, const std::string& detail);
  bool inTransaction() const { return sqlite3_get_autocommit(conn.get()) == 0; }
};

namespace detail {
/// Row readers shared by records.cpp and annotations.cpp; `c` is the first column.
Game readGameAt(const Query& q, int c);
RobotLog readRobotLogAt(const Query& q, int c);
KickEvent readKickEventAt(const Query& q, int c);
inline constexpr const char* kGameColumnsOf =
    "g.id, g.name, g.half, g.event, g.date, g.team_a, g.team_b, g.group_tag";
}  // namespace detail

}  // namespace kicklab::db
