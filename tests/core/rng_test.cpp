#include "kicklab/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kicklab::core {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, NormalDrawsHaveUnitMoments) {
  Rng rng(7);
  Eigen::ArrayXd x(200001);
  rng.fillNormal(x);
  EXPECT_NEAR(x.mean(), 0.0, 0.01);
  EXPECT_NEAR((x - x.mean()).square().mean(), 1.0, 0.02);
  double s = 0, s2 = 0;
  for (int i = 0; i < 100000; ++i) {
    const double v = rng.normal();
    s += v;
    s2 += v * v;
  }
  EXPECT_NEAR(s / 1e5, 0.0, 0.02);
  EXPECT_NEAR(s2 / 1e5, 1.0, 0.03);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng rng(1);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++counts[rng.below(3)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, DerivedSeedsDiffer) {
  EXPECT_NE(Rng::deriveSeed(1, 0), Rng::deriveSeed(1, 1));
  EXPECT_EQ(Rng::deriveSeed(5, 9), Rng::deriveSeed(5, 9));
}

}  // namespace kicklab::core
