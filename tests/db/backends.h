#pragma once
// The two backends the db tests run on: a SQLite file in a temporary folder, or a fresh
// database on the suite's PostgreSQL server (tests/pg).

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>

#include "db_fixture.h"
#include "kicklab/db/database.h"
#include "test_server_database.h"

namespace kicklab::db::test {

/// The two backends every db test runs on.
enum class Backend { kSqlite, kPostgres };

inline void PrintTo(Backend b, std::ostream* os) {
  *os << (b == Backend::kSqlite ? "sqlite" : "postgres");
}

inline std::string backendName(const ::testing::TestParamInfo<Backend>& info) {
  return info.param == Backend::kSqlite ? "sqlite" : "postgres";
}

/// A new, empty database of one backend: a file in a temporary folder, or a fresh database on
/// the suite's PostgreSQL server; removed at scope exit.
class TestStore {
 public:
  explicit TestStore(Backend backend) {
    if (backend == Backend::kPostgres)
      server_ = std::make_unique<kicklab::test::TestServerDatabase>();
  }
  /// What Database::open takes: the file's path or the server database's URI.
  std::string spec() const { return server_ ? server_->uri() : dir_.file("k.db").string(); }
  bool isServer() const { return server_ != nullptr; }
  const kicklab::test::TestServerDatabase& server() const { return *server_; }
  const TempDir& dir() const { return dir_; }

 private:
  TempDir dir_;
  std::unique_ptr<kicklab::test::TestServerDatabase> server_;
};

/// Base of tests run on both backends (TEST_P, instantiated with both Backend values).
class OnBothBackends : public ::testing::TestWithParam<Backend> {
 protected:
  /// Opens the test's database with a deterministic clock (1000, 1001, ... ms).
  Database openStore(OpenOptions o = {}) {
    if (!o.nowMs) {
      std::int64_t clock = 1000;
      o.nowMs = [clock]() mutable { return clock++; };
    }
    auto db = Database::open(store_.spec(), o);
    EXPECT_TRUE(db) << db.error();
    return std::move(db).value();
  }
  TestStore store_{GetParam()};
};

}  // namespace kicklab::db::test
