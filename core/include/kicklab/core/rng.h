#pragma once
// The one random source of core/: an explicit, seeded xoshiro256** generator.
// Same seed, same sequence, bit for bit, on every platform. Not thread-safe: one per thread/task.

#include <Eigen/Core>
#include <cstdint>

namespace kicklab::core {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal draw (Box–Muller; the second value of each pair is kept for the next call).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// Fills `out` with independent standard normal draws (vectorised Box–Muller).
  void fillNormal(Eigen::ArrayXd& out);
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t below(std::uint64_t n);
  /// A new generator whose stream is derived from this one's seed and `stream` (for per-task
  /// seeds).
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace kicklab::core
