#include "audio_track.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kicklab::demo {

AudioSynth::AudioSynth(std::vector<double> whistleTimes, std::uint64_t seed,
                       AudioTrackParams params)
    : whistles_(std::move(whistleTimes)), rng_(seed), params_(params) {}

void AudioSynth::generate(float* out, std::size_t count) {
  const double rate = params_.sampleRate;
  // Crowd: white noise through a one-pole low-pass (murmur below ~900 Hz) with a slow swell.
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 900.0 / rate);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = double(position_ + k) / rate;
    lowpass_ += alpha * (rng_.normal() - lowpass_);
    const double swell = 1.0 + 0.3 * std::sin(2 * std::numbers::pi * t / 7.0);
    double s = params_.crowdLevel * 3.0 * swell * lowpass_;
    for (const double start : whistles_) {
      const double u = t - start;
      if (u < 0.0 || u >= params_.whistleSeconds) continue;
      // Phase of a 3.2 kHz carrier with a ±60 Hz trill at 28 Hz, integrated in closed form.
      const double phase = 2 * std::numbers::pi * 3200.0 * u -
                           (60.0 / 28.0) * std::cos(2 * std::numbers::pi * 28.0 * u);
      const double envelope = std::min({1.0, u / 0.02, (params_.whistleSeconds - u) / 0.05});
      s += params_.whistleLevel * envelope * (std::sin(phase) + 0.25 * std::sin(2 * phase)) / 1.25;
    }
    out[k] = static_cast<float>(std::clamp(s, -1.0, 1.0));
  }
  position_ += count;
}

}  // namespace kicklab::demo
