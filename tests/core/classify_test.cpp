#include "kicklab/core/classify.h"

#include <gtest/gtest.h>

namespace kicklab::core {

class Classify : public ::testing::Test {
 protected:
  FieldGeometry field;
  SampleLabel at(double x, double y) { return classifyPosition({x, y}, field); }
};

TEST_F(Classify, EveryPositionLabel) {
  EXPECT_EQ(at(0, 0), SampleLabel::Infield);
  EXPECT_EQ(at(4.49, 2.99), SampleLabel::Infield);
  EXPECT_EQ(at(4.7, 0.2), SampleLabel::GoalOpp);
  EXPECT_EQ(at(-4.7, -0.2), SampleLabel::GoalOwn);
  EXPECT_EQ(at(4.6, 1.5), SampleLabel::OppOut);
  EXPECT_EQ(at(-4.6, 1.5), SampleLabel::OwnOut);
  EXPECT_EQ(at(1.0, 3.1), SampleLabel::LeftOut);
  EXPECT_EQ(at(1.0, -3.1), SampleLabel::RightOut);
}

TEST_F(Classify, GoalBoxEdges) {
  EXPECT_EQ(at(4.99, 0.74), SampleLabel::GoalOpp);  // inside, near the back left corner
  EXPECT_EQ(at(4.51, 0.76), SampleLabel::OppOut);   // just outside the left post
  EXPECT_EQ(at(5.2, 0.0), SampleLabel::Infield);    // behind the goal between the posts' lines
  EXPECT_EQ(at(-5.2, 0.0), SampleLabel::Infield);
}

TEST_F(Classify, CornerCountsAsGroundLineOut) {
  EXPECT_EQ(at(4.6, 3.2), SampleLabel::OppOut);
  EXPECT_EQ(at(-4.6, -3.2), SampleLabel::OwnOut);
}

TEST_F(Classify, ObstacleContactIsCollision) {
  EXPECT_EQ(classifySample({{1.0, 0.0}, Contact::Obstacle}, field), SampleLabel::Collision);
  EXPECT_EQ(classifySample({{4.7, 0.0}, Contact::GoalFrame}, field), SampleLabel::GoalOpp);
  EXPECT_TRUE(isInPlayOrGoal(SampleLabel::Collision));
  EXPECT_FALSE(isInPlayOrGoal(SampleLabel::LeftOut));
  EXPECT_EQ(labelName(SampleLabel::GoalOwn), "GOALOWN");
}

}  // namespace kicklab::core
