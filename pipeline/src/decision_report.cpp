#include "kicklab/pipeline/decision_report.h"

#include <cmath>
#include <cstdio>

namespace kicklab::pipeline {
using core::SampleLabel;

namespace {

constexpr SampleLabel kLabels[] = {
    SampleLabel::Infield, SampleLabel::GoalOpp, SampleLabel::GoalOwn,  SampleLabel::OppOut,
    SampleLabel::OwnOut,  SampleLabel::LeftOut, SampleLabel::RightOut, SampleLabel::Collision};

}  // namespace

nlohmann::json decisionToJson(const core::Decision& d, bool withSamples) {
  nlohmann::json j;
  j["best_action"] = core::actionName(d.action);
  j["turn_angle_deg"] = core::radToDeg(d.turnAngle);
  j["actions"] = nlohmann::json::array();
  for (const auto& ev : d.evaluations) {
    nlohmann::json a;
    a["action"] = core::actionName(ev.type);
    a["acceptable"] = ev.acceptable;
    a["mean_potential"] = std::isfinite(ev.meanPotential) ? nlohmann::json(ev.meanPotential)
                                                          : nlohmann::json(nullptr);
    a["rotation_deg"] = core::radToDeg(ev.rotation);
    for (SampleLabel l : kLabels) {
      a["shares"][std::string(core::labelName(l))] = ev.share(l);
      a["counts"][std::string(core::labelName(l))] = ev.counts[static_cast<int>(l)];
    }
    if (withSamples) {
      a["samples"] = nlohmann::json::array();
      for (size_t i = 0; i < ev.ends.size(); ++i)
        a["samples"].push_back({ev.ends[i].x(), ev.ends[i].y(), core::labelName(ev.labels[i])});
    }
    j["actions"].push_back(std::move(a));
  }
  return j;
}

std::string formatDecision(const core::Decision& d) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "best action: %s",
                std::string(core::actionName(d.action)).c_str());
  out += line;
  if (d.action == core::ActionType::Turn) {
    std::snprintf(line, sizeof line, " (by %.1f deg)", core::radToDeg(d.turnAngle));
    out += line;
  }
  out += "\n\n";
  std::snprintf(line, sizeof line, "%-15s %4s %8s %8s %8s %8s %8s %8s %10s\n", "action", "acc",
                "INFIELD", "GOALOPP", "GOALOWN", "OUT", "COLLIS.", "rot.deg", "potential");
  out += line;
  for (const auto& ev : d.evaluations) {
    const double out_ = ev.share(SampleLabel::OppOut) + ev.share(SampleLabel::OwnOut) +
                        ev.share(SampleLabel::LeftOut) + ev.share(SampleLabel::RightOut);
    std::snprintf(line, sizeof line, "%-15s %4s %8.3f %8.3f %8.3f %8.3f %8.3f %8.1f %10.4f\n",
                  std::string(core::actionName(ev.type)).c_str(), ev.acceptable ? "yes" : "no",
                  ev.share(SampleLabel::Infield), ev.share(SampleLabel::GoalOpp),
                  ev.share(SampleLabel::GoalOwn), out_, ev.share(SampleLabel::Collision),
                  core::radToDeg(ev.rotation), ev.meanPotential);
    out += line;
  }
  return out;
}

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

}  // namespace kicklab::pipeline
