#include "kicklab/core/rng.h"

#include <cmath>

#include "fast_math.h"
#include "rng_internal.h"

namespace kicklab::core {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

// One Box–Muller pair from two raw draws: the radius from `a` (u1 in (0, 1], so log stays
// finite), the angle from `b`: its top two bits pick the quadrant, 52 more bits the offset in
// [-π/4, π/4). That is a uniform angle on the circle without a general sin/cos.
detail::SinCos normalPair(std::uint64_t a, std::uint64_t b) {
  const double u1 = 1.0 - static_cast<double>(a >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double f = static_cast<double>((b >> 10) & ((std::uint64_t{1} << 52) - 1)) * 0x1.0p-52;
  const detail::SinCos sc = detail::sinCosQuadrant(b >> 62, (f - 0.5) * 1.57079632679489661923);
  return {r * sc.sin, r * sc.cos};
}

}  // namespace

Rng::Rng(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  const std::uint64_t a = next();
  const detail::SinCos z = normalPair(a, next());
  spare_ = z.sin;
  hasSpare_ = true;
  return z.cos;
}

void Rng::fillNormal(Eigen::ArrayXd& out) {
  const Eigen::Index n = out.size();
  for (Eigen::Index i = 0; i < n; i += 2) {
    const std::uint64_t a = next();
    const detail::SinCos z = normalPair(a, next());
    out[i] = z.cos;
    if (i + 1 < n) out[i + 1] = z.sin;
  }
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Rejection sampling on the largest multiple of n below 2^64: unbiased.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  while (true) {
    const std::uint64_t x = next();
    if (x < limit) return x % n;
  }
}

std::uint64_t Rng::deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed ^ (stream * 0xd1b54a32d192ed03ULL);
  splitmix64(x);
  return splitmix64(x);
}

namespace detail {

void fillRaw(Rng& rng, std::uint64_t* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = rng.next();
}

}  // namespace detail
}  // namespace kicklab::core
