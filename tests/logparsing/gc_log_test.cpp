// GameController log readers on hand-written fixture texts.

#include "kicklab/log/gc_log.h"

#include <gtest/gtest.h>

#include <fstream>

namespace kicklab::log {
namespace {

// The layout GameController 3 writes: one sequence item per entry, appended.
const char* kGc3Sequence = R"(- timestamp:
    secs: 0
    nanos: 0
  entry: !metadata
    creator: GameController
    version: 1
    timestamp: 2023-07-06T08:12:30.5Z
    params:
      game:
        teams:
          home:
            number: 5
- timestamp:
    secs: 2
    nanos: 250000000
  entry: !gameState
    sides: homeDefendsLeftGoal
    phase: firstHalf
    state: initial
    setPlay: noSetPlay
- timestamp:
    secs: 10
    nanos: 0
  entry: !action
    source: user
    action:
      type: waitForReady
      args: null
- timestamp:
    secs: 10
    nanos: 0
  entry: !gameState
    state: ready
    teams:
      home:
        score: 0
- timestamp:
    secs: 11
    nanos: 0
  entry: !statusMessage
    host: 10.0.5.13
    data: AAEC
- timestamp:
    secs: 12
    nanos: 0
  entry: !gameState
    state: ready
- timestamp:
    secs: 55
    nanos: 0
  entry: !gameState
    state: set
- timestamp:
    secs: 60
    nanos: 500000000
  entry: !action
    source: user
    action:
      type: freeSetPlay
      args: null
- timestamp:
    secs: 60
    nanos: 500000000
  entry: !gameState
    state: playing
- timestamp:
    secs: 61
    nanos: 0
  entry: !someFutureEntry
    whatever: 1
- timestamp:
    secs: 200
    nanos: 0
  entry: !action
    source: user
    action:
      type: goal
      args:
        side: away
- timestamp:
    secs: 201
    nanos: 0
  entry: !gameState
    state: standby
- timestamp: {secs: 300, nanos: 0}
  entry: end
- timestamp:
    secs: 301
  entry: !gameState
    state: [unclosed
)";

// Issue 16: set plays, penalties and goals with their sides, written as GameController3 (commit
// 36353e451) serializes them: VAction tagged {type, args} (action.rs), StartSetPlay {side:
// Option<Side>, setPlay} (start_set_play.rs), Penalize {side, player: Option<PlayerNumber>,
// call} (penalize.rs), Goal {side} (goal.rs), camelCase names (types.rs).
const char* kGc3SetPlays = R"(- timestamp: {secs: 0, nanos: 0}
  entry: !metadata
    creator: GameController
    version: 1
    timestamp: 2023-07-06T08:12:30Z
- timestamp: {secs: 5, nanos: 0}
  entry: !action
    source: user
    action:
      type: startSetPlay
      args:
        side: home
        setPlay: kickOff
- timestamp: {secs: 80, nanos: 250000000}
  entry: !action
    source: user
    action:
      type: startSetPlay
      args:
        side: away
        setPlay: kickIn
- timestamp: {secs: 80, nanos: 250000000}
  entry: !gameState
    state: playing
    setPlay: kickIn
    kickingSide: away
- timestamp: {secs: 95, nanos: 0}
  entry: !action
    source: user
    action:
      type: startSetPlay
      args:
        side: home
        setPlay: cornerKick
- timestamp: {secs: 120, nanos: 0}
  entry: !action
    source: user
    action:
      type: penalize
      args:
        side: away
        player: 3
        call: foul
- timestamp: {secs: 130, nanos: 0}
  entry: !action
    source: user
    action:
      type: penalize
      args:
        side: home
        player: 5
        call: pushing
- timestamp: {secs: 140, nanos: 0}
  entry: !action
    source: user
    action:
      type: penalize
      args:
        side: home
        player: null
        call: motionInStandby
- timestamp: {secs: 150, nanos: 0}
  entry: !action
    source: user
    action:
      type: startSetPlay
      args:
        side: null
        setPlay: goalKick
- timestamp: {secs: 160, nanos: 0}
  entry: !action
    source: user
    action:
      type: goal
      args:
        side: home
- timestamp: {secs: 170, nanos: 0}
  entry: !action
    source: user
    action:
      type: penalize
      args:
        side: away
        player: 42
        call: pushing
- timestamp: {secs: 171, nanos: 0}
  entry: !action
    source: user
    action:
      type: startSetPlay
      args:
        side: away
)";

TEST(Gc3Log, SetPlaysPenaltiesAndGoalsCarryTheirSides) {
  const auto log = parseGc3Log(kGc3SetPlays, "gc.yaml");
  ASSERT_TRUE(log.ok()) << log.error();
  struct Expected {
    double time;
    GcEventKind kind;
    std::string side, setPlay;
    int player;
    std::string call;
  };
  const std::vector<Expected> expected = {
      {5.0, GcEventKind::SetPlay, "home", "kickOff", 0, ""},
      {80.25, GcEventKind::SetPlay, "away", "kickIn", 0, ""},
      {80.25, GcEventKind::StateChange, "", "", 0, ""},
      {95.0, GcEventKind::SetPlay, "home", "cornerKick", 0, ""},
      {120.0, GcEventKind::Penalty, "away", "", 3, "foul"},
      // A foul starts the pushing free kick for the fouled team (penalize.rs).
      {120.0, GcEventKind::SetPlay, "home", "pushingFreeKick", 0, ""},
      {130.0, GcEventKind::Penalty, "home", "", 5, "pushing"},          // no set play
      {140.0, GcEventKind::Penalty, "home", "", 0, "motionInStandby"},  // the whole team
      {150.0, GcEventKind::SetPlay, "", "goalKick", 0, ""},
      {160.0, GcEventKind::Goal, "home", "", 0, ""},
  };
  ASSERT_EQ(log->events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const GcEvent& e = log->events[i];
    EXPECT_DOUBLE_EQ(e.time, expected[i].time) << i;
    EXPECT_EQ(e.kind, expected[i].kind) << i;
    EXPECT_EQ(e.side, expected[i].side) << i;
    EXPECT_EQ(e.setPlay, expected[i].setPlay) << i;
    EXPECT_EQ(e.player, expected[i].player) << i;
    EXPECT_EQ(e.call, expected[i].call) << i;
  }
  EXPECT_EQ(log->events[9].detail, "home");  // a goal's detail stays its side
  EXPECT_EQ(gcEventKindName(GcEventKind::SetPlay), "set play");
  EXPECT_EQ(gcEventKindName(GcEventKind::Penalty), "penalty");
  // Player 42 and a set play without its type are reported with their lines and skipped.
  ASSERT_EQ(log->problems.size(), 2u);
  EXPECT_NE(log->problems[0].find("player 42 is not 1..20"), std::string::npos) << log->problems[0];
  EXPECT_EQ(log->problems[0].rfind("gc.yaml: line 77: ", 0), 0u) << log->problems[0];
  EXPECT_NE(log->problems[1].find("startSetPlay without setPlay"), std::string::npos)
      << log->problems[1];
}

TEST(Gc3Log, SequenceLayoutGivesTimedEvents) {
  const auto log = parseGc3Log(kGc3Sequence, "gc.yaml");
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_TRUE(log->startWallClock);
  // 2023-07-06T08:12:30.5Z
  EXPECT_DOUBLE_EQ(*log->startWallClock, 1688631150.5);
  struct Expected {
    double time;
    GcEventKind kind;
    std::string state, detail;
  };
  const std::vector<Expected> expected = {
      {2.25, GcEventKind::StateChange, "INITIAL", ""},
      {10.0, GcEventKind::Action, "", "waitForReady"},
      {10.0, GcEventKind::StateChange, "READY", ""},
      {55.0, GcEventKind::StateChange, "SET", ""},
      {60.5, GcEventKind::Whistle, "", "freeSetPlay"},
      {60.5, GcEventKind::StateChange, "PLAYING", ""},
      {200.0, GcEventKind::Goal, "", "away"},
      {201.0, GcEventKind::StateChange, "STANDBY", ""},
  };
  ASSERT_EQ(log->events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const GcEvent& e = log->events[i];
    EXPECT_DOUBLE_EQ(e.time, expected[i].time) << i;
    EXPECT_EQ(e.kind, expected[i].kind) << i;
    EXPECT_EQ(e.state, expected[i].state) << i;
    EXPECT_EQ(e.detail, expected[i].detail) << i;
    ASSERT_TRUE(e.wallClock) << i;
    EXPECT_DOUBLE_EQ(*e.wallClock, 1688631150.5 + expected[i].time) << i;
  }
  // The cut-off last entry is reported with its line, everything before it is kept.
  ASSERT_EQ(log->problems.size(), 1u);
  EXPECT_EQ(log->problems[0].rfind("gc.yaml: line ", 0), 0u) << log->problems[0];
  EXPECT_NE(log->problems[0].find("cannot parse entry"), std::string::npos) << log->problems[0];
}

TEST(Gc3Log, DocumentLayoutAndEventsBeforeMetadata) {
  const char* text = R"(---
timestamp:
  secs: 1
  nanos: 0
entry: !gameState
  state: initial
---
timestamp:
  secs: 3
  nanos: 0
entry: !metadata
  timestamp: 2024-07-16T10:00:00+02:00
---
timestamp:
  secs: 4
  nanos: 500000000
entry: !action
  source: user
  action:
    type: goal
    args:
      side: home
---
entry: !gameState
  state: ready
)";
  const auto log = parseGc3Log(text, "doc.yaml");
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->events.size(), 2u);
  // 2024-07-16T08:00:00Z at t = 3 s.
  EXPECT_DOUBLE_EQ(*log->startWallClock, 1721116800.0 - 3.0);
  EXPECT_DOUBLE_EQ(*log->events[0].wallClock, 1721116800.0 - 2.0);
  EXPECT_EQ(log->events[1].kind, GcEventKind::Goal);
  EXPECT_EQ(log->events[1].detail, "home");
  EXPECT_DOUBLE_EQ(log->events[1].time, 4.5);
  ASSERT_EQ(log->problems.size(), 1u);
  EXPECT_EQ(log->problems[0], "doc.yaml: line 24: entry without timestamp {secs, nanos}");
}

TEST(Gc3Log, TextWithoutEntriesIsAnError) {
  EXPECT_EQ(parseGc3Log("just: a map\n", "x.yaml").error(),
            "x.yaml: line 1: not a GameController 3 entry (no 'entry') (no GameController 3 entry "
            "read)");
  EXPECT_EQ(parseGc3Log("\n\n", "blank.yaml").error(),
            "blank.yaml: no GameController 3 entry found");
  EXPECT_FALSE(parseGc3Log("", "empty.yaml").ok());
  EXPECT_FALSE(parseGc3Log("\x01\x02: [\n", "bin.yaml").ok());
}

TEST(JavaGcLog, LinesGiveTimedEvents) {
  const char* text =
      "2015.7.22-14.03.51: Initial\n"
      "2015.7.22-14.04.00: Ready\n"
      "garbage line\n"
      "2015.7.22-14.04.45: Set\n"
      "2015.7.22-14.04.50: Playing\n"
      "2015.7.22-14.06.02: Goal for Blue\n"
      "2015.7.22-14.06.03: Ready\n"
      "2015.7.22-14.06.30: Player Pushing Red 3\n"
      "2015.7.22-24.00.10: Finished\n"
      "2015.13.22-14.00.00: Set\n";
  const auto log = parseJavaGcLog(text, "gc.txt");
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->format, GcLogFormat::JavaText);
  ASSERT_EQ(log->events.size(), 8u);
  const double start = 1437573831.0;  // 2015-07-22 14:03:51 (unzoned)
  EXPECT_DOUBLE_EQ(*log->startWallClock, start);
  EXPECT_EQ(log->events[0].state, "INITIAL");
  EXPECT_DOUBLE_EQ(log->events[1].time, 9.0);
  EXPECT_EQ(log->events[1].state, "READY");
  EXPECT_EQ(log->events[3].kind, GcEventKind::StateChange);
  EXPECT_EQ(log->events[3].state, "PLAYING");
  EXPECT_DOUBLE_EQ(log->events[3].time, 59.0);
  EXPECT_EQ(log->events[4].kind, GcEventKind::Goal);
  EXPECT_EQ(log->events[4].detail, "blue");
  EXPECT_DOUBLE_EQ(*log->events[4].wallClock, start + 131.0);
  EXPECT_EQ(log->events[6].kind, GcEventKind::Penalty);
  EXPECT_EQ(log->events[6].detail, "Player Pushing Red 3");
  EXPECT_EQ(log->events[6].call, "pushing");
  EXPECT_EQ(log->events[6].player, 3);
  EXPECT_EQ(log->events[6].side, "");  // no header line names the colours
  // kk = 24 is midnight at the start of that day.
  EXPECT_DOUBLE_EQ(log->events[7].time, 1437523210.0 - start);
  ASSERT_EQ(log->problems.size(), 2u);
  EXPECT_EQ(log->problems[0], "gc.txt: line 3: not 'yyyy.M.dd-kk.mm.ss: message'");
  EXPECT_EQ(log->problems[1], "gc.txt: line 10: invalid date");
  EXPECT_FALSE(parseJavaGcLog("no timestamps here\n", "x.txt").ok());
}

TEST(GcLog, ReadPicksTheFormat) {
  const auto dir = std::filesystem::path(KICKLAB_BINARY_DIR);
  {
    std::ofstream(dir / "gc_java_fixture.txt") << "2016.7.1-10.00.00: Ready\n";
    std::ofstream(dir / "gc3_fixture.yaml") << kGc3Sequence;
  }
  const auto java = readGcLog(dir / "gc_java_fixture.txt");
  ASSERT_TRUE(java.ok()) << java.error();
  EXPECT_EQ(java->format, GcLogFormat::JavaText);
  const auto gc3 = readGcLog(dir / "gc3_fixture.yaml");
  ASSERT_TRUE(gc3.ok()) << gc3.error();
  EXPECT_EQ(gc3->format, GcLogFormat::GameController3Yaml);
  EXPECT_EQ(gc3->events.size(), 8u);
  EXPECT_FALSE(readGcLog(dir / "no_such_gc_log").ok());
  std::filesystem::remove(dir / "gc_java_fixture.txt");
  std::filesystem::remove(dir / "gc3_fixture.yaml");
}

TEST(GcLog, Rfc3339) {
  EXPECT_DOUBLE_EQ(*parseRfc3339("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_DOUBLE_EQ(*parseRfc3339("2000-03-01T12:30:15.25Z"), 951913815.25);
  EXPECT_DOUBLE_EQ(*parseRfc3339("2000-03-01T14:30:15-02:00"), 951913815.0 + 2 * 3600 + 7200);
  EXPECT_FALSE(parseRfc3339("2000-03-01 12:30"));
  EXPECT_FALSE(parseRfc3339("2000-03-01T12:30:15"));
  EXPECT_FALSE(parseRfc3339("yesterday"));
}

}  // namespace
}  // namespace kicklab::log
