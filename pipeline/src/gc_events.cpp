#include "kicklab/pipeline/gc_events.h"

#include <algorithm>
#include <cmath>

namespace kicklab::pipeline {

core::Result<GcPlacement> mapGcEvents(const std::vector<GcEvent>& events,
                                      const std::vector<VideoMoment>& whistles,
                                      double operatorDelay, double resolution) {
  if (events.empty()) return core::Error{"GameController log: no events"};
  // A whistle is followed by its entry after the operator's reaction, and the entry's logged
  // time is up to `resolution` before the entry: half of it on average.
  const double entryToLogged = resolution / 2;
  // What the referee whistles and the operator then enters: PLAYING, goals, the end of a half.
  const auto whistled = [](const GcEvent& e) {
    return e.kind == "playing" || e.kind == "goal" || e.kind == "finished";
  };
  // s: the referee whistles, then the operator clicks; the log cuts the click's time.
  const double tolerance = 1.0 + resolution;
  // Vote for the GameController → video offset that pairs the most whistled events.
  double bestOffset = 0.0;
  int bestCount = 0;
  double bestSpread = 1e9;
  for (const auto& e : events) {
    if (!whistled(e)) continue;
    for (const auto& w : whistles) {
      const double offset = w.time - e.time;
      int count = 0;
      double spread = 0.0;
      for (const auto& e2 : events) {
        if (!whistled(e2)) continue;
        double nearest = tolerance;
        for (const auto& w2 : whistles)
          nearest = std::min(nearest, std::abs(w2.time - e2.time - offset));
        if (nearest < tolerance) {
          ++count;
          spread += nearest;
        }
      }
      if (count > bestCount || (count == bestCount && spread < bestSpread)) {
        bestCount = count;
        bestSpread = spread;
        bestOffset = offset;
      }
    }
  }
  GcPlacement placement;
  if (bestCount < 2) {
    // Too few whistles to trust: the video starts at the first READY.
    const auto ready = std::find_if(events.begin(), events.end(),
                                    [](const GcEvent& e) { return e.kind == "ready"; });
    if (ready == events.end() && bestCount == 0)
      return core::Error{
          "GameController log: neither whistles nor a READY to place it on the video"};
    if (ready != events.end() && bestCount == 0) {
      bestOffset = -ready->time;
      placement.basis = "video starts at the first READY";
    } else {
      bestOffset += operatorDelay - entryToLogged;
      placement.whistlesPaired = bestCount;
      placement.uncertainty = 0.3;  // one reaction time, unknown within ±0.35 s
      placement.basis = "1 whistle";
    }
  } else {
    // Refine: the mean difference of the paired whistles, plus the mean reaction time.
    std::vector<double> diffs;
    for (const auto& e : events) {
      if (!whistled(e)) continue;
      for (const auto& w : whistles)
        if (std::abs(w.time - e.time - bestOffset) < tolerance) {
          diffs.push_back(w.time - e.time);
          break;
        }
    }
    double sum = 0.0;
    for (double d : diffs) sum += d;
    const double mean = sum / static_cast<double>(diffs.size());
    double s2 = 0.0;
    for (double d : diffs) s2 += (d - mean) * (d - mean);
    const double n = static_cast<double>(diffs.size());
    // The reaction's spread from the pairs themselves; never below that of a 0.3–1.0 s range.
    const double spread = std::max(std::sqrt(s2 / std::max(1.0, n - 1.0)), 0.2);
    bestOffset = mean + operatorDelay - entryToLogged;
    placement.whistlesPaired = static_cast<int>(diffs.size());
    // A 95 % bound, as every ± of the sync: 1.96 standard errors of the mean reaction (the
    // spread's floor stands for what is known of reactions, so the normal quantile, not
    // Student's, applies even to few pairs).
    placement.uncertainty = 1.96 * spread / std::sqrt(n);
    placement.basis =
        std::to_string(diffs.size()) + " whistles paired with PLAYING/goal/FINISHED entries";
  }
  for (const auto& e : events)
    placement.moments.push_back({e.time + bestOffset, "gc:" + e.kind, 1.0});
  return placement;
}

}  // namespace kicklab::pipeline

#include <cctype>

#include "kicklab/log/gc_log.h"

namespace kicklab::pipeline {

core::Result<GcPlacement> gameControllerMoments(const std::filesystem::path& gcLog,
                                                const std::vector<VideoMoment>& whistles,
                                                double operatorDelay) {
  auto parsed = log::readGcLog(gcLog);
  if (!parsed) return core::Error{parsed.error()};
  std::vector<GcEvent> events;
  for (const auto& e : parsed->events) {
    if (e.kind == log::GcEventKind::StateChange) {
      std::string kind = e.state;
      for (char& c : kind) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      events.push_back({e.time, kind});
    } else if (e.kind == log::GcEventKind::Goal) {
      events.push_back({e.time, "goal"});
    }
  }
  const double resolution = log::gcLogResolution(parsed->format);
  auto mapped = mapGcEvents(events, whistles, operatorDelay, resolution);
  if (!mapped) {
    // Skipped entries may be why nothing places the log: name the first one.
    if (parsed->problems.empty()) return core::Error{gcLog.string() + ": " + mapped.error()};
    return core::Error{parsed->problems.front() + " (" + std::to_string(parsed->problems.size()) +
                       " malformed entries skipped; " + mapped.error() + ")"};
  }
  mapped->problems = std::move(parsed->problems);
  mapped->resolution = resolution;
  return mapped;
}

}  // namespace kicklab::pipeline
