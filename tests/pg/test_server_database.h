#pragma once
// A fresh database on the suite's PostgreSQL server (tests/pg/pg_test_server.sh, started by
// ctest's pg_server fixture), created for one test and dropped at scope exit. Test binaries
// registered with kicklab_add_test(... POSTGRES) get the server's URI as KICKLAB_TEST_PG.

#include <string>

namespace kicklab::test {

class TestServerDatabase {
 public:
  /// Creates a new, empty database (unique per process and object); fails the test (FAIL) when
  /// the server is not reachable.
  TestServerDatabase();
  ~TestServerDatabase();
  TestServerDatabase(const TestServerDatabase&) = delete;
  TestServerDatabase& operator=(const TestServerDatabase&) = delete;

  /// postgresql:///NAME?host=...&user=kicklab
  const std::string& uri() const { return uri_; }
  const std::string& name() const { return name_; }

  /// Runs SQL on this database as the suite's superuser (or as `user`); the error message, or
  /// "" on success.
  std::string exec(const std::string& sql, const std::string& user = "kicklab") const;
  /// The URI of this database for another role.
  std::string uriAs(const std::string& user) const;

 private:
  std::string name_, uri_;
};

/// The URI of database `name` on the suite's server.
std::string testServerUri(const std::string& name);
/// The folder of the suite's server (its socket, data and log).
std::string testServerDir();

}  // namespace kicklab::test
