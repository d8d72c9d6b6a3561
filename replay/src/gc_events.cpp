#include "kicklab/replay/gc_events.h"

#include <algorithm>
#include <cmath>

namespace kicklab::replay {

core::Result<std::vector<VideoMoment>> mapGcEvents(const std::vector<GcEvent>& events,
                                                   const std::vector<VideoMoment>& whistles) {
  if (events.empty()) return core::Error{"GameController log: no events"};
  const auto whistled = [](const GcEvent& e) { return e.kind == "playing" || e.kind == "goal"; };
  constexpr double kTolerance = 1.0;  // s: the referee whistles, then the operator clicks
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
        double nearest = kTolerance;
        for (const auto& w2 : whistles)
          nearest = std::min(nearest, std::abs(w2.time - e2.time - offset));
        if (nearest < kTolerance) {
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
  if (bestCount < 2) {
    // Too few whistles to trust: the video starts at the first READY.
    const auto ready = std::find_if(events.begin(), events.end(),
                                    [](const GcEvent& e) { return e.kind == "ready"; });
    if (ready == events.end() && bestCount == 0)
      return core::Error{
          "GameController log: neither whistles nor a READY to place it on the video"};
    if (ready != events.end() && bestCount == 0) bestOffset = -ready->time;
  } else {
    // Refine: the mean difference of the paired whistles.
    double sum = 0.0;
    int n = 0;
    for (const auto& e : events) {
      if (!whistled(e)) continue;
      for (const auto& w : whistles)
        if (std::abs(w.time - e.time - bestOffset) < kTolerance) {
          sum += w.time - e.time;
          ++n;
          break;
        }
    }
    if (n > 0) bestOffset = sum / n;
  }
  std::vector<VideoMoment> out;
  for (const auto& e : events) out.push_back({e.time + bestOffset, "gc:" + e.kind, 1.0});
  return out;
}

}  // namespace kicklab::replay

#include <cctype>

#include "kicklab/log/gc_log.h"

namespace kicklab::replay {

core::Result<std::vector<VideoMoment>> gameControllerMoments(
    const std::filesystem::path& gcLog, const std::vector<VideoMoment>& whistles) {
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
  auto mapped = mapGcEvents(events, whistles);
  if (!mapped) return core::Error{gcLog.string() + ": " + mapped.error()};
  return mapped;
}

}  // namespace kicklab::replay
