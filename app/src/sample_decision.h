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
#include "kicklab/pipeline/decision_report.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::app {

using pipeline::ActionSamples;
using pipeline::EventDecision;
using pipeline::fromDecision;
using pipeline::parseDecisionJson;
using pipeline::SamplePoint;

/// Simulates the event's logged state with `params` (deterministic: seed from the event id).
EventDecision simulateEvent(const db::KickEvent& event, const core::DecisionParams& params,
                            const core::FieldGeometry& field);
/// The stored decision of `params.name` for the event, else (none stored, or stored without
/// samples) the live simulation.
core::Result<EventDecision> eventDecision(db::Database& db, const db::KickEvent& event,
                                          const core::DecisionParams& params,
                                          const core::FieldGeometry& field);

}  // namespace kicklab::app
