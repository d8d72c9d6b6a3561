#include "kicklab/core/ball.h"

#include <gtest/gtest.h>

namespace kicklab::core {

TEST(Ball, StopDistanceMatchesHandComputedValue) {
  // 0.78² / (2 · 0.024 · 9.8062) = 0.6084 / 0.47069760 = 1.292550...
  EXPECT_NEAR(stopDistance(0.78, 0.024), 1.29255, 1e-5);
}

TEST(Ball, RolledDistanceReachesStopDistanceAtStopTime) {
  const double t = stopTime(1.02, 0.0275);
  EXPECT_NEAR(t, 1.02 / (0.0275 * kGravity), 1e-12);
  EXPECT_NEAR(rolledDistance(1.02, t, 0.0275), stopDistance(1.02, 0.0275), 1e-12);
  EXPECT_NEAR(rolledDistance(1.02, 10 * t, 0.0275), stopDistance(1.02, 0.0275), 1e-12);
  EXPECT_LT(rolledDistance(1.02, t / 2, 0.0275), stopDistance(1.02, 0.0275));
  // d(t) = v0 t - ½ g c_R t² at t = 0.5 s.
  EXPECT_NEAR(rolledDistance(1.0, 0.5, 0.024), 0.5 - 0.5 * kGravity * 0.024 * 0.25, 1e-12);
}

TEST(Ball, NonPositiveSpeedDoesNotMove) {
  EXPECT_EQ(stopDistance(0.0, 0.024), 0.0);
  EXPECT_EQ(stopDistance(-1.0, 0.024), 0.0);
  EXPECT_EQ(rolledDistance(-1.0, 1.0, 0.024), 0.0);
}

}  // namespace kicklab::core
