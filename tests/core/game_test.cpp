#include "kicklab/core/sim/game.h"

#include <gtest/gtest.h>

#include <map>

#include "test_presets.h"

namespace kicklab::core::sim {
namespace {

GameConfig config(double minutes, std::uint64_t seed) {
  GameConfig c;
  c.home = testing::rc15();
  c.away = testing::rc15();
  c.away.algorithm = Algorithm::Legacy;
  c.playSeconds = minutes * 60.0;
  c.seed = seed;
  return c;
}

struct Summary {
  int cycles = 0;
  std::vector<KickRecord> kicks;
  std::vector<Goal> goals;
  std::vector<StateChange> changes;
  std::vector<Whistle> whistles;
  int outs = 0;
  std::vector<CycleSnapshot> sampled;
};

Summary play(const GameConfig& c) {
  GameSimulator sim(c);
  Summary s;
  CycleSnapshot snap;
  while (sim.step(snap)) {
    ++s.cycles;
    if (snap.cycle % 97 == 0) s.sampled.push_back(snap);
  }
  s.kicks = sim.kicks();
  s.goals = sim.goals();
  s.changes = sim.stateChanges();
  s.whistles = sim.whistles();
  s.outs = sim.outs();
  return s;
}

}  // namespace

TEST(GameSimulator, TenMinuteHalfIsPlausible) {
  const Summary s = play(config(10, 7));
  std::map<ActionType, int> byType;
  for (const auto& k : s.kicks) ++byType[k.action];
  std::printf("cycles %d kicks %zu goals %zu outs %d short %d long %d sl %d sr %d\n", s.cycles,
              s.kicks.size(), s.goals.size(), s.outs, byType[ActionType::KickShort],
              byType[ActionType::KickLong], byType[ActionType::SidekickLeft],
              byType[ActionType::SidekickRight]);
  EXPECT_GE(s.goals.size(), 1u);
  EXPECT_GE(s.outs, 1);
  EXPECT_GE(s.kicks.size(), 20u);
  EXPECT_GT(byType[ActionType::KickShort] + byType[ActionType::KickLong], 0);
  EXPECT_GT(byType[ActionType::SidekickLeft] + byType[ActionType::SidekickRight], 0);
  EXPECT_EQ(s.changes.back().state, GameState::Finished);
  // Every PLAYING start is whistled, and so is every goal and the end of the half.
  int playing = 0;
  for (const auto& c : s.changes) playing += c.state == GameState::Playing;
  EXPECT_EQ(s.whistles.size(), playing + s.goals.size() + 1);
  EXPECT_EQ(s.whistles.back().kind, WhistleKind::EndOfHalf);
}

TEST(GameSimulator, DeterministicForASeed) {
  const Summary a = play(config(1, 3)), b = play(config(1, 3)), c = play(config(1, 4));
  ASSERT_EQ(a.sampled.size(), b.sampled.size());
  for (size_t i = 0; i < a.sampled.size(); ++i) {
    EXPECT_EQ(a.sampled[i].ball, b.sampled[i].ball);
    for (size_t r = 0; r < a.sampled[i].robots.size(); ++r)
      EXPECT_EQ(a.sampled[i].robots[r].believedPose.translation,
                b.sampled[i].robots[r].believedPose.translation);
  }
  bool differs = false;
  for (size_t i = 0; i < std::min(a.sampled.size(), c.sampled.size()); ++i)
    differs |= a.sampled[i].ball != c.sampled[i].ball;
  EXPECT_TRUE(differs);
}

TEST(GameSimulator, KickRecordsCarryFifteenLabelsAndConsistentOutcomes) {
  const Summary s = play(config(3, 11));
  ASSERT_FALSE(s.kicks.empty());
  const FieldGeometry field;
  for (const auto& k : s.kicks) {
    const auto labels = k.labels(field);
    ASSERT_EQ(labels.size(), 15u);
    EXPECT_LT(k.beginCycle, k.endCycle);
    std::map<std::string_view, bool> m(labels.begin(), labels.end());
    if (m["oppgoal"]) {
      EXPECT_TRUE(m["moved"]);
    }
    EXPECT_FALSE(m["ballToOwnGoal"] && m["ballToOppGoal"]);
    if (k.missed) {
      EXPECT_FALSE(m["moved"]);
    }
  }
}

// Issue 16: every out is followed by a set play for the team that did not touch the ball last,
// of the kind its line says; every called push names an opponent of a pushed home kick.
TEST(GameSimulator, OutsGiveSetPlaysAndCalledPushesNameTheOffender) {
  GameSimulator sim(config(10, 7));
  CycleSnapshot snap;
  std::map<int, double> penalizedSeenAt;  // away robot index → a cycle it stood off the field
  while (sim.step(snap)) {
    for (const auto& f : sim.pushingFouls())
      if (snap.time > f.time + 1.0 && snap.time < f.time + 40.0) {
        const auto& r = snap.robots[5 + f.player - 1];
        EXPECT_GT(std::abs(r.pose.translation.y()), 3.0) << "penalized robot on the field";
        penalizedSeenAt[f.player] = snap.time;
      }
  }
  ASSERT_EQ(static_cast<int>(sim.setPlays().size()), sim.outs());
  int entered = 0;
  for (const auto& c : sim.setPlays()) {
    entered += c.entered;
    EXPECT_GE(c.gcTime - c.time, 0.3 - 1e-9);
    EXPECT_LE(c.gcTime - c.time, 1.0 + 1e-9);
    const bool side = c.out == SampleLabel::LeftOut || c.out == SampleLabel::RightOut;
    EXPECT_EQ(side, c.kind == SetPlayKind::KickIn) << setPlayName(c.kind);
    if (!side) {
      EXPECT_TRUE(c.kind == SetPlayKind::GoalKick || c.kind == SetPlayKind::CornerKick);
    }
    if (c.kind == SetPlayKind::GoalKick) {  // the defenders of the line get the goal kick
      EXPECT_EQ(c.team, c.out == SampleLabel::OppOut ? Team::Away : Team::Home);
    }
    if (c.kind == SetPlayKind::CornerKick) {
      EXPECT_EQ(c.team, c.out == SampleLabel::OppOut ? Team::Home : Team::Away);
    }
  }
  EXPECT_GE(entered, static_cast<int>(sim.setPlays().size()) * 7 / 10);
  const auto& kicks = sim.kicks();
  for (const auto& f : sim.pushingFouls()) {
    ASSERT_GE(f.kick, 0);
    ASSERT_LT(f.kick, static_cast<int>(kicks.size()));
    EXPECT_TRUE(kicks[f.kick].pushed);
    EXPECT_EQ(f.offender, Team::Away);
    EXPECT_GE(f.player, 1);
    EXPECT_LE(f.player, 5);
  }
  std::printf("outs %d set plays entered %d fouls %zu\n", sim.outs(), entered,
              sim.pushingFouls().size());
  EXPECT_EQ(setPlayName(SetPlayKind::PushingFreeKick), "pushingFreeKick");
}

}  // namespace kicklab::core::sim
