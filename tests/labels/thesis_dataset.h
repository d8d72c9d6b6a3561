#pragma once
// A labeled data set with the counts of thesis Table 4.1 (DESIGN.md §6): 163 "new" (RC15) and
// 196 "old" (GO15) kicks, labeled with the default 15-label scheme by annotator "thesis".

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kicklab/db/database.h"
#include "kicklab/labels/scheme.h"

namespace kicklab::labels::test {

struct GroupCounts {
  std::string tag, event;
  int plus, zero, minus, oppOutAmongZero;                // S events by outcome
  int successDelocalized;                                // successful execution, robot delocalized
  int failedPushed, failedTechnical, failedDelocalized;  // delocalized among technical
};

inline const GroupCounts kThesisNew{"new", "RC15", 67, 15, 4, 1, 7, 33, 37, 6};
inline const GroupCounts kThesisOld{"old", "GO15", 88, 39, 4, 8, 22, 14, 29, 9};

/// Adds one game with the group's events and annotations; returns the number of events.
inline int addThesisGroup(db::Database& db, const GroupCounts& c, const std::string& annotator) {
  auto scheme = ensureLabelScheme(db, config::kDefaultLabelScheme);
  EXPECT_TRUE(scheme) << scheme.error();
  db::Game g;
  g.name = "thesis_" + c.event;
  g.half = 1;
  g.event = c.event;
  g.groupTag = c.tag;
  auto gid = db.upsertGame(g);
  EXPECT_TRUE(gid) << gid.error();
  db::RobotLog log;
  log.gameId = *gid;
  log.path = c.event + "/1_Nao0225/game.log";
  log.robotName = "Nao0225";
  log.playerNumber = 1;
  auto lid = db.upsertRobotLog(log);
  EXPECT_TRUE(lid) << lid.error();
  int frame = 0;
  auto add = [&](std::vector<std::string> labels, double x) {
    db::KickEvent e;
    e.robotLogId = *lid;
    e.beginFrame = frame += 100;
    e.endFrame = frame + 30;
    e.action = "kick_short";
    e.poseX = x;
    e.poseY = (frame % 500) / 100.0 - 2.5;
    auto eid = db.upsertKickEvent(e);
    EXPECT_TRUE(eid) << eid.error();
    auto s = db.putAnnotation({*eid, annotator, config::kDefaultLabelScheme}, labels, "");
    EXPECT_TRUE(s) << s.error();
  };
  for (int i = 0; i < c.plus; ++i) {
    add({"moved", "balldirection", i % 10 == 0 ? "oppgoal" : "ballToOppGoal"}, 2.0);
  }
  for (int i = 0; i < c.zero; ++i) {
    if (i < c.oppOutAmongZero) {
      add({"moved", "balldirection", "oppOut"}, 3.5);
    } else {
      add({"moved", "balldirection", "sideOut"}, 0.5);
    }
  }
  for (int i = 0; i < c.minus; ++i) add({"moved", "balldirection", "ballToOwnGoal"}, -2.0);
  for (int i = 0; i < c.successDelocalized; ++i) {
    add({"moved", "balldirection", "delocalized", "ballToOppGoal"}, 1.0);
  }
  for (int i = 0; i < c.failedPushed; ++i) add({"moved", "pushed"}, -0.5);
  for (int i = 0; i < c.failedTechnical; ++i) {
    if (i < c.failedDelocalized) {
      add({"nokick", "delocalized"}, -1.0);
    } else {
      add({i % 2 == 0 ? "nokick" : "fall"}, -1.5);
    }
  }
  return frame / 100;
}

}  // namespace kicklab::labels::test
