#include "kicklab/replay/decision_report.h"

#include <cmath>
#include <cstdio>

namespace kicklab::replay {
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

}  // namespace kicklab::replay
