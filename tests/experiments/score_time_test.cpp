#include "kicklab/core/sim/score_time.h"

#include <gtest/gtest.h>

#include "kicklab/config/presets.h"

namespace kicklab::core::sim {

class ScoreTime : public ::testing::Test {
 protected:
  FieldGeometry field;
  StrategicPotential potential{field};
  DecisionParams params = *config::loadPreset("thesis");
  ScoreTimeParams sim;
};

TEST_F(ScoreTime, BallBeforeTheEmptyGoalScoresWithOneKickAtOnce) {
  Pose2D robot;
  robot.translation = {3.6, 0.0};
  Rng rng(1);
  const ScoreRun run = timeToScore(robot, robot.translation, field, params, potential, sim, rng);
  EXPECT_TRUE(run.scored);
  EXPECT_EQ(run.kicks, 1);
  EXPECT_EQ(run.time, 0.0);  // at the ball, facing the goal: the kick takes no time
}

TEST_F(ScoreTime, TimeCountsWalkingAndTurning) {
  // Robot 1 m behind the ball, facing away from it: 180° turn (3 s) + 1 m walk (5 s) first.
  Pose2D robot;
  robot.translation = {2.6, 0.0};
  robot.rotation = std::numbers::pi;
  Rng rng(1);
  const ScoreRun run = timeToScore(robot, {3.6, 0.0}, field, params, potential, sim, rng);
  EXPECT_TRUE(run.scored);
  EXPECT_NEAR(run.time, 3.0 + 5.0, 1e-6);
}

TEST_F(ScoreTime, FromOwnHalfItTakesSeveralKicksAndIsReproducible) {
  Pose2D robot;
  robot.translation = {-2.0, 1.0};
  Rng a(7), b(7);
  const ScoreRun r1 = timeToScore(robot, robot.translation, field, params, potential, sim, a);
  const ScoreRun r2 = timeToScore(robot, robot.translation, field, params, potential, sim, b);
  EXPECT_TRUE(r1.scored);
  EXPECT_GE(r1.kicks, 3);
  // Each kick moves the ball at most ~2.2 m: walking after it alone takes >= 20 s.
  EXPECT_GT(r1.time, 20.0);
  EXPECT_EQ(r1.time, r2.time);
  EXPECT_EQ(r1.kicks, r2.kicks);
}

TEST_F(ScoreTime, TurnStrategyAlsoScores) {
  DecisionParams turn = params;
  turn.algorithm = Algorithm::TurnStrategy;
  Pose2D robot;
  robot.translation = {1.0, -1.0};
  robot.rotation = std::numbers::pi;  // facing the own goal
  Rng rng(3);
  const ScoreRun run = timeToScore(robot, robot.translation, field, turn, potential, sim, rng);
  EXPECT_TRUE(run.scored);
  EXPECT_GE(run.turns, 1);
}

}  // namespace kicklab::core::sim
