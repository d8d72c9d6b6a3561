#pragma once
// The thesis' abstract 2D simulator for "time to score on an empty field" (sections 3.2.2 and
// 4.2): the robot turns towards the ball, walks to it in a straight line, and performs the decided
// action at once; the ball then lies at the mean of the chosen kick's samples (or at one sampled
// end). Used by the strategies experiment and for the grounded potential field of eq. 3.25.
// Pure computation: no I/O, all randomness from the Rng passed in.

#include "kicklab/core/decision.h"

namespace kicklab::core::sim {

/// Where the ball goes after a kick.
enum class FutureBall {
  Mean,     ///< the mean of the chosen kick's samples (thesis, Figure 4.1)
  Sampled,  ///< one sample of the chosen kick (a stochastic roll-out)
};

struct ScoreTimeParams {
  double walkSpeed = 0.2;           ///< m/s
  double turnSpeed = 1.0471975512;  ///< rad/s (60°/s)
  FutureBall futureBall = FutureBall::Mean;
  int maxActions = 60;     ///< a run gives up after this many decisions ...
  double maxTime = 600.0;  ///< ... or this much simulated time (s)
  /// After this many turns in a row (nothing acceptable even after turning), the robot kicks the
  /// kick with the largest in-play share instead, so that no run stalls on turning.
  int maxTurnsInARow = 3;
};

/// The outcome of one run.
struct ScoreRun {
  bool scored = false;  ///< false: own goal, or gave up (maxActions / maxTime)
  bool ownGoal = false;
  double time = 0.0;  ///< simulated seconds until the goal (or until giving up)
  int kicks = 0;      ///< kick motions performed
  int turns = 0;      ///< turn decisions performed
};

/// Runs one episode from `robot` (field pose) with the ball at `ball`. A ball that leaves the
/// field is put back at the nearest point 0.1 m inside the lines (an empty-field simplification
/// of the throw-in rule). `params` decides every step with `potential`; `rng` drives all samples.
ScoreRun timeToScore(const Pose2D& robot, const Vec2& ball, const FieldGeometry& field,
                     const DecisionParams& params, const PotentialField& potential,
                     const ScoreTimeParams& sim, Rng& rng);

}  // namespace kicklab::core::sim
