#include "kicklab/video/whistle_detector.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "av_handles.h"

namespace kicklab::video {

using namespace detail;

Result<std::vector<WhistleOnset>> detectWhistles(const AudioTrack& audio, const WhistleParams& p) {
  const double rate = audio.sampleRate;
  if (rate <= 0) return Error{"whistle detection: audio has no sample rate"};
  if (!(p.bandLowHz > 0 && p.bandHighHz > p.bandLowHz && p.bandHighHz <= rate / 2)) {
    return Error{"whistle detection: band " + std::to_string(p.bandLowHz) + ".." +
                 std::to_string(p.bandHighHz) + " Hz not inside 0..Nyquist (" +
                 std::to_string(rate / 2) + " Hz)"};
  }
  if (p.minWindows < 1 || p.windowSeconds <= 0) {
    return Error{"whistle detection: minWindows and windowSeconds must be positive"};
  }
  int n = 1;
  while (n < rate * p.windowSeconds) n *= 2;
  if (n < 64) return Error{"whistle detection: window shorter than 64 samples"};
  const int hop = n / 2;
  const int kLow = static_cast<int>(std::ceil(p.bandLowHz * n / rate));
  const int kHigh = std::min(n / 2, static_cast<int>(std::floor(p.bandHighHz * n / rate)));

  AVTXContext* rawTx = nullptr;
  av_tx_fn tx = nullptr;
  const float scale = 1.0f;
  if (av_tx_init(&rawTx, &tx, AV_TX_FLOAT_RDFT, 0, n, &scale, AV_TX_UNALIGNED) < 0) {
    return Error{"whistle detection: cannot set up a " + std::to_string(n) + "-point FFT"};
  }
  TxPtr txCtx(rawTx);
  std::vector<float> window(static_cast<size_t>(n)), in(static_cast<size_t>(n));
  std::vector<AVComplexFloat> out(static_cast<size_t>(n / 2 + 1));
  double windowPower = 0.0;
  for (int i = 0; i < n; ++i) {
    window[static_cast<size_t>(i)] = static_cast<float>(0.5 - 0.5 * std::cos(2 * M_PI * i / n));
    windowPower += window[static_cast<size_t>(i)] * window[static_cast<size_t>(i)];
  }
  // Band mean square of the signal: a sine of amplitude A in the band gives about A²/2.
  const double norm = 2.0 / (static_cast<double>(n) * windowPower);

  const auto& s = audio.samples;
  std::vector<double> band;
  for (size_t start = 0; start + static_cast<size_t>(n) <= s.size();
       start += static_cast<size_t>(hop)) {
    for (int i = 0; i < n; ++i)
      in[static_cast<size_t>(i)] =
          s[start + static_cast<size_t>(i)] * window[static_cast<size_t>(i)];
    tx(txCtx.get(), out.data(), in.data(), sizeof(float));
    double e = 0.0;
    for (int k = kLow; k <= kHigh; ++k) {
      const auto& c = out[static_cast<size_t>(k)];
      e += static_cast<double>(c.re) * c.re + static_cast<double>(c.im) * c.im;
    }
    band.push_back(e * norm);
  }

  const size_t span = std::max<size_t>(8, static_cast<size_t>(p.backgroundSeconds * rate / hop));
  const double threshold = std::pow(10.0, p.thresholdDb / 10.0);
  const double floor = std::pow(10.0, p.minBandPowerDb / 10.0);
  // The background starts as the median of the first span (robust to a whistle at the start)
  // and then follows the windows that are not part of a whistle.
  std::deque<double> history(band.begin(),
                             band.begin() + static_cast<long>(std::min(span, band.size())));
  std::vector<double> scratch;
  auto median = [&] {
    scratch.assign(history.begin(), history.end());
    if (scratch.empty()) return floor;
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<long>(scratch.size() / 2),
                     scratch.end());
    return std::max(scratch[scratch.size() / 2], floor * 1e-3);
  };

  const double hopSeconds = hop / rate, halfWindow = 0.5 * n / rate;
  std::vector<WhistleOnset> onsets;
  size_t runStart = 0, runLength = 0;
  double runPeak = 0.0, background = median();
  auto closeRun = [&] {
    if (runLength >= static_cast<size_t>(p.minWindows)) {
      WhistleOnset w;
      w.time = audio.startTime + static_cast<double>(runStart) * hopSeconds + halfWindow;
      w.duration = static_cast<double>(runLength) * hopSeconds;
      w.strength = 10.0 * std::log10(runPeak);
      if (!onsets.empty() &&
          w.time - (onsets.back().time + onsets.back().duration) < p.mergeGapSeconds) {
        onsets.back().duration = w.time + w.duration - onsets.back().time;
        onsets.back().strength = std::max(onsets.back().strength, w.strength);
      } else {
        onsets.push_back(w);
      }
    }
    runLength = 0;
    runPeak = 0.0;
  };
  for (size_t i = 0; i < band.size(); ++i) {
    const double ratio = band[i] / background;
    if (ratio >= threshold && band[i] >= floor) {
      if (runLength == 0) runStart = i;
      ++runLength;
      runPeak = std::max(runPeak, ratio);
      continue;
    }
    closeRun();
    history.push_back(band[i]);
    if (history.size() > span) history.pop_front();
    background = median();
  }
  closeRun();
  return onsets;
}

}  // namespace kicklab::video
