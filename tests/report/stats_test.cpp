// Wilson, Fisher and kappa against values computed independently (exact rational arithmetic /
// textbook examples).

#include "kicklab/report/stats.h"

#include <gtest/gtest.h>

namespace kicklab::report {
namespace {

TEST(Wilson, KnownValues) {
  // 1 of 86 and 8 of 131: "out at the opponent goal line", thesis Table 4.1.
  auto a = wilsonInterval(1, 86);
  EXPECT_NEAR(a.low, 0.0020555686652495644, 1e-12);
  EXPECT_NEAR(a.high, 0.06296406589291725, 1e-12);
  auto b = wilsonInterval(8, 131);
  EXPECT_NEAR(b.low, 0.031266223930545844, 1e-12);
  EXPECT_NEAR(b.high, 0.11588035097471655, 1e-12);
  auto c = wilsonInterval(150, 163);
  EXPECT_NEAR(c.low, 0.8683380501546948, 1e-12);
  EXPECT_NEAR(c.high, 0.95280077809803, 1e-12);
}

TEST(Wilson, EdgesAndEmpty) {
  auto zero = wilsonInterval(0, 10);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, 0.27753279986288, 1e-10);  // textbook: 0/10 → [0, 0.2775]
  auto all = wilsonInterval(10, 10);
  EXPECT_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 1 - 0.27753279986288, 1e-10);
  auto none = wilsonInterval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Fisher, KnownValues) {
  EXPECT_NEAR(fisherExactTwoSided(1, 85, 8, 123), 0.09076371851112965, 1e-12);
  EXPECT_NEAR(fisherExactTwoSided(150, 13, 165, 31), 0.024613366666376136, 1e-12);
  EXPECT_NEAR(fisherExactTwoSided(93, 70, 153, 43), 2.296639266255036e-05, 1e-15);
  // Fisher's tea-tasting experiment: two-sided p = 34/70.
  EXPECT_NEAR(fisherExactTwoSided(3, 1, 1, 3), 34.0 / 70.0, 1e-12);
}

TEST(Fisher, SymmetricAndBounded) {
  EXPECT_NEAR(fisherExactTwoSided(1, 85, 8, 123), fisherExactTwoSided(8, 123, 1, 85), 1e-12);
  EXPECT_NEAR(fisherExactTwoSided(1, 85, 8, 123), fisherExactTwoSided(85, 1, 123, 8), 1e-12);
  EXPECT_DOUBLE_EQ(fisherExactTwoSided(5, 5, 5, 5), 1.0);
  EXPECT_DOUBLE_EQ(fisherExactTwoSided(0, 0, 0, 0), 1.0);
  EXPECT_LT(fisherExactTwoSided(20, 0, 0, 20), 1e-10);
}

TEST(Kappa, CohenTextbookExample) {
  // 20 yes/yes, 5 yes/no, 10 no/yes, 15 no/no → po 0.7, pe 0.5, kappa 0.4.
  std::vector<std::pair<bool, bool>> r;
  r.insert(r.end(), 20, {true, true});
  r.insert(r.end(), 5, {true, false});
  r.insert(r.end(), 10, {false, true});
  r.insert(r.end(), 15, {false, false});
  auto k = cohensKappa(r);
  ASSERT_TRUE(k);
  EXPECT_NEAR(*k, 0.4, 1e-12);
  EXPECT_FALSE(cohensKappa({}));
  EXPECT_FALSE(cohensKappa({{true, true}, {true, true}}));  // chance agreement 1: undefined
}

TEST(Kappa, FleissSmallExample) {
  auto k = fleissKappa({{3, 0}, {0, 3}, {2, 1}, {1, 2}});
  ASSERT_TRUE(k);
  EXPECT_NEAR(*k, 1.0 / 3.0, 1e-12);
  // Two raters, perfect agreement with both categories used → 1.
  auto perfect = fleissKappa({{2, 0}, {0, 2}});
  ASSERT_TRUE(perfect);
  EXPECT_NEAR(*perfect, 1.0, 1e-12);
  EXPECT_FALSE(fleissKappa({{1, 0}}));  // one rater: ignored
}

}  // namespace
}  // namespace kicklab::report
