#include "kicklab/core/potential.h"

#include <gtest/gtest.h>

#include <numbers>

namespace kicklab::core {

TEST(StrategicPotential, HandComputedValues) {
  const StrategicPotential p(FieldGeometry{});
  // -x/4.5 - exp(-½((x-4.5)²/2.25² + y²/1.2²)) + exp(-½((x+4.5)²/3.375² + y²/1.2²))
  EXPECT_NEAR(p.value({0, 0}), 0.275777007, 1e-9);
  EXPECT_NEAR(p.value({4.5, 0}), -1.971434499, 1e-9);
  EXPECT_NEAR(p.value({-4.5, 0}), 1.999664537, 1e-9);
  EXPECT_NEAR(p.value({4.0, 2.5}), -0.995478184, 1e-9);
}

TEST(StrategicPotential, VectorisedValuesEqualScalarOnes) {
  const StrategicPotential p(FieldGeometry{});
  Eigen::ArrayXd x(4), y(4), out;
  x << 0, 4.5, -4.5, 1.234;
  y << 0, 0.3, -2.0, 2.9;
  p.values(x, y, out);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out[i], p.value({x[i], y[i]}), 1e-14);
}

TEST(GridPotential, InterpolatesBilinearlyAndClamps) {
  // f(x, y) = x + 2y is reproduced exactly by bilinear interpolation.
  std::vector<double> v;
  for (int iy = 0; iy < 3; ++iy)
    for (int ix = 0; ix < 4; ++ix) v.push_back(ix * 0.5 + 2 * (iy * 0.5));
  const GridPotential g(0.0, 0.0, 0.5, 4, 3, v);
  EXPECT_NEAR(g.value({0.3, 0.7}), 0.3 + 1.4, 1e-12);
  EXPECT_NEAR(g.value({1.5, 1.0}), 1.5 + 2.0, 1e-12);
  EXPECT_NEAR(g.value({9.0, -3.0}), 1.5 + 0.0, 1e-12);  // clamped to the border
  EXPECT_THROW(GridPotential(0, 0, 0.5, 4, 3, {1.0}), std::invalid_argument);
}

TEST(Influence, InsideAndOutsideMaxReach) {
  const InfluenceParams params{0.2, std::numbers::pi / 3, 5.0};
  Pose2D robot{{1.0, 1.0}, std::numbers::pi / 2};  // facing +y
  // Straight ahead 0.5 m: time 2.5 s → 2.5 - 5 = -2.5.
  EXPECT_NEAR(influence(robot, {1.0, 1.5}, params), -2.5, 1e-9);
  // 0.5 m to its right-hand side: 90° turn (1.5 s) + 2.5 s → -1.
  EXPECT_NEAR(influence(robot, {1.5, 1.0}, params), -1.0, 1e-9);
  // 1.2 m ahead: 6 s ≥ max_reach → no influence.
  EXPECT_EQ(influence(robot, {1.0, 2.2}, params), 0.0);
}

TEST(InfluencedPotential, AddsEachTeammate) {
  auto base = std::make_shared<StrategicPotential>(FieldGeometry{});
  const InfluenceParams params;
  const InfluencedPotential p(base, {Pose2D{{0, 0}, 0}, Pose2D{{0.2, 0}, 0}}, params);
  const Vec2 x(0.3, 0.0);
  EXPECT_NEAR(
      p.value(x),
      base->value(x) + influence({{0, 0}, 0}, x, params) + influence({{0.2, 0}, 0}, x, params),
      1e-12);
  EXPECT_LT(p.value(x), base->value(x));
}

}  // namespace kicklab::core
