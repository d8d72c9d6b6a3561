#pragma once
// Shared helpers for db tests: temporary database files and a small scheme/game/log/events set.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "kicklab/db/database.h"
#include "test_server_database.h"

namespace kicklab::db::test {

/// A fresh temporary directory, removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "kicklab-db-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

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

inline LabelScheme smallScheme() {
  LabelScheme s;
  s.name = "test";
  s.description = "three labels";
  s.labels = {{"moved", LabelGroup::kSituation, "ball moved", "m", 1},
              {"delocalized", LabelGroup::kBasis, "robot delocalized", "d", 0},
              {"oppgoal", LabelGroup::kResult, "goal", "g", 2}};
  return s;
}

struct Seeded {
  std::int64_t game = 0, log = 0;
  std::vector<std::int64_t> events;
};

/// Stores the test scheme, one game, one robot log and `n` kick events.
inline Seeded seed(Database& db, int n = 3) {
  Seeded out;
  EXPECT_TRUE(db.upsertLabelScheme(smallScheme()));
  Game g;
  g.name = "2015-07-22_RC15_NaoDevils";
  g.half = 1;
  g.event = "RC15";
  g.groupTag = "new";
  auto gid = db.upsertGame(g);
  EXPECT_TRUE(gid) << gid.error();
  out.game = *gid;
  RobotLog r;
  r.gameId = out.game;
  r.path = "game_logs/1_93_Nao0225_150722-1201/game.log";
  r.playerNumber = 1;
  r.robotName = "Nao0225";
  auto lid = db.upsertRobotLog(r);
  EXPECT_TRUE(lid) << lid.error();
  out.log = *lid;
  for (int i = 0; i < n; ++i) {
    KickEvent e;
    e.robotLogId = out.log;
    e.beginFrame = 100 * (i + 1);
    e.endFrame = e.beginFrame + 20;
    e.beginMs = e.beginFrame * 33;
    e.endMs = e.endFrame * 33;
    e.action = "kick_short";
    e.poseX = 0.5 * i;
    auto eid = db.upsertKickEvent(e);
    EXPECT_TRUE(eid) << eid.error();
    out.events.push_back(*eid);
  }
  return out;
}

}  // namespace kicklab::db::test
