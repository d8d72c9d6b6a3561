#pragma once
// The match video's sound: crowd noise, plus a referee whistle (a 3.2 kHz tone with a trill and
// its harmonic, about 0.6 s) at each given time. Generated in order, chunk by chunk.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kicklab/core/rng.h"

namespace kicklab::demo {

struct AudioTrackParams {
  int sampleRate = 48000;
  double crowdLevel = 0.05;    ///< RMS of the crowd noise
  double whistleLevel = 0.35;  ///< peak amplitude of a whistle
  double whistleSeconds = 0.6;
};

class AudioSynth {
 public:
  /// Whistles start at `whistleTimes` (s from the first sample).
  AudioSynth(std::vector<double> whistleTimes, std::uint64_t seed, AudioTrackParams params = {});
  /// Writes the next `count` mono samples in [-1, 1].
  void generate(float* out, std::size_t count);
  const AudioTrackParams& params() const { return params_; }

 private:
  std::vector<double> whistles_;
  core::Rng rng_;
  AudioTrackParams params_;
  std::size_t position_ = 0;
  double lowpass_ = 0.0;
};

}  // namespace kicklab::demo
