#pragma once
// What the suggestion rules read, on one clock per game: every robot's per-cycle belief as its
// log has it (named as the NaoTH symbols are) and the GameController's entries. Built from the
// files by gatherEvidence() (suggest.h) or by hand in tests; the rules (rules_engine.h) are pure
// functions of it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/geometry.h"

namespace kicklab::suggest {

/// One robot cycle. `time`: s on the game clock (the GameController log's clock when there is
/// one, else the video clock of the stored sync).
struct Observation {
  double time = 0.0;
  bool hasPose = false;
  core::Pose2D pose;                     ///< robot_pose.{x,y,rotation}, field m / rad
  bool poseValid = false;                ///< robot_pose.is_valid
  bool hasBall = false;                  ///< ball.position.field.* logged
  bool ballKnown = false;                ///< ball.know_where_itis
  double ballAge = 0.0;                  ///< ball.time_since_last_seen, s
  core::Vec2 ball = core::Vec2::Zero();  ///< ball.position.field, m
  std::string fallDownState;   ///< fall_down_state element without prefix; "" when not logged
  std::string executedMotion;  ///< executed_motion.type element without prefix; "" when not logged
};

/// One robot log of the game.
struct RobotTrack {
  std::int64_t logId = 0;
  int player = 0;
  double logToGameOffset = 0.0;     ///< game time = robot time (s) + this
  std::string clockBasis;           ///< one line: how the robot's clock was put on the game clock
  std::vector<Observation> cycles;  ///< in time order
};

/// A GameController entry on the game clock.
struct GcMoment {
  double time = 0.0;
  enum class Kind { kGoal, kSetPlay, kPenalty, kState } kind = Kind::kState;
  std::string side;     ///< "home"/"away" as the log writes it; "" when unknown
  std::string setPlay;  ///< kSetPlay: kickIn, goalKick, cornerKick, pushingFreeKick, ...
  std::string call;     ///< kPenalty: e.g. "pushing"
  int player = 0;       ///< kPenalty: the penalized player's number
  std::string state;    ///< kState: the new state, lower case
  /// s: the entry was made within time ± slack on the game clock. 0 for a GameController 3 log;
  /// a Java log's whole seconds (truncated) leave half a second each way, and the robot clocks
  /// fitted to them a little more (detail::gcMoments). A window whose edge lies within the
  /// slack cannot tell whether the entry is in it.
  double slack = 0.0;
};

struct GameEvidence {
  std::vector<RobotTrack> robots;
  bool hasGameController = false;        ///< a GameController log was read and placed
  std::vector<GcMoment> gameController;  ///< in time order
  /// Our team's GameController side ("home"/"away"), found from where goals fell; "" unknown.
  std::string ownSide;
};

}  // namespace kicklab::suggest
