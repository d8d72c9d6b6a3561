#include "sample_decision.h"

#include <nlohmann/json.hpp>

#include "kicklab/core/potential.h"
#include "kicklab/core/rng.h"
#include "kicklab/db/database.h"

namespace kicklab::app {

EventDecision simulateEvent(const db::KickEvent& event, const core::DecisionParams& params,
                            const core::FieldGeometry& field) {
  core::WorldState state;
  state.robot = {{event.poseX, event.poseY}, event.poseRot};
  state.ball = {event.ballX, event.ballY};
  const core::StrategicPotential potential(field);
  core::Rng rng(core::Rng::deriveSeed(1, static_cast<std::uint64_t>(event.id)));
  return fromDecision(core::decide(state, field, params, potential, rng),
                      "simulated " + params.name);
}

core::Result<EventDecision> eventDecision(db::Database& db, const db::KickEvent& event,
                                          const core::DecisionParams& params,
                                          const core::FieldGeometry& field) {
  auto stored = db.replayedDecisions(event.id);
  if (!stored) return core::Error{stored.error()};
  for (const auto& r : *stored) {
    if (r.parameterSet != params.name) continue;
    auto d = parseDecisionJson(r.perActionJson, "stored " + r.parameterSet);
    if (d && d->sampleCount() > 0) return d;
  }
  return simulateEvent(event, params, field);
}

}  // namespace kicklab::app
