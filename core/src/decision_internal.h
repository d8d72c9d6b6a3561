#pragma once
// Pieces of decide() that live in their own files.

#include "kicklab/core/decision.h"

namespace kicklab::core::detail {

/// Section 3.3.1: fills each kick evaluation's `rotation` and sets the decision's action.
void applyTurnStrategy(const WorldState& state, const FieldGeometry& field,
                       const DecisionParams& params, const PotentialField& potential, Rng& rng,
                       Decision& decision);

/// The gradient-following method with rules near the opponent goal.
void applyLegacy(const WorldState& state, const FieldGeometry& field, const DecisionParams& params,
                 const PotentialField& potential, Decision& decision);

/// Angle of the direction from the ball to the centre of the opponent goal (rad).
double angleToOpponentGoal(const Vec2& ball, const FieldGeometry& field);

}  // namespace kicklab::core::detail
