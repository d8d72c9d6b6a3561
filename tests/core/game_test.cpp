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

}  // namespace kicklab::core::sim
