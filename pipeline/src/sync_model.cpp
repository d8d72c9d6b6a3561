#include "kicklab/pipeline/sync_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kicklab::pipeline {
namespace {

constexpr double kMinDriftSpan = 60.0;       // s of log time needed before drift is estimated
constexpr double kMaxPlausibleDrift = 5e-4;  // robot clocks drift tens of ppm, never 500
constexpr double kTypicalDrift = 40e-6;      // robot clocks, for the uncertainty of state fits

// Weighted least squares of v = a·l + b over the used anchors; false when degenerate.
bool fitLine(const std::vector<SyncAnchor>& anchors, double& a, double& b) {
  double sw = 0, sl = 0, sv = 0;
  for (const auto& x : anchors)
    if (x.used) {
      sw += x.weight;
      sl += x.weight * x.logTime;
      sv += x.weight * x.videoTime;
    }
  if (sw <= 0) return false;
  const double ml = sl / sw, mv = sv / sw;
  double sll = 0, slv = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& x : anchors)
    if (x.used) {
      sll += x.weight * (x.logTime - ml) * (x.logTime - ml);
      slv += x.weight * (x.logTime - ml) * (x.videoTime - mv);
      lo = std::min(lo, x.logTime);
      hi = std::max(hi, x.logTime);
    }
  a = 1.0;
  if (hi - lo >= kMinDriftSpan && sll > 0) {
    const double slope = slv / sll;
    if (std::abs(slope - 1.0) <= kMaxPlausibleDrift) a = slope;
  }
  b = mv - a * ml;
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

bool compatible(const LogMoment& l, const VideoMoment& v) {
  if (l.kind == "whistle") return v.kind == "whistle";
  if (l.kind.rfind("state:", 0) == 0) return v.kind == "gc:" + l.kind.substr(6);
  return false;
}

double pairWeight(const LogMoment& l, const VideoMoment& v) {
  // Whistles are heard within a frame; GameController packets reach robots up to ~0.5 s late.
  return l.kind == "whistle" ? 1.0 * std::clamp(v.strength, 0.2, 1.0) : 0.1;
}

}  // namespace

core::Result<SyncResult> fitSync(std::vector<SyncAnchor> anchors, double rejectSeconds) {
  if (anchors.empty()) return core::Error{"sync: no anchors to fit"};
  // Start from the median offset (robust to a minority of wrong pairs), then alternate between
  // rejecting anchors far from the model and refitting on the rest.
  SyncResult r;
  {
    std::vector<double> offsets;
    for (const auto& x : anchors) offsets.push_back(x.videoTime - x.logTime);
    r.offset = median(offsets);
    r.drift = 0.0;
  }
  for (int iteration = 0; iteration < 8; ++iteration) {
    std::vector<double> magnitudes;
    for (auto& x : anchors) magnitudes.push_back(std::abs(x.videoTime - r.toVideo(x.logTime)));
    const double limit = std::max(rejectSeconds, 4.0 * median(magnitudes));
    bool changed = false;
    for (size_t i = 0; i < anchors.size(); ++i) {
      const bool keep = magnitudes[i] <= limit;
      changed |= keep != anchors[i].used;
      anchors[i].used = keep;
    }
    if (std::none_of(anchors.begin(), anchors.end(), [](const auto& x) { return x.used; }))
      return core::Error{"sync: anchors disagree; no consistent offset (residuals above " +
                         std::to_string(limit) + " s)"};
    double a = 1.0, b = 0.0;
    if (!fitLine(anchors, a, b)) return core::Error{"sync: every anchor was rejected"};
    const bool moved = std::abs(a - 1.0 - r.drift) > 1e-12 || std::abs(b - r.offset) > 1e-9;
    r.drift = a - 1.0;
    r.offset = b;
    if (!changed && !moved && iteration > 0) break;
  }
  for (auto& x : anchors) x.residual = x.videoTime - r.toVideo(x.logTime);
  double sw = 0, s2 = 0;
  for (const auto& x : anchors)
    if (x.used) {
      sw += x.weight;
      s2 += x.weight * x.residual * x.residual;
    }
  r.rms = sw > 0 ? std::sqrt(s2 / sw) : 0.0;
  r.anchors = std::move(anchors);
  return r;
}

core::Result<SyncResult> fitPacketDelayed(std::vector<SyncAnchor> anchors, double packetInterval) {
  if (anchors.empty()) return core::Error{"sync: no anchors to fit"};
  const double half = packetInterval / 2.0;
  for (auto& a : anchors) a.videoTime += half;
  // Least squares only to find the anchors that do not fit at all; then each lag
  // log + b − gc lies in [0, interval], and the offset is the middle of what every anchor allows
  // (for lags uniform in that range the most likely value).
  auto fit = fitSync(std::move(anchors), half + 0.15);
  if (!fit) return fit;
  std::vector<std::pair<double, double>> used;  // (log, gc entry on the video)
  for (const auto& x : fit->anchors)
    if (x.used) used.emplace_back(x.logTime, x.videoTime - half);
  // The drift is left at 0: robot clocks drift tens of ppm, which moves a change by at most
  // ~25 ms over a half, well inside the packet interval, so the changes cannot measure it; its
  // possible effect over the span is added to the uncertainty instead.
  double maxU = -std::numeric_limits<double>::infinity(), minU = -maxU;
  double first = used.front().first, last = first;
  for (const auto& [l, g] : used) {
    maxU = std::max(maxU, g - l);
    minU = std::min(minU, g - l);
    first = std::min(first, l);
    last = std::max(last, l);
  }
  fit->drift = 0.0;
  fit->offset = (maxU + minU + packetInterval) / 2.0;
  const double range = maxU - minU;
  const double packets = range <= packetInterval ? (packetInterval - range) / 2.0 : half;
  fit->uncertainty = std::hypot(packets, kTypicalDrift * (last - first) / 2.0);
  double sw = 0, s2 = 0;
  for (auto& x : fit->anchors) {
    x.residual = x.videoTime - fit->toVideo(x.logTime);
    if (x.used) {
      sw += x.weight;
      s2 += x.weight * x.residual * x.residual;
    }
  }
  fit->rms = sw > 0 ? std::sqrt(s2 / sw) : 0.0;
  fit->basis = std::to_string(used.size()) + " game-state changes (each 0–" +
               std::to_string(static_cast<int>(std::lround(packetInterval * 1000))) +
               " ms after its GameController entry)";
  return fit;
}

core::Result<SyncResult> autoSync(const std::vector<LogMoment>& log,
                                  const std::vector<VideoMoment>& video, double whistleLatency,
                                  double tolerance, double packetInterval) {
  // A state reaches the robot 0..interval after its GameController entry, and is logged at the
  // robot's next cycle.
  const double interval = packetInterval + 1.0 / 30.0;
  const double stateTolerance = interval + 0.6;
  const auto logTime = [&](const LogMoment& l) {
    return l.kind == "whistle" ? l.time - whistleLatency : l.time;
  };
  const auto expected = [&](const LogMoment& l, const VideoMoment& v) {
    return l.kind == "whistle" ? v.time : v.time + interval / 2.0;
  };
  const auto within = [&](const LogMoment& l) {
    return l.kind == "whistle" ? tolerance : stateTolerance;
  };
  // Vote: every compatible pair proposes an offset; count how many log moments it explains.
  double bestOffset = 0.0, bestScore = 0.0;
  for (const auto& l : log)
    for (const auto& v : video) {
      if (!compatible(l, v)) continue;
      const double offset = expected(l, v) - logTime(l);
      double score = 0.0;
      for (const auto& l2 : log) {
        double w = 0.0;
        for (const auto& v2 : video)
          if (compatible(l2, v2) && std::abs(expected(l2, v2) - logTime(l2) - offset) < within(l2))
            w = std::max(w, pairWeight(l2, v2));
        score += w;
      }
      if (score > bestScore + 1e-9) {
        bestScore = score;
        bestOffset = offset;
      }
    }

  std::vector<SyncAnchor> anchors;
  for (const auto& l : log) {
    const VideoMoment* match = nullptr;
    double nearest = within(l);
    for (const auto& v : video) {
      const double d = std::abs(expected(l, v) - logTime(l) - bestOffset);
      if (compatible(l, v) && d < nearest) {
        nearest = d;
        match = &v;
      }
    }
    if (match != nullptr)
      anchors.push_back({logTime(l), match->time, l.kind == "whistle" ? "whistle" : match->kind,
                         pairWeight(l, *match)});
  }
  if (anchors.empty()) {
    // Weakest anchor: recordings start at READY.
    const auto ready = std::find_if(log.begin(), log.end(),
                                    [](const LogMoment& l) { return l.kind == "state:ready"; });
    if (ready == log.end())
      return core::Error{
          "sync: too little to sync: no whistle or game-state change in the log "
          "matches the video, and the log never enters READY"};
    auto fit = fitSync({{ready->time, 0.0, "video-start", 0.05}});
    if (!fit) return fit;
    fit->method = "video-start";
    fit->basis = "video starts at the robot's first READY";
    fit->uncertainty = 5.0;  // a camera started by hand around READY
    return fit;
  }
  const bool haveWhistles = std::any_of(anchors.begin(), anchors.end(),
                                        [](const SyncAnchor& a) { return a.kind == "whistle"; });
  if (!haveWhistles) {
    auto fit = fitPacketDelayed(std::move(anchors), interval);
    if (fit) fit->method = "auto";
    return fit;
  }
  // Whistles are precise to a frame, GameController-driven state changes only to ~0.5 s: when
  // whistles exist they alone make the fit, and the weaker anchors are kept for their residuals.
  std::vector<SyncAnchor> strong, weak;
  for (auto& a : anchors) (a.kind == "whistle" ? strong : weak).push_back(a);
  auto fit = fitSync(std::move(strong));
  if (!fit) return fit;
  fit->method = "auto";
  int used = 0;
  for (const auto& a : fit->anchors) used += a.used;
  fit->basis = std::to_string(used) + " whistles heard by the robot";
  fit->uncertainty = used > 0 ? std::max(fit->rms, 1.0 / 60.0) / std::sqrt(double(used)) : 0.0;
  if (used == 1) {
    // One whistle fixes the offset only: the clock's drift (not measured, up to kTypicalDrift)
    // moves the mapping the farther from it, up to the log's first and last moment.
    double at = 0.0;
    for (const auto& a : fit->anchors)
      if (a.used) at = a.logTime;
    double reach = 0.0;
    for (const auto& l : log) reach = std::max(reach, std::abs(l.time - at));
    fit->uncertainty = std::hypot(fit->uncertainty, kTypicalDrift * reach);
  }
  for (auto& a : weak) {
    a.videoTime += interval / 2.0;
    a.residual = a.videoTime - fit->toVideo(a.logTime);
    a.used = false;
    fit->anchors.push_back(a);
  }
  return fit;
}

}  // namespace kicklab::pipeline
