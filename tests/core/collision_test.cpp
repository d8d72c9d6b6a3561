#include "kicklab/core/collision.h"

#include <gtest/gtest.h>

#include <vector>

namespace kicklab::core {

class Collision : public ::testing::Test {
 protected:
  FieldGeometry field;
  std::vector<Circle> none;
};

TEST_F(Collision, FreePathIsUnchanged) {
  const auto t = clipTrajectory({0, 0}, {2, 1}, field, none);
  EXPECT_EQ(t.contact, Contact::None);
  EXPECT_DOUBLE_EQ(t.end.x(), 2.0);
}

TEST_F(Collision, BallIntoGoalStopsAtBackMinusBallRadius) {
  const auto t = clipTrajectory({4.0, 0.0}, {6.0, 0.0}, field, none);
  EXPECT_EQ(t.contact, Contact::GoalFrame);
  EXPECT_NEAR(t.end.x(), 5.0 - 0.05, 1e-9);
  EXPECT_NEAR(t.end.y(), 0.0, 1e-12);
}

TEST_F(Collision, BallFromOutsideStopsAtGoalSide) {
  // Rolling along y towards the goal's left side from outside, behind the ground line.
  const auto t = clipTrajectory({4.8, 1.5}, {4.8, 0.0}, field, none);
  EXPECT_EQ(t.contact, Contact::GoalFrame);
  EXPECT_NEAR(t.end.y(), 0.75 + 0.05, 1e-9);
}

TEST_F(Collision, PostStopsTheBallOneRadiusAway) {
  const auto t = clipTrajectory({3.5, 0.75}, {5.5, 0.75}, field, none);
  EXPECT_EQ(t.contact, Contact::Post);
  EXPECT_NEAR(t.end.x(), 4.5 - 0.10, 1e-9);
}

TEST_F(Collision, ObstacleStopsTheBallAtContact) {
  const std::vector<Circle> robots{{{2.0, 0.0}, 0.15}};
  const auto t = clipTrajectory({0.0, 0.0}, {3.0, 0.0}, field, robots);
  EXPECT_EQ(t.contact, Contact::Obstacle);
  EXPECT_NEAR(t.end.x(), 2.0 - 0.2, 1e-9);
  // Passing beside the robot does not touch it.
  EXPECT_EQ(clipTrajectory({0.0, 0.5}, {3.0, 0.5}, field, robots).contact, Contact::None);
}

TEST_F(Collision, PathStartingInsideAnObstacleIsNotStoppedByIt) {
  const std::vector<Circle> robots{{{0.1, 0.0}, 0.15}};
  EXPECT_EQ(clipTrajectory({0.0, 0.0}, {2.0, 0.0}, field, robots).contact, Contact::None);
}

TEST_F(Collision, FirstContactWins) {
  const std::vector<Circle> robots{{{4.2, 0.0}, 0.1}};
  const auto t = clipTrajectory({3.0, 0.0}, {6.0, 0.0}, field, robots);
  EXPECT_EQ(t.contact, Contact::Obstacle);
}

}  // namespace kicklab::core
