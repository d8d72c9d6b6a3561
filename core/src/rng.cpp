#include "kicklab/core/rng.h"

#include <cmath>
#include <numbers>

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
  const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double phi = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(phi);
  hasSpare_ = true;
  return r * std::cos(phi);
}

void Rng::fillNormal(Eigen::ArrayXd& out) {
  const Eigen::Index n = out.size();
  const Eigen::Index pairs = (n + 1) / 2;
  Eigen::ArrayXd u1(pairs), u2(pairs);
  for (Eigen::Index i = 0; i < pairs; ++i) {
    u1[i] = 1.0 - uniform();
    u2[i] = uniform();
  }
  const Eigen::ArrayXd r = (-2.0 * u1.log()).sqrt();
  const Eigen::ArrayXd phi = (2.0 * std::numbers::pi) * u2;
  const Eigen::ArrayXd c = r * phi.cos();
  const Eigen::ArrayXd s = r * phi.sin();
  for (Eigen::Index i = 0; i < pairs; ++i) {
    out[2 * i] = c[i];
    if (2 * i + 1 < n) out[2 * i + 1] = s[i];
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

}  // namespace kicklab::core
