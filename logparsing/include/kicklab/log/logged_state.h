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

  // Evidence about the body and the motion (issue 16). None of these is needed for a kick event;
  // a log without them reads as before (no problem reported).

  /// The enumerated input symbol `fall_down_state` by its element's KickLab name (enum_names.h):
  /// "undefined", "upright", "lying_on_front", "lying_on_back", "lying_on_left_side" or
  /// "lying_on_right_side"; "" when the symbol is absent or its value is no element.
  /// NaoTH SensorSymbols.cpp registers the elements qualified ("fall_down_state.upright", values
  /// BodyState::State: undefined 0, upright 1, lying_on_front 2, lying_on_back 3,
  /// lying_on_left_side 4, lying_on_right_side 5) with the same names and numbers at
  /// rc15/game/qf/htwk (5a0ae2e93) and rc19/game/round2/nomadz (b45b09914). The value is
  /// BodyStateProvider's: the average of the last 10 inertial readings against a threshold, so
  /// a fall shows a few cycles after it happened, and a side state may show for a cycle before
  /// front or back.
  std::string fallDownState;
  /// The enumerated input symbol `executed_motion.type` (MotionSymbols.cpp, of the enumeration
  /// "motion.type", value MotionStatus::currentMotion) by its element's KickLab name, i.e. the
  /// motion id name of that year (MotionID.h, motion::getName): "stand", "walk", "kick",
  /// "stand_up_from_front", "stand_up_from_back", ...; "" when absent. The numbering changed
  /// (2019 inserted "falling" as 3), the names did not. The striker's kicks of RC15 and RC19
  /// (fast_forward_kick, kick_with_foot, sidekick) are step-control kicks of the walk: they run
  /// as "walk", not as "kick" (which is kick_ball_with_foot's motion only).
  std::string executedMotion;
  /// Whether an arm touched something: `body.collision.arm.left` || `body.collision.arm.right`
  /// (SensorSymbols.cpp from 4584b7ea4, 2017-07-05, on; true for 100 ms after
  /// ArmCollisionDetector(2018) set CollisionPercept's time of an arm collision); nullopt when
  /// neither symbol is logged.
  /// Not read: `collision.colliding`. RC15 robots (5a0ae2e93) registered it, but no module
  /// provided its CollisionModel, so it is false in every 2015 log; 4584b7ea4 commented it out
  /// and 610c50e24 (2017-07-21) removed it. It carries no evidence.
  std::optional<bool> armCollision;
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
  std::optional<SymbolRef> fallDownState_, executedMotion_, armCollisionLeft_, armCollisionRight_;
};

}  // namespace kicklab::log
