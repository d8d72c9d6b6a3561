#include <algorithm>
#include <cmath>
#include <numbers>

#include "kicklab/video/audio.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::video {
namespace {

// RBJ band-pass biquad (constant 0 dB peak gain), run forward over a span of samples.
struct BandPass {
  double b0, b2, a1, a2;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  BandPass(double lowHz, double highHz, int rate) {
    const double f0 = std::sqrt(lowHz * highHz);
    const double bandwidthOctaves = std::log2(highHz / lowHz);
    const double w0 = 2 * std::numbers::pi * f0 / rate;
    const double alpha =
        std::sin(w0) * std::sinh(std::log(2.0) / 2 * bandwidthOctaves * w0 / std::sin(w0));
    const double a0 = 1 + alpha;
    b0 = alpha / a0;
    b2 = -alpha / a0;
    a1 = -2 * std::cos(w0) / a0;
    a2 = (1 - alpha) / a0;
  }
  double operator()(double x) {
    const double y = b0 * x + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    return y;
  }
};

}  // namespace

std::vector<WhistleOnset> refineWhistleOnsets(const AudioTrack& audio,
                                              std::vector<WhistleOnset> onsets,
                                              const WhistleParams& params, double searchSeconds) {
  const int rate = audio.sampleRate;
  if (rate <= 0 || params.bandHighHz >= rate / 2.0) return onsets;
  const auto total = static_cast<long>(audio.samples.size());
  for (WhistleOnset& o : onsets) {
    const double t0 = o.time - audio.startTime;
    const long first = std::max(0L, static_cast<long>((t0 - searchSeconds - 0.05) * rate));
    const long last = std::min(total, static_cast<long>((t0 + searchSeconds + 0.15) * rate));
    if (last - first < rate / 20) continue;
    BandPass filter(params.bandLowHz, params.bandHighHz, rate);
    const double smooth = 1.0 - std::exp(-1.0 / (0.002 * rate));
    std::vector<double> envelope(static_cast<size_t>(last - first));
    double e = 0.0;
    for (long i = first; i < last; ++i) {
      const double y = filter(audio.samples[static_cast<size_t>(i)]);
      e += smooth * (y * y - e);
      envelope[static_cast<size_t>(i - first)] = e;
    }
    // Whistle level: the median envelope shortly after the coarse onset; background: before.
    const auto at = [&](double t) {
      return std::clamp(static_cast<long>((t - audio.startTime) * rate) - first, 0L,
                        static_cast<long>(envelope.size()) - 1);
    };
    std::vector<double> plateau(envelope.begin() + at(o.time + 0.04),
                                envelope.begin() + at(o.time + 0.14));
    std::vector<double> before(envelope.begin() + at(o.time - searchSeconds - 0.04),
                               envelope.begin() + at(o.time - searchSeconds));
    if (plateau.empty() || before.empty()) continue;
    std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
    std::nth_element(before.begin(), before.begin() + before.size() / 2, before.end());
    const double level = plateau[plateau.size() / 2], floor = before[before.size() / 2];
    if (level < 4.0 * floor) continue;  // no clear rise: keep the coarse onset
    // A low threshold sits early on the whistle's attack ramp.
    const double half = floor + 0.15 * (level - floor);
    for (long k = at(o.time - searchSeconds); k <= at(o.time + searchSeconds); ++k)
      if (envelope[static_cast<size_t>(k)] >= half) {
        // The 2 ms smoother delays the crossing by ln(1/0.85) time constants.
        o.time = audio.startTime + double(first + k) / rate - 0.002 * std::log(1.0 / 0.85);
        break;
      }
  }
  return onsets;
}

}  // namespace kicklab::video
