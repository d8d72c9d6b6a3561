#include "kicklab/log/kick_events.h"

#include <cassert>

namespace kicklab::log {

void KickEventBuilder::add(std::uint32_t frame, std::uint32_t timeMs,
                           std::optional<core::ActionType> action) {
  assert(!startsEvent(action));
  open_ = action.has_value();
  if (!open_) return;
  events_.back().endFrame = frame;
  events_.back().endTimeMs = timeMs;
}

void KickEventBuilder::add(const LoggedState& state, std::optional<core::ActionType> action) {
  if (!startsEvent(action)) return add(state.frame, state.timeMs, action);
  open_ = true;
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
