#pragma once
// The match video's sound: crowd noise, plus a referee whistle (a 3.2 kHz tone with vibrato and
// its harmonic, about 0.6 s) at each given time.

#include <cstdint>
#include <vector>

namespace kicklab::replay::demo {

struct AudioTrackParams {
  int sampleRate = 48000;
  double crowdLevel = 0.05;    ///< RMS of the crowd noise
  double whistleLevel = 0.35;  ///< peak amplitude of a whistle
  double whistleSeconds = 0.6;
};

/// Mono samples in [-1, 1] for `seconds` of audio with whistles starting at `whistleTimes` (s).
std::vector<float> synthesizeAudio(double seconds, const std::vector<double>& whistleTimes,
                                   std::uint64_t seed, const AudioTrackParams& params = {});

}  // namespace kicklab::replay::demo
