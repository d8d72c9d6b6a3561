#pragma once
// Kick events: runs of consecutive classified frames with the same action (DESIGN.md §3).

#include <cstdint>
#include <optional>
#include <vector>

#include "kicklab/core/action.h"
#include "kicklab/core/geometry.h"
#include "kicklab/log/logged_state.h"

namespace kicklab::log {

struct KickEvent {
  core::ActionType action = core::ActionType::None;  ///< from the rule table (turn included)
  std::uint32_t beginFrame = 0, endFrame = 0;        ///< both inclusive
  std::uint32_t beginTimeMs = 0, endTimeMs = 0;      ///< robot clock, ms
  bool hasPose = false;    ///< the log tells the pose (false: robotPose is meaningless)
  core::Pose2D robotPose;  ///< at beginFrame: field, m, rad
  bool poseValid = false;  ///< robot_pose.is_valid (false when the pose is unknown)
  core::Vec2 ballField = core::Vec2::Zero();         ///< at beginFrame, field, m
  core::Vec2 ballRelative = core::Vec2::Zero();      ///< at beginFrame, robot-relative, m
  std::optional<core::ActionType> loggedBestAction;  ///< attack.best_action at beginFrame
};

/// Feed frames in log order; a frame without class (nullopt), a different class, or a BEHAVIOR
/// frame missing in between (call `interrupt()`) ends the running event.
class KickEventBuilder {
 public:
  void add(const LoggedState& state, std::optional<core::ActionType> action);
  /// Whether add() with this action begins an event (and so reads more of the state than its
  /// frame and time).
  bool startsEvent(std::optional<core::ActionType> action) const {
    return action && !(open_ && events_.back().action == *action);
  }
  /// add() of a frame that begins no event (precondition: !startsEvent(action), asserted in
  /// debug builds): extends the running event to it, or ends it.
  void add(std::uint32_t frame, std::uint32_t timeMs, std::optional<core::ActionType> action);
  void interrupt();
  /// Closes a running event and returns all events; the builder is empty afterwards.
  std::vector<KickEvent> finish();

 private:
  std::vector<KickEvent> events_;
  bool open_ = false;
};

}  // namespace kicklab::log
