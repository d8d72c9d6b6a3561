#include "kicklab/log/kick_events.h"

namespace kicklab::log {

void KickEventBuilder::add(const LoggedState& state, std::optional<core::ActionType> action) {
  if (open_ && action && events_.back().action == *action) {
    events_.back().endFrame = state.frame;
    events_.back().endTimeMs = state.timeMs;
    return;
  }
  open_ = action.has_value();
  if (!open_) return;
  KickEvent e;
  e.action = *action;
  e.beginFrame = e.endFrame = state.frame;
  e.beginTimeMs = e.endTimeMs = state.timeMs;
  e.hasPose = state.hasPose;
  e.robotPose = state.robotPose;
  e.poseValid = state.hasPose && state.poseValid;
  e.ballField = state.ballField;
  e.ballRelative = state.ballRelative;
  e.loggedBestAction = state.bestAction;
  events_.push_back(e);
}

void KickEventBuilder::interrupt() {
  open_ = false;
}

std::vector<KickEvent> KickEventBuilder::finish() {
  open_ = false;
  return std::move(events_);
}

}  // namespace kicklab::log
