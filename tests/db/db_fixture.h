#pragma once
// Shared helpers for db tests: temporary database files and a small scheme/game/log/events set.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <string>

#include "kicklab/db/database.h"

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
