#include "audio_track.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kicklab/core/rng.h"

namespace kicklab::replay::demo {

std::vector<float> synthesizeAudio(double seconds, const std::vector<double>& whistleTimes,
                                   std::uint64_t seed, const AudioTrackParams& params) {
  const auto n = static_cast<size_t>(std::max(0.0, seconds) * params.sampleRate);
  std::vector<float> out(n);
  core::Rng rng(seed);
  // Crowd: white noise through a one-pole low-pass (murmur below ~1 kHz) with a slow swell.
  double lp = 0.0;
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 900.0 / params.sampleRate);
  for (size_t i = 0; i < n; ++i) {
    lp += alpha * (rng.normal() - lp);
    const double t = double(i) / params.sampleRate;
    const double swell = 1.0 + 0.3 * std::sin(2 * std::numbers::pi * t / 7.0);
    out[i] = static_cast<float>(params.crowdLevel * 3.0 * swell * lp);
  }
  for (const double start : whistleTimes) {
    const auto first = static_cast<long>(start * params.sampleRate);
    const auto count = static_cast<long>(params.whistleSeconds * params.sampleRate);
    double phase = 0.0;
    for (long k = 0; k < count; ++k) {
      const long i = first + k;
      if (i < 0 || i >= static_cast<long>(n)) continue;
      const double t = double(k) / params.sampleRate;
      const double f = 3200.0 + 60.0 * std::sin(2 * std::numbers::pi * 28.0 * t);  // trill
      phase += 2 * std::numbers::pi * f / params.sampleRate;
      const double envelope = std::min({1.0, t / 0.02, (params.whistleSeconds - t) / 0.05});
      const double s = std::sin(phase) + 0.25 * std::sin(2 * phase);
      out[i] = static_cast<float>(
          std::clamp(out[i] + params.whistleLevel * envelope * s / 1.25, -1.0, 1.0));
    }
  }
  return out;
}

}  // namespace kicklab::replay::demo
