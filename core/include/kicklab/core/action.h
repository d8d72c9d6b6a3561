#pragma once
// Kick actions (thesis eq. 3.16) and the action vocabulary shared with logs and labels.

#include <optional>
#include <string>
#include <string_view>

namespace kicklab::core {

/// What a robot does with the ball. Names match `attack.action_type` of the NaoTH behavior.
enum class ActionType { None, KickShort, KickLong, SidekickLeft, SidekickRight, Turn };

std::string_view actionName(ActionType type);
/// Parses "none", "kick_short", "kick_long", "sidekick_left", "sidekick_right", "turn";
/// also the 2015 name "ball_position" for none.
std::optional<ActionType> parseActionType(std::string_view name);

/// A kick as a distribution over initial ball velocity and direction (robot-relative).
struct KickAction {
  ActionType type = ActionType::None;
  double speed = 0.0;     ///< mean initial ball speed v0 (m/s)
  double speedStd = 0.0;  ///< standard deviation of v0 (m/s)
  double angle = 0.0;     ///< mean direction relative to the robot heading (rad)
  double angleStd = 0.0;  ///< standard deviation of the direction (rad)
};

}  // namespace kicklab::core
