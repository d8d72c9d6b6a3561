#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kicklab/core/decision.h"
#include "test_presets.h"

namespace kicklab::core {
using testing::rc15;
using testing::stateAt;

namespace {

Decision turnDecision(const WorldState& s, std::uint64_t seed) {
  DecisionParams p = rc15();
  p.algorithm = Algorithm::TurnStrategy;
  const FieldGeometry field;
  const StrategicPotential potential(field);
  Rng rng(seed);
  return decide(s, field, p, potential, rng);
}

}  // namespace

TEST(TurnStrategy, FacingAwayFromTheGoalInMidfieldTurnsAround) {
  const Decision d = turnDecision(stateAt(0, 0, 180, -0.2, 0), 3);
  // The sidekicks need ~±90°, the forward kicks ~180°: the least turn is about 90°; with only
  // the forward kicks it is about 180°.
  EXPECT_EQ(d.action, ActionType::Turn);
  DecisionParams p = rc15();
  p.algorithm = Algorithm::TurnStrategy;
  p.kicks = {p.kicks[0]};
  const FieldGeometry field;
  const StrategicPotential potential(field);
  Rng rng(3);
  const Decision forward = decide(stateAt(0, 0, 180, -0.2, 0), field, p, potential, rng);
  ASSERT_EQ(forward.action, ActionType::Turn);
  EXPECT_GT(std::abs(forward.turnAngle), degToRad(150));
}

TEST(TurnStrategy, AlreadyAimedKicksWithoutTurning) {
  const Decision d = turnDecision(stateAt(2.5, 0, 0, 2.7, 0), 5);
  double least = 10;
  for (const auto& ev : d.evaluations)
    if (ev.type != ActionType::None) least = std::min(least, std::abs(ev.rotation));
  EXPECT_LT(least, degToRad(10));
}

TEST(TurnStrategy, Reproducible) {
  const auto s = stateAt(-1, 1, 45, -0.8, 1.1);
  EXPECT_EQ(turnDecision(s, 11).turnAngle, turnDecision(s, 11).turnAngle);
}

}  // namespace kicklab::core
