#pragma once
// The decision behind one kick event as the field view draws it: every action's simulated ball
// end positions with their sample labels, and which action was chosen. Taken from a stored
// replayed decision (replay run, JSON of decisionToJson(d, true)) when there is one for the
// preset, else simulated live with core::decide on the event's logged state (same seed rule as
// replay run: Rng::deriveSeed(1, event id)).

#include <cstdint>
#include <string>
#include <vector>

#include "kicklab/core/decision.h"
#include "kicklab/core/field.h"
#include "kicklab/core/result.h"
#include "kicklab/db/records.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::app {

struct SamplePoint {
  double x = 0.0, y = 0.0;  ///< final ball position (field, m)
  std::string label;        ///< "INFIELD", "GOALOPP", ...
};

struct ActionSamples {
  std::string action;  ///< "kick_short", ...
  bool acceptable = false;
  std::vector<SamplePoint> samples;
};

struct EventDecision {
  std::string source;  ///< e.g. "stored rc15" or "simulated rc15"
  std::string chosen;  ///< chosen action
  std::vector<ActionSamples> actions;
  std::size_t sampleCount() const;
};

/// Parses the JSON of replay/decision_report decisionToJson(d, true).
core::Result<EventDecision> parseDecisionJson(const std::string& json, const std::string& source);
/// Converts a core decision.
EventDecision fromDecision(const core::Decision& d, const std::string& source);
/// Simulates the event's logged state with `params` (deterministic: seed from the event id).
EventDecision simulateEvent(const db::KickEvent& event, const core::DecisionParams& params,
                            const core::FieldGeometry& field);
/// The stored decision of `params.name` for the event, else (none stored, or stored without
/// samples) the live simulation.
core::Result<EventDecision> eventDecision(db::Database& db, const db::KickEvent& event,
                                          const core::DecisionParams& params,
                                          const core::FieldGeometry& field);

}  // namespace kicklab::app
