#pragma once
// Internal: puts a robot log's clock on a GameController log's clock by pairing the robot's
// game.state changes with the GameController's state entries.

#include <optional>
#include <string>
#include <vector>

namespace kicklab::suggest::detail {

struct StateChange {
  double time = 0.0;  ///< s on its own clock
  std::string state;  ///< lower case: "ready", "set", "playing", ...
};

struct ClockFit {
  double offset = 0.0;  ///< GameController time = robot time + offset
  int pairs = 0;        ///< state changes paired
};

/// A robot learns a state from the first GameController packet after the entry, so each of its
/// changes comes 0..`packetInterval` s after its entry. The offset is the one most pairs of the
/// same state agree on (within packetInterval + `resolution` + 0.1 s), placed at the middle of
/// the lag range. `resolution`: the log's (log::gcLogResolution); its entries' times are the
/// middle of the interval each entry was made in (gc_moments.h), so the lag range is that much
/// wider on both sides and its middle the same. Empty when fewer than `minPairs` changes pair.
std::optional<ClockFit> fitGameClock(const std::vector<StateChange>& robot,
                                     const std::vector<StateChange>& gameController,
                                     double packetInterval = 0.5, int minPairs = 2,
                                     double resolution = 0.0);

}  // namespace kicklab::suggest::detail
