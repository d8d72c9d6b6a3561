#pragma once
// The two storage backends behind Database (internal to db/): a connection runs SQL written in
// the portable subset both speak (numbered `?N` placeholders, ON CONFLICT ... DO UPDATE,
// RETURNING, IS DISTINCT FROM) through prepared statements. SQLite and libpq types stay in the
// backend files.
//
// Contracts
// - prepare() caches by SQL text; a cached statement is handed out again after Query resets it.
// - step() returns kRow while rows are left, then kDone; kError leaves the message in
//   Connection::errorMessage().
// - changes() is the number of rows the last data-changing statement inserted, updated or
//   deleted.

#include <cstdint>
#include <memory>
#include <string>

#include "kicklab/db/result.h"

namespace kicklab::db::detail {

enum class Dialect { kSqlite, kPostgres };

inline constexpr int kRow = 100;
inline constexpr int kDone = 101;
inline constexpr int kError = 1;

/// One prepared statement of a connection.
class Statement {
 public:
  virtual ~Statement() = default;
  virtual void bindInt(int index, std::int64_t value) = 0;
  virtual void bindDouble(int index, double value) = 0;
  virtual void bindText(int index, const std::string& value) = 0;
  virtual void bindNull(int index) = 0;
  /// kRow, kDone or kError.
  virtual int step() = 0;
  /// Forgets bindings and results so the statement can run again.
  virtual void reset() = 0;
  virtual bool isNull(int col) const = 0;
  virtual std::int64_t i64(int col) const = 0;
  virtual double f64(int col) const = 0;
  virtual std::string text(int col) const = 0;
  /// The column holds an integer or a real (false: text or null), as the backend stores it.
  virtual bool isInteger(int col) const = 0;
  virtual bool isReal(int col) const = 0;
};

/// A live connection to one database.
class Connection {
 public:
  virtual ~Connection() = default;
  virtual Dialect dialect() const = 0;
  /// A cached statement for `sql`; nullptr on failure (see errorMessage()).
  virtual Statement* prepare(const std::string& sql) = 0;
  /// Runs SQL without parameters or results (DDL, transaction control); false on failure.
  virtual bool run(const std::string& sql) = 0;
  virtual bool inTransaction() const = 0;
  virtual std::int64_t changes() const = 0;
  /// The backend's message for the last failure.
  virtual std::string errorMessage() const = 0;
  /// The SQL that starts a top-level write transaction; writers are serialised by it (SQLite's
  /// write lock; on PostgreSQL one advisory lock of the KickLab database).
  virtual std::string beginSql() const = 0;
};

/// One use of a cached statement: binds by 1-based index, steps, reads columns, and resets the
/// statement when it goes out of scope so the cache can hand it out again.
class Query {
 public:
  explicit Query(Statement* s) : s_(s) {}
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  ~Query() { s_->reset(); }

  Query& bind(int i, std::int64_t v) {
    s_->bindInt(i, v);
    return *this;
  }
  Query& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Query& bind(int i, double v) {
    s_->bindDouble(i, v);
    return *this;
  }
  Query& bind(int i, const std::string& v) {
    s_->bindText(i, v);
    return *this;
  }
  Query& bind(int i, const char* v) { return bind(i, std::string(v)); }
  Query& bindNull(int i) {
    s_->bindNull(i);
    return *this;
  }

  /// kRow, kDone or kError.
  int step() { return s_->step(); }

  std::int64_t i64(int col) const { return s_->i64(col); }
  int i32(int col) const { return static_cast<int>(s_->i64(col)); }
  double f64(int col) const { return s_->f64(col); }
  std::string text(int col) const { return s_->text(col); }
  bool isNull(int col) const { return s_->isNull(col); }
  bool isInteger(int col) const { return s_->isInteger(col); }
  bool isReal(int col) const { return s_->isReal(col); }

 private:
  Statement* s_;
};

}  // namespace kicklab::db::detail
