#pragma once
// Referee whistle detection in mono audio: band energy (default 2–4 kHz) of short Hann windows
// against the running background (median of the recent non-whistle windows), several
// consecutive windows above the threshold make one whistle. FFT from libavutil's av_tx.

#include <vector>

#include "kicklab/video/audio.h"
#include "kicklab/video/result.h"

namespace kicklab::video {

struct WhistleParams {
  double bandLowHz = 2000.0;
  double bandHighHz = 4000.0;
  double windowSeconds = 0.02;     ///< FFT window (rounded to a power of two samples)
  double thresholdDb = 6.0;        ///< band energy above background, dB
  int minWindows = 5;              ///< consecutive windows (hop = half a window) for a whistle
  double backgroundSeconds = 3.0;  ///< span of the running background median
  double mergeGapSeconds = 0.25;   ///< runs closer than this are one whistle
  double minBandPowerDb = -70.0;   ///< band mean-square floor (re full scale = 0 dB)
};

struct WhistleOnset {
  double time = 0.0;      ///< onset, video time (s), i.e. AudioTrack::startTime based
  double duration = 0.0;  ///< s
  double strength = 0.0;  ///< peak band energy above background, dB
};

/// Onsets in time order. Errors: bad parameters (band outside 0..Nyquist, window too short).
Result<std::vector<WhistleOnset>> detectWhistles(const AudioTrack& audio,
                                                 const WhistleParams& params = {});

/// Sharpens onset times to about a millisecond (the detector's windows hop by ~16 ms). The onset
/// is where the whistle starts: the band is isolated with a band-pass filter, its power
/// smoothed over 1 ms, the background's power taken off, and the whistle's amplitude (the root
/// of the rest, relative to its level 40–140 ms later) followed up its rise: the line through
/// its crossings of 30 % and 70 %, searched within ±`searchSeconds` of the coarse onset, meets
/// zero at the onset (less the smoother's lag and the filter's group delay). A whistle whose
/// amplitude rises linearly is placed at its first sound (the demo's: within 1 ms, tested); for
/// an abrupt one the smoother's arithmetic puts it about 1 ms early (not measured).
/// Onsets without a clear rise (level below 4× the background) keep their coarse time.
std::vector<WhistleOnset> refineWhistleOnsets(const AudioTrack& audio,
                                              std::vector<WhistleOnset> onsets,
                                              const WhistleParams& params = {},
                                              double searchSeconds = 0.06);

}  // namespace kicklab::video
