#pragma once
// Perfectly inelastic collision model: a rolling ball stops where it first touches a goal's back
// or side segment, a goal post, or an obstacle (robot), minus the ball radius.

#include <span>

#include "kicklab/core/field.h"

namespace kicklab::core {

/// What ended a trajectory early.
enum class Contact { None, GoalFrame, Post, Obstacle };

struct ClippedTrajectory {
  Vec2 end;  ///< final ball position (field, m)
  Contact contact = Contact::None;
};

/// Clips the straight trajectory `start` → `end` (field, m) at the first contact with the goal
/// frame, a post, or one of `obstacles` (circles around robots). A ball already touching an object
/// at `start` is not stopped by that object.
ClippedTrajectory clipTrajectory(const Vec2& start, const Vec2& end, const FieldGeometry& field,
                                 std::span<const Circle> obstacles);

}  // namespace kicklab::core
