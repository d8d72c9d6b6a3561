// Issue 17 through the real binary: the whole session (import, labels, sync, run, suggest,
// report) on a PostgreSQL server database gives the same outputs as on a SQLite file;
// `replay db copy` server -> SQLite -> server keeps every row (dumps equal byte for byte) and
// the report from the copy equals the report from the server; bad input is one line, exit 1 or
// 2, nothing changed.

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "expect_one_line.h"
#include "run_replay.h"
#include "test_server_database.h"

namespace kicklab {
namespace {

using cli_test::expectOneLine;
namespace fs = std::filesystem;

std::string q(const std::string& s) {
  return "'" + s + "'";
}

class ServerCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("server-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  cli_test::Run run(const std::string& args) { return cli_test::replay(args, dir_ / "run"); }
  // import -> labels import (truth) -> sync -> run -> suggest on `db`; every step exit 0.
  void session(const std::string& db) {
    for (const char* game : {"GO15-demo-half1", "RC15-demo-half1"}) {
      const auto imported = run("import " + q((dir_ / "games" / game).string()) + " --db " + q(db) +
                                " -q --group " + (game[0] == 'G' ? "old" : "new"));
      ASSERT_EQ(imported.exitCode, 0) << imported.err;
      for (const auto& robot : fs::directory_iterator(dir_ / "games" / game / "game_logs")) {
        const auto labels = run(
            "labels import " + q((robot.path() / "labels-truth.json").string()) + " --db " + q(db));
        ASSERT_EQ(labels.exitCode, 0) << labels.err;
      }
    }
    for (const std::string step : {"sync --db ", "run --preset rc15 --db ", "suggest --db "}) {
      const auto r = run(step + q(db));
      ASSERT_EQ(r.exitCode, 0) << step << r.err;
    }
  }
  std::string report(const std::string& db, const std::string& name) {
    const auto out = dir_ / name;
    const auto r = run("report --db " + q(db) + " --format json --out " + q(out.string()));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return cli_test::slurp(out);
  }
  std::string dump(const std::string& db) {
    const auto r = run("db dump --db " + q(db));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return r.out;
  }
  fs::path dir_;
};

TEST_F(ServerCli, ASessionOnTheServerEqualsOneOnAFileAndCopiesLosslessly) {
  const auto demo = cli_test::demo("--minutes 1 --size 160x96", dir_ / "games", dir_ / "run");
  ASSERT_EQ(demo.exitCode, 0) << demo.err;
  kicklab::test::TestServerDatabase server, back;
  const std::string file = (dir_ / "k.db").string();
  session(server.uri());
  session(file);
  const std::string fromServer = report(server.uri(), "server.json");
  EXPECT_GT(fromServer.size(), 100u);
  EXPECT_EQ(fromServer, report(file, "file.json"));

  // Server -> SQLite -> another server database: every row kept, and the same report.
  const std::string copy = (dir_ / "copy.db").string();
  const auto toFile = run("db copy " + q(server.uri()) + " " + q(copy));
  ASSERT_EQ(toFile.exitCode, 0) << toFile.err;
  EXPECT_NE(toFile.out.find("rows of 14 tables"), std::string::npos) << toFile.out;
  const auto toServer = run("db copy " + q(copy) + " " + q(back.uri()));
  ASSERT_EQ(toServer.exitCode, 0) << toServer.err;
  const std::string original = dump(server.uri());
  EXPECT_GT(original.size(), 10000u);
  EXPECT_EQ(original, dump(copy));
  EXPECT_EQ(original, dump(back.uri()));
  EXPECT_EQ(fromServer, report(copy, "copy.json"));
  EXPECT_EQ(fromServer, report(back.uri(), "back.json"));

  // Copying onto a database that holds data changes nothing.
  const auto again = run("db copy " + q(copy) + " " + q(back.uri()));
  expectOneLine(again, 1, "already holds a KickLab database");
  EXPECT_EQ(original, dump(back.uri()));
  const auto ontoFile = run("db copy " + q(server.uri()) + " " + q(copy));
  expectOneLine(ontoFile, 1, "already exists");
  EXPECT_EQ(original, dump(copy));
}

TEST_F(ServerCli, BadServerInputIsOneLineAndChangesNothing) {
  kicklab::test::TestServerDatabase empty;
  // A command that only reads, or adds to a database, never initialises an empty one.
  for (const std::string cmd : {"report --db ", "sync --db ", "suggest --db ", "db dump --db "}) {
    expectOneLine(run(cmd + q(empty.uri())), 1, "not a KickLab database");
  }
  EXPECT_NE(empty.exec("SELECT 1 FROM games"), "");  // still no tables

  const auto secret = run("report --db 'postgresql://kicklab:hunter22@localhost/kicklab'");
  expectOneLine(secret, 1, "~/.pgpass");
  EXPECT_EQ(secret.err.find("hunter22"), std::string::npos) << secret.err;

  const auto away = run("report --db 'postgresql:///kicklab?host=/nonexistent-kicklab&user=x'");
  expectOneLine(away, 1, "connect");

  const auto same = run("db copy " + q(empty.uri()) + " " + q(empty.uri()));
  expectOneLine(same, 2, "the same database");

  // A failed copy into a new file leaves no file behind.
  const auto failed = run("db copy " + q(empty.uri()) + " " + q((dir_ / "new.db").string()));
  expectOneLine(failed, 1, "not a KickLab database");
  EXPECT_FALSE(fs::exists(dir_ / "new.db"));

  // Issue 26: libpq's own "WARNING: password file ..." never shows; KickLab names the file
  // when the connection fails.
  const fs::path home = dir_ / "home";
  fs::create_directories(home);
  std::ofstream(home / ".pgpass") << "*:*:*:*:secret\n";
  fs::permissions(home / ".pgpass", fs::perms::owner_read | fs::perms::owner_write |
                                        fs::perms::group_read | fs::perms::others_read);
  const std::string env = "HOME=" + q(home) + " PGPASSFILE=";
  const auto reached = cli_test::replay("report --db " + q(empty.uri()), dir_ / "run", env);
  expectOneLine(reached, 1, "not a KickLab database");
  EXPECT_EQ(reached.err.find("WARNING"), std::string::npos) << reached.err;
  const auto missed = cli_test::replay(
      "report --db 'postgresql:///kicklab?host=/nonexistent-kicklab&user=x'", dir_ / "run", env);
  expectOneLine(missed, 1,
                (home / ".pgpass").string() +
                    " has group or world access (chmod 0600 it), so it "
                    "was not used)");
  EXPECT_EQ(missed.err.find("WARNING"), std::string::npos) << missed.err;

  // Issue 26: a failed label import into an empty server database leaves it empty (it stayed
  // initialised, and a later copy into it was refused).
  std::ofstream(dir_ / "bad.csv") << "game\n";
  expectOneLine(run("labels import " + q(dir_ / "bad.csv") + " --db " + q(empty.uri())), 1,
                "bad.csv");
  EXPECT_NE(empty.exec("SELECT 1 FROM games"), "");  // no tables again
  EXPECT_NE(empty.exec("SELECT 1 FROM kicklab_schema"), "");
  std::ofstream(dir_ / "labels.json") << R"({"g-half1": [{"anna": {"intervals": [
      {"type": "kick_short", "begin": 10, "end": 20, "labels": {"basisLabels": ["noBall"]}}]}}]})";
  const std::string file = (dir_ / "k.db").string();
  const auto made = run("labels import " + q(dir_ / "labels.json") + " --db " + q(file));
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const auto copied = run("db copy " + q(file) + " " + q(empty.uri()));
  EXPECT_EQ(copied.exitCode, 0) << copied.err;
  EXPECT_EQ(dump(empty.uri()), dump(file));
}

}  // namespace
}  // namespace kicklab
