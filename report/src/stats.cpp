#include <cmath>

#include "kicklab/report/stats.h"

namespace kicklab::report {

ProportionInterval wilsonInterval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = n;
  const double p = k / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  // At k == 0 or k == n the exact bound is 0 or 1; clamp rounding noise.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

namespace {

double logChoose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

double fisherExactTwoSided(int a, int b, int c, int d) {
  const int row1 = a + b, row2 = c + d, col1 = a + c, n = a + b + c + d;
  if (n == 0) return 1.0;
  // Hypergeometric log-probability of the table whose top-left cell is x.
  const double logDenominator = logChoose(n, col1);
  auto logP = [&](int x) {
    return logChoose(row1, x) + logChoose(row2, col1 - x) - logDenominator;
  };
  const double observed = logP(a);
  // Relative tolerance so that tables equally likely as the observed one count despite
  // floating-point noise (as R's fisher.test does with 1 + 1e-7).
  const double threshold = observed + std::log1p(1e-7);
  const int lo = std::max(0, col1 - row2), hi = std::min(row1, col1);
  double p = 0.0;
  for (int x = lo; x <= hi; ++x) {
    const double lp = logP(x);
    if (lp <= threshold) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

std::optional<double> cohensKappa(const std::vector<std::pair<bool, bool>>& ratings) {
  if (ratings.empty()) return std::nullopt;
  double agree = 0, yesA = 0, yesB = 0;
  for (const auto& [a, b] : ratings) {
    agree += a == b ? 1 : 0;
    yesA += a ? 1 : 0;
    yesB += b ? 1 : 0;
  }
  const double n = static_cast<double>(ratings.size());
  const double po = agree / n;
  const double pe = (yesA / n) * (yesB / n) + (1 - yesA / n) * (1 - yesB / n);
  if (pe >= 1.0 - 1e-12) return std::nullopt;
  return (po - pe) / (1 - pe);
}

std::optional<double> fleissKappa(const std::vector<std::pair<int, int>>& items) {
  double sumP = 0, yes = 0, total = 0;
  int used = 0;
  for (const auto& [y, no] : items) {
    const int m = y + no;
    if (m < 2) continue;
    sumP += (static_cast<double>(y) * (y - 1) + static_cast<double>(no) * (no - 1)) /
            (static_cast<double>(m) * (m - 1));
    yes += y;
    total += m;
    ++used;
  }
  if (used == 0) return std::nullopt;
  const double pBar = sumP / used;
  const double pYes = yes / total;
  const double pe = pYes * pYes + (1 - pYes) * (1 - pYes);
  if (pe >= 1.0 - 1e-12) return std::nullopt;
  return (pBar - pe) / (1 - pe);
}

}  // namespace kicklab::report
