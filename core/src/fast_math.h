#pragma once
// Branch-light sin/cos for the sample loops of decision.cpp and rng.cpp. glibc's sin/cos dominate
// a decision's cost otherwise; these use the Cephes minimax polynomials on [-π/4, π/4] (max error
// about 1 ulp there) and plain double arithmetic, so results are the same on every IEEE platform
// that does not contract a*b+c into FMA (the default x86-64 and AArch64 builds without
// -ffast-math).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace kicklab::core::detail {

struct SinCos {
  double sin;
  double cos;
};

/// sin and cos of `x` for |x| <= π/4.
inline SinCos sinCosReduced(double x) {
  const double z = x * x;
  const double s =
      x + x * z *
              (-1.66666666666666307295e-1 +
               z * (8.33333333332211858878e-3 +
                    z * (-1.98412698295895385996e-4 +
                         z * (2.75573136213857245213e-6 +
                              z * (-2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))));
  const double c =
      1.0 - 0.5 * z +
      z * z *
          (4.16666666666665929218e-2 +
           z * (-1.38888888888730564116e-3 +
                z * (2.48015872888517045348e-5 +
                     z * (-2.75573141792967388112e-7 +
                          z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
  return {s, c};
}

/// sin and cos of q·π/2 + x for |x| <= π/4 and quadrant q (only its two low bits count).
inline SinCos sinCosQuadrant(std::uint64_t q, double x) {
  const SinCos r = sinCosReduced(x);
  switch (q & 3) {
    case 0:
      return r;
    case 1:
      return {r.cos, -r.sin};
    case 2:
      return {-r.sin, -r.cos};
    default:
      return {-r.cos, r.sin};
  }
}

/// Nearest quadrant index of `x` (rad) and the remainder x - q·π/2 (|remainder| <= π/4 + tiny),
/// by Cody–Waite reduction; accurate for |x| up to about 1e5. Avoids floor(), a libm call on the
/// x86-64 baseline.
inline double reduceQuadrant(double x, std::int64_t& q) {
  const double t = x * 0.63661977236758134308;
  q = static_cast<std::int64_t>(t + (t >= 0.0 ? 0.5 : -0.5));
  const double qd = static_cast<double>(q);
  return (x - qd * 1.57079632679489655800e+00) - qd * 6.12323399573676603587e-17;
}

/// sin and cos of `x`; accurate for |x| up to about 1e5.
inline SinCos sinCos(double x) {
  std::int64_t q = 0;
  const double r = reduceQuadrant(x, q);
  return sinCosQuadrant(static_cast<std::uint64_t>(q), r);
}

/// e^x for x in [-708, 708] (clamped outside), relative error about 2 ulp: reduction by ln 2
/// (Cody–Waite) and a degree-13 Taylor polynomial, with no division and no call, so that a loop
/// over points pipelines well (Eigen's exp divides, glibc's is a call).
inline double exp(double x) {
  x = x < -708.0 ? -708.0 : (x > 708.0 ? 708.0 : x);
  const double t = x * 1.44269504088896340736;
  const std::int64_t k = static_cast<std::int64_t>(t + (t >= 0.0 ? 0.5 : -0.5));
  const double kd = static_cast<double>(k);
  const double r = (x - kd * 6.93147180369123816490e-01) - kd * 1.90821492927058770002e-10;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::uint64_t bits = static_cast<std::uint64_t>(k + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/// sinCosReduced() over arrays (|x[i]| <= π/4), as Eigen expressions so that SSE/AVX evaluate
/// two or four elements at a time. Same polynomials, same results as the scalar version.
/// n <= kChunk.
inline constexpr Eigen::Index kChunk = 64;
inline void sinCosReduced(const double* x, double* s, double* c, Eigen::Index n) {
  const Eigen::Map<const Eigen::ArrayXd> xa(x, n);
  const Eigen::Array<double, Eigen::Dynamic, 1, 0, kChunk, 1> z = xa * xa;  // on the stack
  Eigen::Map<Eigen::ArrayXd>(s, n) =
      xa + xa * z *
               (-1.66666666666666307295e-1 +
                z * (8.33333333332211858878e-3 +
                     z * (-1.98412698295895385996e-4 +
                          z * (2.75573136213857245213e-6 + z * (-2.50507477628578072866e-8 +
                                                                z * 1.58962301576546568060e-10)))));
  Eigen::Map<Eigen::ArrayXd>(c, n) =
      1.0 - 0.5 * z +
      z * z *
          (4.16666666666665929218e-2 +
           z * (-1.38888888888730564116e-3 +
                z * (2.48015872888517045348e-5 +
                     z * (-2.75573141792967388112e-7 +
                          z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
}

/// Rotates (sin r, cos r) into quadrant q: sin and cos of q·π/2 + r.
inline SinCos toQuadrant(std::uint64_t q, double s, double c) {
  switch (q & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace kicklab::core::detail
