#include "sqlite_connection.h"

#include <cstring>

namespace kicklab::db::detail {

namespace {

class SqliteStatement final : public Statement {
 public:
  explicit SqliteStatement(sqlite3_stmt* s) : s_(s) {}
  ~SqliteStatement() override { sqlite3_finalize(s_); }
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  void bindInt(int i, std::int64_t v) override { sqlite3_bind_int64(s_, i, v); }
  void bindDouble(int i, double v) override { sqlite3_bind_double(s_, i, v); }
  void bindText(int i, const std::string& v) override {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bindNull(int i) override { sqlite3_bind_null(s_, i); }
  int step() override {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return kRow;
    if (rc == SQLITE_DONE) return kDone;
    return kError;
  }
  void reset() override {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  bool isNull(int col) const override { return sqlite3_column_type(s_, col) == SQLITE_NULL; }
  std::int64_t i64(int col) const override { return sqlite3_column_int64(s_, col); }
  double f64(int col) const override { return sqlite3_column_double(s_, col); }
  std::string text(int col) const override {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, col));
    return p == nullptr ? std::string() : std::string(p, sqlite3_column_bytes(s_, col));
  }
  bool isInteger(int col) const override { return sqlite3_column_type(s_, col) == SQLITE_INTEGER; }
  bool isReal(int col) const override { return sqlite3_column_type(s_, col) == SQLITE_FLOAT; }

 private:
  sqlite3_stmt* s_;
};

}  // namespace

SqliteConnection::~SqliteConnection() {
  cache_.clear();  // finalise statements before closing the connection
  sqlite3_close_v2(conn_);
}

Statement* SqliteConnection::prepare(const std::string& sql) {
  if (auto it = cache_.find(sql); it != cache_.end()) return it->second.get();
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v3(conn_, sql.c_str(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  if (rc != SQLITE_OK || raw == nullptr) {
    sqlite3_finalize(raw);
    return nullptr;
  }
  auto [it, inserted] = cache_.emplace(sql, std::make_unique<SqliteStatement>(raw));
  return it->second.get();
}

bool SqliteConnection::run(const std::string& sql) {
  // Statements run once (DDL, PRAGMA) are prepared, stepped and finalised without caching.
  sqlite3_stmt* raw = nullptr;
  const int rc =
      sqlite3_prepare_v2(conn_, sql.c_str(), static_cast<int>(sql.size()), &raw, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(raw);
    return false;
  }
  if (raw == nullptr) return true;
  int step = SQLITE_ROW;
  while ((step = sqlite3_step(raw)) == SQLITE_ROW) {
  }
  sqlite3_finalize(raw);
  return step == SQLITE_DONE;
}

std::string SqliteConnection::errorMessage() const {
  std::string cause = sqlite3_errmsg(conn_);
  // An I/O error names the operating system's cause (no space left, file too large, ...).
  const int rc = sqlite3_extended_errcode(conn_);
  if ((rc & 0xff) == SQLITE_IOERR || (rc & 0xff) == SQLITE_FULL) {
    if (const int sys = sqlite3_system_errno(conn_); sys != 0) {
      cause += std::string(" (") + std::strerror(sys) + ")";
    }
  }
  return cause;
}

}  // namespace kicklab::db::detail
