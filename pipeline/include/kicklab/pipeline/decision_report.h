#pragma once
// The replayed-decision JSON that `replay run` stores per kick event and `replay decide` prints:
// written from a core::Decision and read back (by the app's field view), both here; plus the
// human-readable table of `replay decide`.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kicklab/core/decision.h"
#include "kicklab/core/result.h"

namespace kicklab::pipeline {

/// {"best_action", "turn_angle_deg", "actions": [{"action", "acceptable", "mean_potential",
///  "shares": {LABEL: share}, "counts": {...}, "rotation_deg", "samples": [[x, y, LABEL]...]}]}.
/// Samples are included only when `withSamples`.
nlohmann::json decisionToJson(const core::Decision& d, bool withSamples);

/// A fixed-width table: one row per action with label shares and mean potential.
std::string formatDecision(const core::Decision& d);

/// One simulated kick: the ball's final position and its sample label.
struct SamplePoint {
  double x = 0.0, y = 0.0;  ///< final ball position (field, m)
  std::string label;        ///< "INFIELD", "GOALOPP", ...
};

struct ActionSamples {
  std::string action;  ///< "kick_short", ...
  bool acceptable = false;
  std::vector<SamplePoint> samples;
};

/// The decision behind one kick event as a reader needs it: every action's simulated ball end
/// positions with their labels, and the chosen action.
struct EventDecision {
  std::string source;  ///< where it came from, e.g. "stored rc15" or "simulated rc15"
  std::string chosen;  ///< chosen action
  std::vector<ActionSamples> actions;
  std::size_t sampleCount() const;
};

/// Reads the JSON of decisionToJson(d, true); errors name `source` and the place.
core::Result<EventDecision> parseDecisionJson(const std::string& json, const std::string& source);
/// The same from a core decision.
EventDecision fromDecision(const core::Decision& d, const std::string& source);

}  // namespace kicklab::pipeline
