#pragma once
// The PostgreSQL backend of Database (internal to db/): one libpq connection, its prepared
// statements, LISTEN/NOTIFY and reconnecting after the server went away. No libpq type appears
// here.
//
// Contracts
// - Credentials come only from libpq's own mechanisms (~/.pgpass, PGPASSFILE, service files,
//   the environment); a URI carrying a password is refused by connect(), without echoing it.
// - A statement that fails because the connection was lost, while no transaction was open,
//   is retried once on a fresh connection (the server restarted); inside a transaction the
//   error is returned (the transaction is gone) and the next top-level statement reconnects.

#include <cstdint>
#include <memory>
#include <string>

#include "connection.h"

struct pg_result;  // libpq's PGresult, opaque here

namespace kicklab::db::detail {

class PgConnection final : public Connection {
 public:
  /// Connects to `uri` (libpq URI syntax). readOnly: every transaction is READ ONLY.
  static Result<std::unique_ptr<PgConnection>> connect(const std::string& uri, bool readOnly);
  ~PgConnection() override;

  Dialect dialect() const override { return Dialect::kPostgres; }
  Statement* prepare(const std::string& sql) override;
  bool run(const std::string& sql) override;
  bool inTransaction() const override;
  std::int64_t changes() const override { return changes_; }
  std::string errorMessage() const override { return error_; }
  std::string beginSql() const override;

  /// LISTENs on `channel` (again after every reconnect).
  bool listen(const std::string& channel);
  /// The connection's socket, to wait for notifications; -1 when there is no connection.
  int socket() const;
  /// Reads what the server sent; the number of notifications that arrived (reconnecting counts
  /// as one, since changes may have been missed), or -1 on a lost connection that could not be
  /// re-established (see errorMessage()).
  int takeNotifications();

  struct State;

 private:
  explicit PgConnection(std::unique_ptr<State> state);
  bool open();
  /// Session settings and LISTENs of a new session.
  bool configure();
  /// PQreset; every prepared statement is prepared again on its next use.
  bool reconnect();
  /// Reconnects first when the connection was lost earlier.
  bool ensureConnected();
  /// Records the error of `result` (or of the connection).
  void fail(const ::pg_result* result);
  std::unique_ptr<State> s_;
  std::int64_t changes_ = 0;
  std::string error_;
  friend class PgStatement;
};

/// How `uri` is shown in messages: as given, or, when it carries a password (which connect()
/// refuses), rebuilt from its user, host, port and database name without it.
std::string displayUri(const std::string& uri);

/// `sql` with SQLite's `?N` and `?` placeholders written as PostgreSQL's `$N`; `params` is set
/// to the highest parameter number.
std::string toPostgresPlaceholders(const std::string& sql, int& params);

}  // namespace kicklab::db::detail
