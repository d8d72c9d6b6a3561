// Issue 25: logs the real Java GameController wrote (tests/logparsing/data/java-gc: tags
// RoboCup2015 and RoboCup2022, built from source and driven through their own buttons; README.md
// there lists every press), read as the program meant them: colours mapped to teams, penalties,
// set plays and undos.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "kicklab/log/gc_log.h"

namespace kicklab::log {
namespace {

const std::filesystem::path kJavaGc = std::filesystem::path(KICKLAB_TEST_DATA_DIR) / "java-gc";

GcLog read(const std::string& name) {
  auto log = readGcLog(kJavaGc / name);
  EXPECT_TRUE(log.ok()) << (log ? "" : log.error());
  return log ? *log : GcLog{};
}

std::vector<const GcEvent*> ofKind(const std::vector<GcEvent>& events, GcEventKind kind) {
  std::vector<const GcEvent*> out;
  for (const GcEvent& e : events)
    if (e.kind == kind) out.push_back(&e);
  return out;
}

bool hasDetail(const std::vector<GcEvent>& events, const std::string& detail) {
  return std::any_of(events.begin(), events.end(),
                     [&](const GcEvent& e) { return e.detail == detail; });
}

TEST(JavaGcFixture, RoboCup2015MapsColoursPenaltiesOutsAndUndos) {
  const GcLog log = read("RoboCup2015-full.txt");
  EXPECT_EQ(log.format, GcLogFormat::JavaText);
  EXPECT_TRUE(log.problems.empty()) << log.problems.front();
  ASSERT_EQ(log.teams.size(), 2u);
  EXPECT_EQ(log.teams[0].name, "Berlin United");
  EXPECT_EQ(log.teams[0].colour, "Red");
  EXPECT_EQ(log.teams[0].side, "home");
  EXPECT_EQ(log.teams[1].name, "Nao-Team HTWK");
  EXPECT_EQ(log.teams[1].side, "away");
  // The header is no event; the first is Ready, 28 s after Start; no Initial line was written.
  ASSERT_FALSE(log.events.empty());
  EXPECT_EQ(log.events.front().state, "READY");
  EXPECT_DOUBLE_EQ(log.events.front().time, 28.0);
  EXPECT_EQ(log.events.front().line, 6u);

  const auto penalties = ofKind(log.events, GcEventKind::Penalty);
  ASSERT_FALSE(penalties.empty());
  const GcEvent& push = *penalties[1];
  EXPECT_EQ(push.detail, "Player Pushing Red 3");
  EXPECT_EQ(push.call, "pushing");
  EXPECT_EQ(push.side, "home");
  EXPECT_EQ(push.colour, "Red");
  EXPECT_EQ(push.player, 3);
  EXPECT_DOUBLE_EQ(push.time, 43.0);
  std::vector<std::string> calls;
  for (const GcEvent* p : penalties) calls.push_back(p->call);
  for (const char* c : {"leavingTheField", "pushing", "fallenInactive", "illegalDefender",
                        "kickoffGoal", "illegalBallContact", "requestForPickUp", "coachMotion"})
    EXPECT_NE(std::find(calls.begin(), calls.end(), c), calls.end()) << c;
  const auto coach = std::find_if(penalties.begin(), penalties.end(),
                                  [](const GcEvent* p) { return p->call == "coachMotion"; });
  EXPECT_EQ((*coach)->player, 0);
  EXPECT_EQ((*coach)->side, "home");

  // "Out by Blue": Blue played it out, so home gets the ball.
  const auto outs = ofKind(log.events, GcEventKind::SetPlay);
  ASSERT_EQ(outs.size(), 1u) << "Out by Red was undone";
  EXPECT_EQ(outs[0]->setPlay, "out");
  EXPECT_EQ(outs[0]->detail, "Out by Blue");
  EXPECT_EQ(outs[0]->colour, "Red");
  EXPECT_EQ(outs[0]->side, "home");

  const auto goals = ofKind(log.events, GcEventKind::Goal);
  ASSERT_EQ(goals.size(), 4u);
  EXPECT_EQ(goals[0]->side, "home");
  EXPECT_EQ(goals[0]->detail, "red");
  EXPECT_EQ(goals[1]->side, "away");

  // Undo 1 States to Entering Player Red 6: the stuck-game kickoff and its Ready (one state).
  // Undo 2 States to Playing: Player Pushing Blue 1 and Out by Red.
  std::vector<std::string> undone;
  for (const GcEvent& e : log.undone) undone.push_back(e.detail);
  EXPECT_EQ(undone, (std::vector<std::string>{"Global Game Stuck, Kickoff Blue", "Ready",
                                              "Out by Red", "Player Pushing Blue 1"}));
  EXPECT_FALSE(hasDetail(log.events, "Out by Red"));
  EXPECT_FALSE(hasDetail(log.events, "Player Pushing Blue 1"));
  EXPECT_TRUE(hasDetail(log.events, "Global Game Stuck, Kickoff Red"));
  EXPECT_FALSE(hasDetail(log.events, "Undo 2 States to Playing"));
}

TEST(JavaGcFixture, RoboCup2022SetPlaysFoulsAndTheirSides) {
  const GcLog log = read("RoboCup2022-full.txt");
  EXPECT_TRUE(log.problems.empty()) << log.problems.front();
  ASSERT_EQ(log.teams.size(), 2u);
  EXPECT_EQ(log.teams[0].colour, "Black");
  EXPECT_EQ(log.teams[1].name, "HTWK Robots");
  EXPECT_FALSE(hasDetail(log.events, "GC2 1.6"));
  EXPECT_FALSE(hasDetail(log.events, "Listening on address /192.0.2.2"));

  std::vector<std::string> setPlays;
  for (const GcEvent* s : ofKind(log.events, GcEventKind::SetPlay))
    setPlays.push_back(s->setPlay + " " + s->side);
  EXPECT_EQ(setPlays, (std::vector<std::string>{"kickIn away", "goalKick home", "cornerKick away",
                                                "pushingFreeKick home", "penaltyKick away",
                                                "kickIn home", "goalKick away"}));
  // The Foul button: Blue 2 pushed (a penalty of away), Black (home) gets the free kick.
  const auto penalties = ofKind(log.events, GcEventKind::Penalty);
  const auto foul = std::find_if(penalties.begin(), penalties.end(), [](const GcEvent* p) {
    return p->detail == "Player Pushing Blue 2";
  });
  ASSERT_NE(foul, penalties.end());
  EXPECT_EQ((*foul)->side, "away");
  EXPECT_EQ((*foul)->call, "pushing");
  for (const char* c : {"leavingTheField", "illegalPosition", "motionInSet", "fallenInactive",
                        "illegalBallContact", "requestForPickUp", "localGameStuck"})
    EXPECT_TRUE(std::any_of(penalties.begin(), penalties.end(), [&](const GcEvent* p) {
      return p->call == c;
    })) << c;
  // Undo 1 States to Playing took back Player Pushing Blue 1.
  ASSERT_EQ(log.undone.size(), 1u);
  EXPECT_EQ(log.undone[0].detail, "Player Pushing Blue 1");
  EXPECT_EQ(log.undone[0].line, 48u);
  const auto goals = ofKind(log.events, GcEventKind::Goal);
  ASSERT_EQ(goals.size(), 3u);
  EXPECT_EQ(goals[1]->side, "away");  // the penalty kick's goal
}

TEST(JavaGcFixture, APlayoffGivesMotionInSet) {
  const GcLog log = read("RoboCup2015-playoff-motion-in-set.txt");
  EXPECT_TRUE(log.problems.empty()) << log.problems.front();
  const auto penalties = ofKind(log.events, GcEventKind::Penalty);
  EXPECT_TRUE(std::any_of(penalties.begin(), penalties.end(),
                          [](const GcEvent* p) { return p->call == "motionInSet"; }));
}

// Undo lines that do not fit what came before are reported, one line each, and still applied.
TEST(JavaGcLog, AnUndoThatDoesNotFitIsReported) {
  const char* text =
      "2015.7.22-14.00.00: A (Red) vs B (Blue)\n"
      "2015.7.22-14.00.10: Ready\n"
      "2015.7.22-14.00.20: Set\n"
      "2015.7.22-14.00.21: Undo 1 States to Playing\n"
      "2015.7.22-14.00.22: Undo 5 States to Ready\n"
      "2015.7.22-14.00.23: Undo many States to Ready\n"
      "2015.7.22-14.00.24: Goal for Pink\n"
      "2015.7.22-14.00.25: Player Pushing Red x\n";
  const auto log = parseJavaGcLog(text, "gc.txt");
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(log->problems.size(), 5u);
  EXPECT_EQ(log->problems[0],
            "gc.txt: line 4: 'Undo 1 States to Playing': the state before is 'Ready'; undone all "
            "the same");
  EXPECT_EQ(log->problems[1],
            "gc.txt: line 5: 'Undo 5 States to Ready': only 1 state(s) before it can be undone; "
            "those are");
  EXPECT_EQ(log->problems[2],
            "gc.txt: line 6: 'Undo many States to Ready': not 'Undo <N> States to <message>'; "
            "ignored");
  EXPECT_EQ(log->problems[3], "gc.txt: line 7: 'Goal for Pink': expected a team colour at the end");
  EXPECT_EQ(log->problems[4],
            "gc.txt: line 8: 'Player Pushing Red x': expected a team colour and a player number at "
            "the end");
  ASSERT_EQ(log->events.size(), 2u);
  EXPECT_EQ(log->events[0].kind, GcEventKind::Action);  // no colour the header names
  EXPECT_EQ(log->undone.size(), 2u);
}

}  // namespace
}  // namespace kicklab::log
