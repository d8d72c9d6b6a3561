#include "game_clock.h"

#include <algorithm>

namespace kicklab::suggest::detail {

std::optional<ClockFit> fitGameClock(const std::vector<StateChange>& robot,
                                     const std::vector<StateChange>& gameController,
                                     double packetInterval, int minPairs, double resolution) {
  // d = robot time - GameController time of every same-state pair.
  std::vector<double> d;
  for (const StateChange& r : robot)
    for (const StateChange& g : gameController)
      if (r.state == g.state) d.push_back(r.time - g.time);
  if (d.empty()) return std::nullopt;
  std::sort(d.begin(), d.end());
  const double window = packetInterval + resolution + 0.1;
  std::size_t bestStart = 0, bestCount = 0;
  for (std::size_t i = 0, j = 0; i < d.size(); ++i) {
    while (j < d.size() && d[j] <= d[i] + window) ++j;
    if (j - i > bestCount) {
      bestCount = j - i;
      bestStart = i;
    }
  }
  if (static_cast<int>(bestCount) < minPairs) return std::nullopt;
  std::vector<double> in(d.begin() + static_cast<long>(bestStart),
                         d.begin() + static_cast<long>(bestStart + bestCount));
  const double lag = in[in.size() / 2];
  ClockFit fit;
  fit.offset = -(lag - packetInterval / 2);
  fit.pairs = static_cast<int>(bestCount);
  return fit;
}

}  // namespace kicklab::suggest::detail
