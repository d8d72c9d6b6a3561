#include "sample_decision.h"

#include <nlohmann/json.hpp>

#include "kicklab/core/potential.h"
#include "kicklab/core/rng.h"
#include "kicklab/db/database.h"

namespace kicklab::app {

std::size_t EventDecision::sampleCount() const {
  std::size_t n = 0;
  for (const auto& a : actions) n += a.samples.size();
  return n;
}

core::Result<EventDecision> parseDecisionJson(const std::string& json, const std::string& source) {
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return core::Error{source + ": not a JSON object"};
  EventDecision d;
  d.source = source;
  d.chosen = j.value("best_action", std::string());
  if (!j.contains("actions") || !j["actions"].is_array())
    return core::Error{source + ": no \"actions\" array"};
  int i = 0;
  for (const auto& a : j["actions"]) {
    const std::string where = source + ": actions[" + std::to_string(i++) + "]";
    if (!a.is_object()) return core::Error{where + ": not an object"};
    ActionSamples s;
    s.action = a.value("action", std::string());
    s.acceptable = a.value("acceptable", false);
    if (!a.contains("samples")) return core::Error{where + ": no samples"};
    for (const auto& p : a["samples"]) {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
          !p[2].is_string())
        return core::Error{where + ": a sample is not [x, y, LABEL]"};
      s.samples.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<std::string>()});
    }
    d.actions.push_back(std::move(s));
  }
  return d;
}

EventDecision fromDecision(const core::Decision& d, const std::string& source) {
  EventDecision out;
  out.source = source;
  out.chosen = std::string(core::actionName(d.action));
  for (const auto& ev : d.evaluations) {
    ActionSamples a;
    a.action = std::string(core::actionName(ev.type));
    a.acceptable = ev.acceptable;
    for (std::size_t i = 0; i < ev.ends.size(); ++i)
      a.samples.push_back(
          {ev.ends[i].x(), ev.ends[i].y(), std::string(core::labelName(ev.labels[i]))});
    out.actions.push_back(std::move(a));
  }
  return out;
}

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
