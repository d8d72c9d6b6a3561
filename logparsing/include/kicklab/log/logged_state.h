#pragma once
// The per-cycle state a kick decision needs, converted from log units (mm, ms, degrees) to SI
// and field units (m, s, rad; field frame: origin at the centre, +x to the opponent goal).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/action.h"
#include "kicklab/core/geometry.h"
#include "kicklab/log/behavior.h"
#include "kicklab/log/representations.h"

namespace kicklab::log {

struct LoggedState {
  std::uint32_t frame = 0;
  std::uint32_t timeMs = 0;  ///< robot clock, ms since robot start (integer: exact)

  bool hasPose = false;    ///< robot_pose.* symbols (or a RobotPose entry) present
  core::Pose2D robotPose;  ///< field, m and rad
  bool poseValid = false;  ///< robot_pose.is_valid

  bool hasBall = false;                          ///< ball.position.field.* symbols present
  bool ballKnown = false;                        ///< ball.know_where_itis
  core::Vec2 ballField = core::Vec2::Zero();     ///< field, m
  core::Vec2 ballRelative = core::Vec2::Zero();  ///< robot-relative, m (BallModel when logged,
                                                 ///< else from ballField and robotPose)
  double ballAge = 0.0;  ///< s since the ball was last seen (ball.time_since_last_seen)

  std::string gameState;  ///< game.state element by its KickLab name ("initial", "playing"...;
                          ///< enum_names.h), "" when absent
  std::optional<core::ActionType> bestAction;  ///< attack.best_action, when logged and known
};

/// Converts BehaviorFrames of one model into LoggedStates; symbol look-ups are done once.
class LoggedStateExtractor {
 public:
  explicit LoggedStateExtractor(const BehaviorModel& model);
  /// `ball` and `pose`: the frame's BallModel / RobotPose entries, when present and decoded.
  LoggedState extract(const BehaviorFrame& frame, const BallModel* ball,
                      const RobotPose* pose) const;
  /// The symbols a kick needs that the model lacks (or has with another type), each as
  /// "name (type)": without robot_pose.rotation, for one, every pose is unknown, not 0.
  std::vector<std::string> missingSymbols() const;

 private:
  std::optional<SymbolRef> poseX_, poseY_, poseRotation_, poseValid_;
  std::optional<SymbolRef> ballX_, ballY_, ballKnown_, ballAge_;
  std::optional<SymbolRef> gameState_, bestAction_;
};

}  // namespace kicklab::log
