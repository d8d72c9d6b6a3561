#pragma once
// The SQLite backend of Database (internal to db/): one sqlite3 connection and its statement
// cache.

#include <sqlite3.h>

#include <map>
#include <memory>
#include <string>

#include "connection.h"

namespace kicklab::db::detail {

class SqliteConnection final : public Connection {
 public:
  /// Takes ownership of an open connection.
  explicit SqliteConnection(sqlite3* conn) : conn_(conn) {}
  ~SqliteConnection() override;

  Dialect dialect() const override { return Dialect::kSqlite; }
  Statement* prepare(const std::string& sql) override;
  bool run(const std::string& sql) override;
  bool inTransaction() const override { return sqlite3_get_autocommit(conn_) == 0; }
  std::int64_t changes() const override { return sqlite3_changes64(conn_); }
  std::string errorMessage() const override;
  std::string beginSql() const override { return "BEGIN IMMEDIATE"; }

  sqlite3* raw() const { return conn_; }

 private:
  sqlite3* conn_;
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> cache_;
};

}  // namespace kicklab::db::detail
