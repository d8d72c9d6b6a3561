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
    groupDelay = 1.0 / (std::numbers::pi * (highHz - lowHz));
  }
  // Group delay at the centre frequency of this band-pass: 2Q / w0 = 1 / (pi * bandwidth).
  double groupDelaySeconds() const { return groupDelay; }
  double groupDelay = 0.0;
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
  // The band's power, smoothed over tau: short enough that the whistle's rise stays a rise, long
  // enough to flatten the carrier's ripple (a 3 kHz tone's power ripples at 6 kHz).
  constexpr double kTau = 0.001;
  // The rise is measured between these fractions of the whistle's amplitude: above the noise,
  // below the top of the attack.
  constexpr double kLow = 0.3, kHigh = 0.7;
  const BandPass reference(params.bandLowHz, params.bandHighHz, rate);
  // The band-pass delays the envelope by its group delay at the band's centre, 2Q/w0.
  const double groupDelay = reference.groupDelaySeconds();
  for (WhistleOnset& o : onsets) {
    const double t0 = o.time - audio.startTime;
    const long first = std::max(0L, static_cast<long>((t0 - searchSeconds - 0.05) * rate));
    const long last = std::min(total, static_cast<long>((t0 + searchSeconds + 0.15) * rate));
    if (last - first < rate / 20) continue;
    BandPass filter = reference;
    const double smooth = 1.0 - std::exp(-1.0 / (kTau * rate));
    std::vector<double> power(static_cast<size_t>(last - first));
    double e = 0.0;
    for (long i = first; i < last; ++i) {
      const double y = filter(audio.samples[static_cast<size_t>(i)]);
      e += smooth * (y * y - e);
      power[static_cast<size_t>(i - first)] = e;
    }
    // Whistle level: the median power shortly after the coarse onset; background: before.
    const auto at = [&](double t) {
      return std::clamp(static_cast<long>((t - audio.startTime) * rate) - first, 0L,
                        static_cast<long>(power.size()) - 1);
    };
    std::vector<double> plateau(power.begin() + at(o.time + 0.04),
                                power.begin() + at(o.time + 0.14));
    std::vector<double> before(power.begin() + at(o.time - searchSeconds - 0.04),
                               power.begin() + at(o.time - searchSeconds));
    if (plateau.empty() || before.empty()) continue;
    std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
    std::nth_element(before.begin(), before.begin() + before.size() / 2, before.end());
    const double level = plateau[plateau.size() / 2], floor = before[before.size() / 2];
    if (level < 4.0 * floor) continue;  // no clear rise: keep the coarse onset
    // The whistle's own amplitude (the background's power taken off), relative to its level.
    const double full = std::sqrt(level - floor);
    const auto amplitude = [&](long k) {
      return std::sqrt(std::max(0.0, power[static_cast<size_t>(k)] - floor)) / full;
    };
    // The first crossing of `fraction` from `from` on, between samples; -1 when there is none.
    const long end = at(o.time + searchSeconds + 0.05);
    const auto crossing = [&](double fraction, long from) -> double {
      for (long k = std::max(from, 1L); k <= end; ++k)
        if (amplitude(k) >= fraction) {
          const double a0 = amplitude(k - 1), a1 = amplitude(k);
          return double(k - 1) + (a1 > a0 ? (fraction - a0) / (a1 - a0) : 1.0);
        }
      return -1.0;
    };
    const double low = crossing(kLow, at(o.time - searchSeconds));
    const double high = low < 0 ? -1.0 : crossing(kHigh, static_cast<long>(low));
    if (low < 0 || high < low) continue;
    // The rise extrapolated back to zero amplitude is the onset; the smoother's lag on a rise is
    // its time constant, the filter's its group delay.
    const double zero = low - kLow * (high - low) / (kHigh - kLow);
    o.time = audio.startTime + (double(first) + zero) / rate - kTau - groupDelay;
  }
  return onsets;
}

}  // namespace kicklab::video
