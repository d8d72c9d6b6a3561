#include "gc_moments.h"

#include <algorithm>
#include <cctype>

namespace kicklab::suggest::detail {

std::vector<GcMoment> gcMoments(const std::vector<log::GcEvent>& events, double resolution) {
  std::vector<GcMoment> out;
  const double slack = resolution > 0.0 ? resolution / 2 + kClockFitSlack : 0.0;
  for (const log::GcEvent& e : events) {
    GcMoment m;
    m.time = e.time + resolution / 2;
    m.slack = slack;
    switch (e.kind) {
      case log::GcEventKind::StateChange:
        m.kind = GcMoment::Kind::kState;
        m.state = e.state;
        for (char& ch : m.state)
          ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        break;
      case log::GcEventKind::Goal:
        m.kind = GcMoment::Kind::kGoal;
        m.side = e.side.empty() ? e.detail : e.side;
        break;
      case log::GcEventKind::SetPlay:
        m.kind = GcMoment::Kind::kSetPlay;
        m.side = e.side;
        m.setPlay = e.setPlay;
        break;
      case log::GcEventKind::Penalty:
        m.kind = GcMoment::Kind::kPenalty;
        m.side = e.side;
        m.player = e.player;
        m.call = e.call;
        break;
      default:
        continue;
    }
    out.push_back(std::move(m));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const GcMoment& a, const GcMoment& b) { return a.time < b.time; });
  return out;
}

}  // namespace kicklab::suggest::detail
