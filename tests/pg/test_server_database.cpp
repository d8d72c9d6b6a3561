#include "test_server_database.h"

#include <gtest/gtest.h>
#include <libpq-fe.h>
#include <unistd.h>

#include <atomic>

namespace kicklab::test {

namespace {

std::string run(const std::string& uri, const std::string& sql) {
  PGconn* conn = PQconnectdb(uri.c_str());
  std::string error;
  if (PQstatus(conn) != CONNECTION_OK) {
    error = PQerrorMessage(conn);
  } else {
    PGresult* r = PQexec(conn, sql.c_str());
    const ExecStatusType s = PQresultStatus(r);
    if (s != PGRES_COMMAND_OK && s != PGRES_TUPLES_OK) error = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(conn);
  return error;
}

}  // namespace

std::string testServerDir() {
  return KICKLAB_TEST_PG_DIR;
}

std::string testServerUri(const std::string& name) {
  return "postgresql:///" + name + "?host=" + testServerDir() + "&user=kicklab";
}

TestServerDatabase::TestServerDatabase() {
  static std::atomic<int> counter{0};
  name_ = "kl_" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
  uri_ = testServerUri(name_);
  const std::string error = run(KICKLAB_TEST_PG, "CREATE DATABASE " + name_);
  if (!error.empty()) ADD_FAILURE() << "cannot create test database " << name_ << ": " << error;
}

TestServerDatabase::~TestServerDatabase() {
  (void)run(KICKLAB_TEST_PG, "DROP DATABASE IF EXISTS " + name_ + " WITH (FORCE)");
}

std::string TestServerDatabase::exec(const std::string& sql, const std::string& user) const {
  return run(uriAs(user), sql);
}

std::string TestServerDatabase::uriAs(const std::string& user) const {
  return "postgresql:///" + name_ + "?host=" + testServerDir() + "&user=" + user;
}

}  // namespace kicklab::test
