#include "kicklab/core/decision.h"

#include <gtest/gtest.h>

#include "test_presets.h"

namespace kicklab::core {
using testing::rc15;
using testing::stateAt;

class Decide : public ::testing::Test {
 protected:
  FieldGeometry field;
  StrategicPotential potential{field};
  Decision run(const WorldState& s, const DecisionParams& p, std::uint64_t seed = 1) {
    Rng rng(seed);
    return decide(s, field, p, potential, rng);
  }
  static const ActionEvaluation& eval(const Decision& d, ActionType t) {
    for (const auto& ev : d.evaluations)
      if (ev.type == t) return ev;
    throw std::runtime_error("no evaluation");
  }
};

TEST_F(Decide, EvaluatesNoneAndEveryKick) {
  const Decision d = run(stateAt(0, 0, 0, 0.2, 0), rc15());
  ASSERT_EQ(d.evaluations.size(), 5u);
  EXPECT_EQ(d.evaluations[0].type, ActionType::None);
  for (const auto& ev : d.evaluations) EXPECT_EQ(ev.sampleCount(), 30);
}

TEST_F(Decide, EmptyGoalAheadScoresWithAForwardKick) {
  // Figure 3.8 (middle): ball 1 m before the empty opponent goal, robot facing it.
  const Decision d = run(stateAt(3.3, 0, 0, 3.5, 0), rc15());
  EXPECT_TRUE(d.action == ActionType::KickShort || d.action == ActionType::KickLong);
  EXPECT_GT(eval(d, d.action).share(SampleLabel::GoalOpp), 0.5);
}

TEST_F(Decide, AtTheLeftSidelineFacingItDoesNotKickOut) {
  const Decision d = run(stateAt(0.0, 2.1, 90, 0.0, 2.3), rc15());
  ASSERT_NE(d.action, ActionType::Turn);
  EXPECT_NE(d.action, ActionType::KickShort);
  EXPECT_NE(d.action, ActionType::KickLong);
  EXPECT_GE(eval(d, d.action).inPlayShare(), 0.85);
  // The forward kicks would mostly leave the field over the left side line.
  EXPECT_GT(eval(d, ActionType::KickShort).share(SampleLabel::LeftOut), 0.5);
}

TEST_F(Decide, AtOwnGoalFacingItNeverRisksAnOwnGoal) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Decision d = run(stateAt(-3.7, 0.0, 180, -3.9, 0.0), rc15(), seed);
    if (d.action == ActionType::Turn) continue;
    EXPECT_EQ(eval(d, d.action).counts[int(SampleLabel::GoalOwn)], 0) << "seed " << seed;
  }
}

TEST_F(Decide, AllKicksTooRiskyMeansTurn) {
  // In the corner facing out: every kick loses the ball or risks it.
  DecisionParams p = rc15();
  p.kicks = {p.kicks[0], p.kicks[1]};  // forward kicks only
  const Decision d = run(stateAt(4.2, 2.8, 45, 4.3, 2.9), p);
  EXPECT_EQ(d.action, ActionType::Turn);
  for (const auto& ev : d.evaluations)
    if (ev.type != ActionType::None) {
      EXPECT_FALSE(ev.acceptable);
    }
}

TEST_F(Decide, NoneWinningMeansTurn) {
  // Kicking from just before the opponent goal backwards only worsens the potential.
  DecisionParams p = rc15();
  p.kicks = {{ActionType::KickShort, 0.78, 0.05, 0.0, degToRad(2)}};
  const Decision d = run(stateAt(3.0, 0, 180, 2.8, 0), p);
  EXPECT_EQ(d.action, ActionType::Turn);
  EXPECT_TRUE(eval(d, ActionType::KickShort).acceptable);
}

TEST_F(Decide, SameSeedSameDecisionBitForBit) {
  const auto s = stateAt(1.0, -0.5, 30, 1.2, -0.4);
  const Decision a = run(s, rc15(), 99), b = run(s, rc15(), 99), c = run(s, rc15(), 100);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  bool differs = false;
  for (size_t i = 0; i < a.evaluations.size(); ++i)
    for (size_t k = 0; k < a.evaluations[i].ends.size(); ++k) {
      EXPECT_EQ(a.evaluations[i].ends[k], b.evaluations[i].ends[k]);
      differs |= a.evaluations[i].ends[k] != c.evaluations[i].ends[k];
    }
  EXPECT_EQ(a.action, b.action);
  EXPECT_TRUE(differs);
}

TEST_F(Decide, MinGoalLikelihoodGatesTheGoalPreference) {
  DecisionParams p = rc15();
  p.minGoalLikelihood = 1.01;  // never reached: falls back to the lowest mean potential
  const auto s = stateAt(3.3, 0, 0, 3.5, 0);
  const Decision d = run(s, p);
  double best = 1e9;
  for (const auto& ev : d.evaluations)
    if (ev.acceptable) best = std::min(best, ev.meanPotential);
  if (d.action != ActionType::Turn) {
    EXPECT_DOUBLE_EQ(eval(d, d.action).meanPotential, best);
  }
}

TEST_F(Decide, AveragingVariantsDiffer) {
  DecisionParams all = rc15(), inPlay = rc15();
  inPlay.averaging = Averaging::InPlay;
  const auto s = stateAt(0.0, 2.1, 90, 0.0, 2.3);  // forward kicks mostly out
  const auto a = eval(run(s, all), ActionType::KickShort);
  const auto b = eval(run(s, inPlay), ActionType::KickShort);
  EXPECT_NE(a.meanPotential, b.meanPotential);
}

TEST_F(Decide, ObstaclesProduceCollisionSamples) {
  auto s = stateAt(0, 0, 0, 0.2, 0);
  s.obstacles.push_back({{0.8, 0.0}, 0.2});
  const Decision d = run(s, rc15());
  EXPECT_GT(eval(d, ActionType::KickLong).share(SampleLabel::Collision), 0.5);
}

TEST_F(Decide, LegacyFollowsTheGradientAndAimsNearTheGoal) {
  DecisionParams p = rc15();
  p.algorithm = Algorithm::Legacy;
  // Midfield facing the opponent goal: the gradient points forward.
  EXPECT_EQ(run(stateAt(0, 0, 0, 0.2, 0), p).action, ActionType::KickShort);
  // Facing the own goal in midfield: turn towards the opponent goal.
  const Decision back = run(stateAt(0, 0, 180, -0.2, 0), p);
  EXPECT_EQ(back.action, ActionType::Turn);
  EXPECT_NEAR(std::abs(back.turnAngle), std::numbers::pi, 0.2);
  // Near the opponent goal, not facing it: turn towards it; facing it: kick forward.
  const Decision near = run(stateAt(3.8, 0.8, 90, 3.8, 1.0), p);
  EXPECT_EQ(near.action, ActionType::Turn);
  EXPECT_LT(near.turnAngle, 0.0);
  EXPECT_EQ(run(stateAt(3.6, 0, 0, 3.8, 0), p).action, ActionType::KickShort);
}

}  // namespace kicklab::core
