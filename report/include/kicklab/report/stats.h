#pragma once
// Statistics for label reports: Wilson score intervals, Fisher's exact test, Cohen's and
// Fleiss' kappa. Pure functions; no I/O.

#include <optional>
#include <utility>
#include <vector>

namespace kicklab::report {

/// A closed interval of proportions in [0, 1].
struct ProportionInterval {
  double low = 0.0, high = 1.0;
};

/// z for a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval of k successes in n trials. n == 0 gives [0, 1].
/// Precondition: 0 <= k <= n.
ProportionInterval wilsonInterval(int k, int n, double z = kZ95);

/// Two-sided Fisher exact test p-value of the 2×2 table [[a, b], [c, d]]: the probability, under
/// fixed margins, of every table at most as likely as the observed one. Counts must be >= 0.
double fisherExactTwoSided(int a, int b, int c, int d);

/// Cohen's kappa of two raters' yes/no ratings (one pair per item). Empty when undefined (no
/// items, or chance agreement 1).
std::optional<double> cohensKappa(const std::vector<std::pair<bool, bool>>& ratings);

/// Fleiss' kappa for yes/no ratings, per item (yes count, no count); items may have different
/// rater counts (each >= 2; others are ignored). Empty when undefined.
std::optional<double> fleissKappa(const std::vector<std::pair<int, int>>& items);

}  // namespace kicklab::report
