#pragma once
// Labels of simulated ball positions (thesis eq. 3.19, refined as in NaoTH's code).

#include <array>
#include <string_view>

#include "kicklab/core/collision.h"

namespace kicklab::core {

enum class SampleLabel { Infield, OppOut, OwnOut, LeftOut, RightOut, GoalOpp, GoalOwn, Collision };
inline constexpr int kSampleLabelCount = 8;

std::string_view labelName(SampleLabel label);

/// Label of a final ball position (field, m). Inside a goal box → GOALOPP/GOALOWN; past a ground
/// line between the posts but not inside the goal → INFIELD; past a ground line elsewhere →
/// OPPOUT/OWNOUT; past a side line → LEFTOUT/RIGHTOUT; otherwise INFIELD.
SampleLabel classifyPosition(const Vec2& p, const FieldGeometry& field);

/// Label of a clipped trajectory: COLLISION when it stopped at an obstacle, else by position.
SampleLabel classifySample(const ClippedTrajectory& t, const FieldGeometry& field);

/// True for labels whose ball stays in play or scores for us: INFIELD, GOALOPP and COLLISION
/// (a ball stopped by a robot lies on the field). This is the set of eq. 3.29's first test.
inline bool isInPlayOrGoal(SampleLabel l) {
  return l == SampleLabel::Infield || l == SampleLabel::GoalOpp || l == SampleLabel::Collision;
}

}  // namespace kicklab::core
